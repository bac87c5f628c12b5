"""display.launch starts the nodes each source needs, and only those (roslaunch --nodes
parses the launch files without a master)."""
import subprocess

import pytest


def nodes(*args):
    result = subprocess.run(["roslaunch", "--nodes", "raptor_viz", "display.launch"]
                            + list(args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            check=False)
    return result.returncode, result.stdout.decode()


def node_set(*args):
    code, output = nodes(*args)
    assert code == 0, output
    return set(output.split())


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
