"""rviz/raptor.rviz holds what the operator needs (issue: display config)."""
import os

import pytest
import yaml

from conftest import PACKAGE_DIR


@pytest.fixture(scope="module")
def rviz():
    with open(os.path.join(PACKAGE_DIR, "rviz", "raptor.rviz")) as stream:
        return yaml.safe_load(stream)["Visualization Manager"]


def display(rviz, cls):
    return [d for d in rviz["Displays"] if d["Class"] == cls]


def robot_models(rviz):
    """{name: display} of the RobotModel displays."""
    return {d["Name"]: d for d in display(rviz, "rviz/RobotModel")}


def test_the_arm_is_drawn_in_base_link(rviz):
    assert rviz["Global Options"]["Fixed Frame"] == "base_link"
    model = robot_models(rviz)["RobotModel"]
    assert model["Enabled"] and model["Robot Description"] == "robot_description"


def test_the_commanded_pose_is_a_translucent_ghost_switched_off_by_default(rviz):
    """display.launch ghost:=true puts the master arm's command on tf as command/<link>
    (raptor_state_publisher ~frame_prefix command/): rviz's TF Prefix "command"."""
    models = robot_models(rviz)
    assert set(models) == {"RobotModel", "Commanded (ghost)"}
    measured, ghost = models["RobotModel"], models["Commanded (ghost)"]
    assert measured["TF Prefix"] in ("", None) and measured["Alpha"] == 1
    assert measured["Enabled"] and measured["Visual Enabled"]
    assert ghost["TF Prefix"] == "command"
    assert ghost["Alpha"] < 0.5
    assert ghost["Enabled"] is False and ghost["Value"] is False
    assert ghost["Robot Description"] == "robot_description"
    assert ghost["Visual Enabled"] or ghost["Collision Enabled"]
    # The measured arm comes first in rviz's Displays panel.
    names = [d["Name"] for d in rviz["Displays"]]
    assert names.index("RobotModel") < names.index("Commanded (ghost)")


def test_tf_axes_are_off_by_default(rviz):
    (tf,) = display(rviz, "rviz/TF")
    assert tf["Enabled"] is False


def test_warnings_tracer_and_camera_are_shown(rviz):
    assert display(rviz, "rviz/MarkerArray")[0]["Marker Topic"] == "raptor/health_markers"
    assert display(rviz, "rviz/Marker")[0]["Marker Topic"] == "raptor/tool_trace"
    assert display(rviz, "rviz/Image")[0]["Image Topic"] == "camera/image_raw"
    assert all(d["Enabled"] for d in display(rviz, "rviz/MarkerArray") + display(rviz, "rviz/Marker"))


def test_stored_views_front_side_top_and_operator(rviz):
    names = [view["Name"] for view in rviz["Views"]["Saved"]]
    assert names == ["Front", "Side", "Top", "Operator (ROV camera)"]
