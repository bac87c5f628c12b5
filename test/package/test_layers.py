"""The layout's rules (docs/architecture.md), read from the code itself: the pure layers
never import rospy or Qt, nodes do not import each other, scripts are launchers, and the
joints are named in one place only."""
import ast
import glob
import os
import re

import pytest

from conftest import PACKAGE_DIR
from raptor_viz.model import joints
from raptor_viz.model.kinematics import ARM_JOINTS

SRC = os.path.join(PACKAGE_DIR, "src", "raptor_viz")
ROS_OR_QT = ("rospy", "rosbag", "tf2_ros", "diagnostic_updater", "PyQt5", "python_qt_binding",
             "pyqtgraph", "rviz", "sensor_msgs", "geometry_msgs", "visualization_msgs",
             "diagnostic_msgs", "std_msgs", "tf2_msgs", "raptor_viz.msg")
PURE = ["model", "link", "sim", "display", "clearance", "reach", "camera", "cli",
        "console/history.py", "console/table_model.py", "console/preview_model.py",
        "console/image.py", "console/acknowledge.py"]
#: What each layer may import of raptor_viz (besides itself).
MAY_IMPORT = {"model": set(), "link": {"model"}, "sim": {"model", "link"},
              "display": {"model", "link"}, "clearance": {"model", "link"},
              "reach": {"model", "clearance", "link"},
              "camera": {"model", "link"},
              "cli": {"model", "link", "sim", "reach", "camera"},
              "console": {"model", "link", "display", "clearance", "reach", "camera", "msg"},
              # nodes: cli for cli/arguments.py, the number rules a node's parameters
              # share with the launch check (nodes/parameters.py)
              "nodes": {"model", "link", "sim", "display", "clearance", "reach", "camera",
                        "cli", "msg"}}


def python_files(part):
    path = os.path.join(SRC, part)
    return [path] if path.endswith(".py") else sorted(glob.glob(os.path.join(path, "*.py")))


def imported_modules(path):
    tree = ast.parse(open(path, encoding="utf-8").read(), path)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name
        elif isinstance(node, ast.ImportFrom) and node.module:
            yield node.module
            for alias in node.names:
                yield "%s.%s" % (node.module, alias.name)


def is_ros_or_qt(module):
    return any(module == name or module.startswith(name + ".") for name in ROS_OR_QT)


@pytest.mark.parametrize("part", PURE)
def test_the_pure_layers_import_neither_ros_nor_qt(part):
    for path in python_files(part):
        found = sorted({m for m in imported_modules(path) if is_ros_or_qt(m)})
        assert not found, "%s imports %s" % (os.path.relpath(path, PACKAGE_DIR), found)


@pytest.mark.parametrize("layer", sorted(MAY_IMPORT))
def test_each_layer_imports_only_the_layers_below_it(layer):
    for path in python_files(layer):
        used = {m.split(".")[1] for m in imported_modules(path)
                if m.startswith("raptor_viz.") and m.count(".") >= 1
                and not (layer == "console" and is_node_helper(m))}
        extra = used - MAY_IMPORT[layer] - {layer}
        assert not extra, "%s imports raptor_viz.%s" % (os.path.relpath(path, PACKAGE_DIR),
                                                         sorted(extra))
        dev = [m for m in imported_modules(path) if m.split(".")[0] == "raptor_viz_dev"]
        assert not dev, "%s imports the development tools" % path


#: nodes/ modules that are no node but a helper every node's main() uses (and the console).
NODE_HELPERS = ("raptor_viz.nodes.master_watch", "raptor_viz.nodes.reporting",
                "raptor_viz.nodes.refreshed_markers", "raptor_viz.nodes.tf_buffer",
                "raptor_viz.nodes.newest_tf", "raptor_viz.nodes.running",
                "raptor_viz.nodes.parameters")


def is_node_helper(module):
    return any(module == h or module.startswith(h + ".") for h in NODE_HELPERS)


def test_nodes_do_not_import_each_other():
    for path in python_files("nodes"):
        # "from raptor_viz.nodes import reporting" names the package and the helper
        others = [m for m in imported_modules(path) if m.startswith("raptor_viz.nodes")
                  and m != "raptor_viz.nodes" and not is_node_helper(m)]
        assert not others, "%s imports %s" % (path, others)


def test_scripts_are_launchers_of_a_main():
    for path in sorted(glob.glob(os.path.join(PACKAGE_DIR, "scripts", "*"))):
        code = [line for line in open(path, encoding="utf-8").read().splitlines()
                if line.strip() and not line.startswith("#") and not line.startswith('"""')]
        assert len(code) == 3, (path, code)
        assert code[0] == "import sys"
        assert re.match(r"from raptor_viz\.(nodes|cli|console)\.\w+(\.\w+)? import main$",
                        code[1]), (path, code[1])
        assert code[2] == "sys.exit(main())"


def runtime_and_tool_files():
    for top in ("src", "dev", "bench", "tools", "test/rostest"):
        for root, _, files in os.walk(os.path.join(PACKAGE_DIR, top)):
            for name in files:
                path = os.path.join(root, name)
                if name.endswith((".pyc", ".c", ".txt")):
                    continue
                yield path


def test_the_joints_are_named_in_the_registry_only():
    """No list of the joints and no test of a joint's name for its unit: a module asks the
    registry (config/raptor/joints.yaml through raptor_viz.model.joints). A literal that
    names six or more joints is a copy of the list; fewer name particular joints for a
    reason of their own (the joints chapter 6 sweeps with the elbow at 90 deg)."""
    names = joints.load().names
    offenders = []
    for path in runtime_and_tool_files():
        text = open(path, encoding="utf-8", errors="replace").read()
        # a literal list: three or more joint names in one tuple, list or set
        for match in re.finditer(r"[\(\[\{]([^\(\)\[\]\{\}]*)[\)\]\}]", text):
            listed = [n for n in names if re.search(r"[\"']%s[\"']" % n, match.group(1))]
            if len(listed) >= len(ARM_JOINTS):
                offenders.append("%s lists joints %s"
                                 % (os.path.relpath(path, PACKAGE_DIR), listed))
        unit_tests = re.findall(r"[=!]= *[\"']jaw[\"']|[\"']jaw[\"'] *[=!]=", text)
        if unit_tests:
            offenders.append("%s compares a name with 'jaw'" % os.path.relpath(path, PACKAGE_DIR))
    assert not offenders, "\n".join(offenders)


def test_the_joint_check_would_see_a_list():
    """The check above reads a list as a list (so that it cannot pass by reading nothing)."""
    names = joints.load().names
    text = "ARM = (%s)" % ",\n       ".join('"%s"' % n for n in names)
    match = re.search(r"[\(\[\{]([^\(\)\[\]\{\}]*)[\)\]\}]", text)
    assert len([n for n in names if re.search(r"[\"']%s[\"']" % n, match.group(1))]) == 7
