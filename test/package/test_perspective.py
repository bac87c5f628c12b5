"""The rqt perspective for ROS Noetic (config/raptor.perspective), read as rqt reads it,
plots what every source publishes, and finds the rviz file from a source workspace as
from a binary install.

How rqt reads it (qt_gui's PerspectiveManager.import_perspective_from_file): JSON,
{"keys": {...}, "groups": {...}} nested; each value {"type": "repr", "repr": TEXT} is
eval(TEXT) (_import_value). The plugins to start are the pluginmanager group's
"running-plugins" ({plugin id: [serial numbers]}); each instance's own settings are in
the group "plugin__" + the id with "/" as "__" + "__" + its serial (PluginInstanceId.
tidy_str), subgroup "plugin". rqt_plot subscribes its "topics" when it starts (those not
published then are dropped with a warning); rqt_rviz (Noetic) loads "rviz_config_file".

What each source publishes is not listed here: display.launch runs with each source
(rviz off) against a master of the test's own, and a viewer reads the plotted topic. But
source:=gui: Debian 12's joint_state_publisher_gui (1.15.1) dies at start under Python
3.11 (QSlider.setValue(RANGE/2): "unexpected type 'float'"), so its topic is derived
from the launch (its nodes and their commands, what roslaunch --nodes and --args print,
as test/launch_reading.py reads them: the node and its remaps) and from
joint_state_publisher's code (the topic it publishes), its order from the URDF.
"""
import inspect
import json
import os
import re
import xml.etree.ElementTree as ElementTree

import joint_state_publisher
import pytest
import rospkg

from conftest import PACKAGE_DIR, expand_xacro
from launch_reading import node_command, node_list
from raptor_viz.model import kinematics
from ros_graph import (Graph, finish_view, machine_env, new_master_uri, start_roscore,
                       start_view)

PERSPECTIVE = os.path.join(PACKAGE_DIR, "config", "raptor.perspective")
#: display.launch's sources run here: not serial, which needs the arm (its node is the
#: emulator source's raptor_serial_node, reading the emulator's pty instead of the arm's
#: port), nor gui (see above).
SOURCES = ("emulator", "sim")
#: From roslaunch to the first joint state on 2 busy cores (s).
FIRST_MESSAGE_S = 60.0


def import_value(value):
    """qt_gui's PerspectiveManager._import_value."""
    if value["type"] == "repr":
        return eval(value["repr"])
    if value["type"] == "repr(QByteArray.hex)":
        return bytes.fromhex(eval(value["repr(QByteArray.hex)"]).decode())
    raise ValueError("unknown serialization type %s" % value["type"])


def settings(group):
    """A perspective group as {"keys": {key: value}, "groups": {name: group}}, imported."""
    return {"keys": {k: import_value(v) for k, v in group.get("keys", {}).items()},
            "groups": {k: settings(v) for k, v in group.get("groups", {}).items()}}


def plugin_instances(perspective):
    """{plugin id: its instance's settings} of every running plugin, as rqt finds them."""
    manager = perspective["groups"]["pluginmanager"]
    instances = {}
    for plugin_id, serials in manager["keys"]["running-plugins"].items():
        for serial in serials:
            group = "plugin__%s__%d" % (plugin_id.replace("/", "__"), serial)
            assert group in manager["groups"], "no settings for %s" % group
            instances[plugin_id] = manager["groups"][group]["groups"]["plugin"]["keys"]
    return instances


@pytest.fixture(scope="module")
def perspective():
    with open(PERSPECTIVE, encoding="utf-8") as stream:
        return settings(json.load(stream))


def plotted(perspective):
    """(topic, index) of each rqt_plot curve: /topic/position[i]."""
    topics = plugin_instances(perspective)["rqt_plot/Plot"]["topics"]
    pairs = []
    for field in topics:
        topic, _, index = field.rpartition("/position[")
        assert topic and index.endswith("]"), "%s is not /topic/position[i]" % field
        pairs.append((topic, int(index[:-1])))
    return pairs


def test_rviz_and_a_plot_of_the_six_arm_joints(perspective):
    """The arm's joints, in rad: the jaw (0 to 0.1 m) would be a flat line on their
    +-3.2 scale, and source:=sim publishes no jaw."""
    instances = plugin_instances(perspective)
    assert set(instances) == {"rqt_rviz/RViz", "rqt_plot/Plot"}
    assert [index for _, index in plotted(perspective)] == list(range(len(kinematics.ARM_JOINTS)))
    assert instances["rqt_plot/Plot"]["autoscroll"] is True


def test_the_rviz_file_is_found_through_the_package_path(perspective):
    """rqt_rviz takes a file path and expands nothing (no package://, no $(find)); the
    value is a Python expression that rqt evaluates to the package's path, wherever
    ROS_PACKAGE_PATH finds it (a source workspace here, share/ in a binary install,
    which CMakeLists.txt installs rviz/ into)."""
    path = plugin_instances(perspective)["rqt_rviz/RViz"]["rviz_config_file"]
    expected = os.path.join(rospkg.RosPack().get_path("raptor_viz"), "rviz", "raptor.rviz")
    assert os.path.realpath(path) == os.path.realpath(expected)
    assert os.path.realpath(path) == os.path.realpath(
        os.path.join(PACKAGE_DIR, "rviz", "raptor.rviz"))
    with open(PERSPECTIVE, encoding="utf-8") as stream:
        assert "/opt/ros" not in stream.read()


@pytest.mark.parametrize("source", SOURCES)
def test_every_plotted_topic_is_published_on_each_source_with_the_joints_in_order(
        perspective, source, tmp_path):
    names = kinematics.ARM_JOINTS
    topics = sorted({topic for topic, _ in plotted(perspective)})
    master_uri = new_master_uri("127.0.0.1")
    env = machine_env("127.0.0.1", master_uri, str(tmp_path / "ros_home"))
    env["QT_QPA_PLATFORM"] = "offscreen"        # the gui source's sliders
    graph = Graph()
    try:
        start_roscore(graph, env)
        viewer = start_view(env, FIRST_MESSAGE_S, {t: "sensor_msgs/JointState" for t in topics})
        graph.start(["roslaunch", "raptor_viz", "display.launch", "source:=%s" % source,
                     "rviz:=false", "tracer:=false"], env, "roslaunch")
        report, code = finish_view(viewer)
    finally:
        graph.stop_all()
    silent = [t for t, s in report["first_message_s"].items() if s is None]
    assert code == 0, "source:=%s publishes no %s" % (source, silent)
    for topic, index in plotted(perspective):
        published = report["names"][topic]
        assert index < len(published) and published[index] == names[index], (
            "source:=%s: %s/position[%d] is %s, not %s" % (
                source, topic, index, published[index] if index < len(published) else
                "missing", names[index]))


def test_the_gui_sources_sliders_publish_the_plotted_topic_with_the_joints_in_order(
        perspective):
    launch = ["display.launch", "source:=gui"]
    commands = {node: node_command(node, *launch) for node in node_list(*launch)}
    sliders = [(node, c) for node, c in commands.items() if "joint_state_publisher_gui" in
               c.split()[0]]
    assert len(sliders) == 1, commands
    node, command = sliders[0]
    # The topic joint_state_publisher publishes, from its code, and the launch's remaps.
    published = re.findall(r"rospy\.Publisher\('([^']+)'", inspect.getsource(joint_state_publisher))
    assert published == ["joint_states"], published
    remaps = dict(a.split(":=", 1) for a in command.split()[1:]
                  if ":=" in a and not a.startswith("__"))
    topic = remaps.get(published[0], published[0])
    namespace = node.rsplit("/", 1)[0]
    resolved = topic if topic.startswith("/") else "%s/%s" % (namespace, topic)
    for plotted_topic, _ in plotted(perspective):
        assert resolved == plotted_topic, (
            "source:=gui: the sliders (%s) publish %s, the perspective plots %s"
            % (node, resolved, plotted_topic))
    # Its joints in the URDF's order, as joint_state_publisher lists them.
    urdf = ElementTree.fromstring(expand_xacro())
    order = [j.get("name") for j in urdf.iter("joint") if j.get("type") != "fixed"]
    for _, index in plotted(perspective):
        assert order[index] == kinematics.ARM_JOINTS[index], (index, order)
