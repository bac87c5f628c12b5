"""The launch files, parsed without a master (roslaunch --nodes, --dump-params):
display.launch starts the nodes each source needs, and only those; description.launch is
the one place that loads robot_description; every launch argument is documented."""
import glob
import os
import re
import subprocess
import xml.etree.ElementTree as ET

import pytest
import yaml

PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DESCRIPTION_LAUNCH = os.path.join(PACKAGE_DIR, "launch", "description.launch")
MODEL_XACRO = os.path.join(PACKAGE_DIR, "urdf", "raptor.urdf.xacro")


def package_files(*patterns):
    return sorted(path for pattern in patterns
                  for path in glob.glob(os.path.join(PACKAGE_DIR, pattern)))


LAUNCH_FILES = package_files("launch/*.launch", "bench/launch/*.launch")
ROSTEST_FILES = package_files("test/*.test")


def relative(path):
    return os.path.relpath(path, PACKAGE_DIR)


def roslaunch(option, launch_file, *args):
    result = subprocess.run(["roslaunch", option, "raptor_viz", launch_file] + list(args),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, check=False)
    return result.returncode, result.stdout.decode()


def nodes(*args):
    return roslaunch("--nodes", "display.launch", *args)


def node_set(*args):
    code, output = nodes(*args)
    assert code == 0, output
    return set(output.split())


def params(launch_file, *args):
    """{name: value} of the parameters launch_file sets."""
    code, output = roslaunch("--dump-params", launch_file, *args)
    assert code == 0, output
    return yaml.safe_load(output)


def canonical(xml_text):
    """The XML without comments or whitespace between elements, for comparison."""
    return ET.canonicalize(xml_data=xml_text, strip_text=True)


@pytest.mark.parametrize("source", ["emulator", "serial"])
def test_live_sources_turn_every_frame_into_tf_with_raptor_state_publisher(source):
    started = node_set("source:=" + source)
    assert {"/raptor_serial_node", "/raptor_state_publisher"} <= started
    assert not started & {"/robot_state_publisher", "/joint_state_publisher"}


@pytest.mark.parametrize("source, feeder", [("sim", "/raptor_sim_publisher"),
                                            ("gui", "/joint_state_publisher")])
def test_sim_and_gui_keep_the_thesis_stack(source, feeder):
    started = node_set("source:=" + source)
    assert {feeder, "/robot_state_publisher"} <= started
    assert "/raptor_state_publisher" not in started


def test_robot_state_publisher_can_take_the_live_path_back():
    started = node_set("tf_publisher:=robot_state_publisher")
    assert "/robot_state_publisher" in started and "/raptor_state_publisher" not in started


def test_a_misspelt_tf_publisher_is_refused_not_ignored():
    code, output = nodes("tf_publisher:=robot_state_publishr")
    assert code != 0 and "robot_state_publishr" in output


GHOST = "/raptor_command_state_publisher"


@pytest.mark.parametrize("source", ["emulator", "serial"])
def test_ghost_puts_the_live_command_on_tf_under_its_own_prefix(source):
    started = node_set("source:=" + source, "ghost:=true")
    assert {GHOST, "/raptor_state_publisher", "/raptor_serial_node"} <= started
    code, command = roslaunch("--args=" + GHOST, "display.launch", "source:=" + source,
                              "ghost:=true")
    assert code == 0, command
    assert command.split()[0].endswith("/raptor_state_publisher")
    assert "joint_states:=raptor/command" in command.split()
    assert params("display.launch", "source:=" + source,
                  "ghost:=true")[GHOST + "/frame_prefix"] == "command/"


@pytest.mark.parametrize("args", [[], ["ghost:=false"], ["source:=serial", "ghost:=false"],
                                  ["source:=sim", "ghost:=true"],
                                  ["source:=gui", "ghost:=true"]])
def test_no_ghost_unless_asked_for_and_live(args):
    started = node_set(*args)
    assert GHOST not in started
    assert not any(name.endswith("/frame_prefix") for name in params("display.launch", *args))


def test_description_launch_sets_only_robot_description():
    loaded = params("description.launch")
    assert set(loaded) == {"/robot_description"}
    assert '<robot name="raptor"' in loaded["/robot_description"]
    # Its defaults are the bare xacro call's (the comments hold the file's path: ignored).
    bare = subprocess.run(["xacro", MODEL_XACRO], stdout=subprocess.PIPE, check=True)
    assert canonical(loaded["/robot_description"]) == canonical(bare.stdout.decode())


def test_description_launch_mounts_the_arm_on_a_parent_link():
    urdf = ET.fromstring(params("description.launch", "parent:=rov_frame",
                                "mount_xyz:=0.1 0 -0.2")["/robot_description"])
    assert "rov_frame" in [link.get("name") for link in urdf.findall("link")]
    mounts = [joint for joint in urdf.findall("joint")
              if joint.find("parent").get("link") == "rov_frame"]
    assert len(mounts) == 1, [joint.get("name") for joint in mounts]
    (mount,) = mounts
    assert mount.get("type") == "fixed"
    assert mount.find("child").get("link") == "base_link"
    origin = mount.find("origin")
    assert [float(v) for v in origin.get("xyz").split()] == pytest.approx([0.1, 0.0, -0.2])
    assert [float(v) for v in origin.get("rpy").split()] == pytest.approx([0.0, 0.0, 0.0])


@pytest.mark.parametrize("launch_file, args", [("display.launch", []),
                                               ("replay.launch", ["bag:=/tmp/x.bag"])])
def test_the_displays_pass_mesh_dir_on_to_the_description(launch_file, args):
    urdf = params(launch_file, "mesh_dir:=file:///opt/raptor_stl", *args)["/robot_description"]
    meshes = [mesh.get("filename") for mesh in ET.fromstring(urdf).iter("mesh")]
    assert meshes and all(name.startswith("file:///opt/raptor_stl/") for name in meshes), meshes


def declared_args(root):
    """The <arg> declarations under root: not the <arg>s an <include> passes on."""
    for child in root:
        if child.tag == "arg":
            yield child
        if child.tag != "include":
            yield from declared_args(child)


def test_every_launch_argument_has_a_doc():
    undocumented, count = [], 0
    for path in LAUNCH_FILES:
        for arg in declared_args(ET.parse(path).getroot()):
            count += 1
            if not (arg.get("doc") or "").strip():
                undocumented.append("%s: %s" % (relative(path), arg.get("name")))
    assert count > 20, count  # the files were found and read
    assert not undocumented, "no doc=: " + ", ".join(undocumented)


# xacro as a command: `xacro ...`, `$(find xacro)/xacro ...`, `xacro.py ...`.
XACRO_COMMAND = re.compile(r"(?:^|[\s/])xacro(?:\.py)?(?:\s|$)")


def xacro_commands(path):
    """The attribute values in path that run xacro (doc= text is prose, not a command)."""
    return [value for element in ET.parse(path).iter()
            for name, value in element.attrib.items()
            if name != "doc" and XACRO_COMMAND.search(value)]


def test_only_description_launch_runs_xacro():
    assert xacro_commands(DESCRIPTION_LAUNCH)  # the pattern finds the one that exists
    others = [path for path in LAUNCH_FILES + ROSTEST_FILES if path != DESCRIPTION_LAUNCH]
    assert len(others) > 10, others
    offenders = {relative(path): xacro_commands(path) for path in others
                 if xacro_commands(path)}
    assert not offenders, "include launch/description.launch instead: %s" % offenders


def test_rostests_whose_check_imports_raptor_viz_dev_put_dev_on_the_path():
    checked = 0
    for path in ROSTEST_FILES:
        root = ET.parse(path).getroot()
        scripts = [os.path.join(PACKAGE_DIR, "test", "rostest", test.get("type"))
                   for test in root.iter("test")]
        if not any("raptor_viz_dev" in open(script).read() for script in scripts):
            continue
        checked += 1
        paths = [env.get("value", "").split(":") for env in root.findall("env")
                 if env.get("name") == "PYTHONPATH"]
        assert any(value[0] == "$(find raptor_viz)/dev" for value in paths), relative(path)
    assert checked >= 2, checked  # rviz_render.test and console.test at least
