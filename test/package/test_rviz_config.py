"""rviz/raptor.rviz holds what the operator needs (issue: display config), and
rviz/raptor_camera.rviz, which display.launch camera:=true gives rviz, is the same with a
Camera display: without a camera that display only says "No Image". Its Camera display
draws the 3D scene over the picture (issue 12: "background and overlay"). The
*_preview.rviz pair (display.launch preview:=true) is the same two with the preview's
displays and the Publish Point tool: without raptor_preview nothing would feed them, so
they are only there with the preview. The preview arm is raptor_preview's markers, not a
RobotModel: before the first target there are no preview/ frames, and a RobotModel
would then be drawn unplaced (white, at the zero pose). The default views frame the arm."""
import math
import os

import numpy as np
import pytest
import yaml

from conftest import PACKAGE_DIR

BASE = "raptor.rviz"
WITH_CAMERA = "raptor_camera.rviz"
#: Each configuration with the preview -> the one without it.
WITH_PREVIEW = {"raptor_preview.rviz": BASE, "raptor_camera_preview.rviz": WITH_CAMERA}
ALL = [BASE, WITH_CAMERA] + sorted(WITH_PREVIEW)
#: The preview's displays (launch/preview.launch, docs/reach.md), by name.
PREVIEW_DISPLAYS = ("Preview (PREVIEW)", "Preview target (drag)", "Workspace envelope")
#: The full-reach pose (docs/kinematics.md, "Tool length"; check_rviz_render's
#: REACHING): tool0 1.64 m from the azimuth axis, the data sheet's maximum reach.
FULL_REACH_DEG = {"shoulder_elevation": -75.0, "elbow_pivot": 120.0, "wrist_pitch": 45.0}
DATA_SHEET_REACH_M = 1.64
#: The views that show the whole arm (the operator's ROV camera view is close on purpose).
FRAMING_VIEWS = ("Current View", "Front", "Side", "Top")
#: "Frames the arm": the focal point is no further from the arm's farthest point than
#: this much more than half the arm's largest extent (the smallest sphere around the arm
#: is at least that large) ...
CENTRED = 1.10
#: ... and the view is no further away than this much more than the distance at which
#: that sphere just fits rviz's vertical field of view.
FILLED = 1.25


def load(name):
    with open(os.path.join(PACKAGE_DIR, "rviz", name)) as stream:
        return yaml.safe_load(stream)


@pytest.fixture(scope="module", params=ALL)
def rviz(request):
    return load(request.param)["Visualization Manager"]


@pytest.fixture(scope="module")
def base():
    return load(BASE)["Visualization Manager"]


@pytest.fixture(scope="module")
def with_camera():
    return load(WITH_CAMERA)["Visualization Manager"]


def display(rviz, cls):
    return [d for d in rviz["Displays"] if d["Class"] == cls]


def robot_models(rviz):
    """{name: display} of the RobotModel displays (not the preview's)."""
    return {d["Name"]: d for d in display(rviz, "rviz/RobotModel")
            if d["Name"] not in PREVIEW_DISPLAYS}


def without_preview(rviz):
    """The configuration with the preview's displays and tool taken out."""
    return dict(rviz, Displays=[d for d in rviz["Displays"] if d["Name"] not in PREVIEW_DISPLAYS],
                Tools=[t for t in rviz["Tools"] if t["Class"] != "rviz/PublishPoint"])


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


def test_warnings_and_tracer_are_shown(rviz):
    assert display(rviz, "rviz/MarkerArray")[0]["Marker Topic"] == "raptor/health_markers"
    assert display(rviz, "rviz/Marker")[0]["Marker Topic"] == "raptor/tool_trace"
    assert all(d["Enabled"] for d in display(rviz, "rviz/MarkerArray") + display(rviz, "rviz/Marker")
               if d["Name"] != "Workspace envelope")


def test_only_the_camera_configuration_has_a_camera_display(base, with_camera):
    assert display(base, "rviz/Camera") == [] and display(base, "rviz/Image") == []
    # the picture as it comes, calibrated or not (docs/camera.md: without a calibration
    # the Camera display has no camera_info and draws nothing) ...
    (picture,) = display(with_camera, "rviz/Image")
    assert picture["Image Topic"] == "camera/image_raw" and picture["Enabled"]
    # ... and the picture with the model over it
    (camera,) = display(with_camera, "rviz/Camera")
    assert camera["Image Topic"] == "camera/image_raw" and camera["Enabled"]
    # the model over the picture (camera/camera_info, camera_optical_frame: docs/camera.md)
    assert camera["Image Rendering"] == "background and overlay"
    assert 0.0 < camera["Overlay Alpha"] < 1.0


def test_the_camera_configuration_is_the_other_one_plus_its_camera(base, with_camera):
    """One configuration in two files: anything changed in one must be changed in the
    other (the views, the displays ...)."""
    without = dict(with_camera, Displays=[d for d in with_camera["Displays"]
                                          if d["Class"] not in ("rviz/Camera", "rviz/Image")])
    assert without == base
    panels = [load(name)["Panels"] for name in (BASE, WITH_CAMERA)]
    assert panels[0] == panels[1]


@pytest.mark.parametrize("name", sorted(WITH_PREVIEW))
def test_a_preview_configuration_is_the_other_one_plus_the_preview(name):
    """raptor_preview.rviz is raptor.rviz, raptor_camera_preview.rviz is
    raptor_camera.rviz, each with the same preview displays and the Publish Point tool."""
    preview, other = load(name), load(WITH_PREVIEW[name])
    assert without_preview(preview["Visualization Manager"]) == other["Visualization Manager"]
    assert preview["Panels"] == other["Panels"]
    assert [d for d in preview["Visualization Manager"]["Displays"]
            if d["Name"] in PREVIEW_DISPLAYS] == [
        d for d in load("raptor_preview.rviz")["Visualization Manager"]["Displays"]
        if d["Name"] in PREVIEW_DISPLAYS]


@pytest.mark.parametrize("name", sorted(WITH_PREVIEW))
def test_the_preview_is_a_translucent_prefixed_arm_with_its_marker_verdict_and_click(name):
    """launch/preview.launch's names: raptor/preview/markers (the verdict and the preview
    arm, nodes/preview.py), the interactive marker server raptor_preview,
    raptor/workspace_envelope (off until ticked), /clicked_point; and no RobotModel of the
    preview (robot_description_preview, prefix preview)."""
    rviz = load(name)["Visualization Manager"]
    shown = {d["Name"]: d for d in rviz["Displays"]}
    assert not {n for n in shown if n not in PREVIEW_DISPLAYS} & set(PREVIEW_DISPLAYS)
    arm = shown["Preview (PREVIEW)"]
    assert arm["Class"] == "rviz/MarkerArray" and arm["Enabled"] and arm["Value"]
    assert arm["Marker Topic"] == "raptor/preview/markers"
    assert [d["Name"] for d in rviz["Displays"] if d["Class"] == "rviz/RobotModel"
            and (d.get("TF Prefix") == "preview"
                                   or d["Robot Description"] == "robot_description_preview")] \
        == [], "a RobotModel of the preview is drawn unplaced before the first target"
    marker = shown["Preview target (drag)"]
    assert marker["Class"] == "rviz/InteractiveMarkers" and marker["Enabled"]
    assert marker["Update Topic"] == "raptor_preview/update"
    envelope = shown["Workspace envelope"]
    assert envelope["Class"] == "rviz/Marker" and envelope["Marker Topic"] == "raptor/workspace_envelope"
    assert envelope["Enabled"] is False and envelope["Value"] is False
    (click,) = [t for t in rviz["Tools"] if t["Class"] == "rviz/PublishPoint"]
    assert click["Topic"] == "/clicked_point"
    # rviz's Interact tool drags interactive markers: it stays the first, the default one
    assert rviz["Tools"][0]["Class"] == "rviz/Interact"
    # the measured arm comes first in the Displays panel, the preview after it
    names = [d["Name"] for d in rviz["Displays"]]
    assert names.index("RobotModel") < names.index("Preview (PREVIEW)")


def test_the_configurations_without_the_preview_have_nothing_of_it(base, with_camera):
    for rviz in (base, with_camera):
        assert not {d["Name"] for d in rviz["Displays"]} & set(PREVIEW_DISPLAYS)
        assert "robot_description_preview" not in str(rviz)
        assert not [t for t in rviz["Tools"] if t["Class"] == "rviz/PublishPoint"]


def test_stored_views_front_side_top_and_operator(rviz):
    names = [view["Name"] for view in rviz["Views"]["Saved"]]
    assert names == ["Front", "Side", "Top", "Operator (ROV camera)"]


# -- the default views frame the arm -------------------------------------------------------

def views(rviz):
    """{name: view} of the current view and the stored ones."""
    found = {"Current View": rviz["Views"]["Current"]}
    found.update((view["Name"], view) for view in rviz["Views"]["Saved"])
    return found


def eye(view):
    """Where rviz's orbit camera is: at Distance from the focal point, Yaw about z from
    +x, Pitch above the xy plane (rviz's OrbitViewController)."""
    yaw, pitch, distance = view["Yaw"], view["Pitch"], view["Distance"]
    focal = np.array([view["Focal Point"][k] for k in "XYZ"], dtype=float)
    return focal + distance * np.array([math.cos(yaw) * math.cos(pitch),
                                        math.sin(yaw) * math.cos(pitch), math.sin(pitch)])


@pytest.fixture(scope="module")
def arm_points(model):
    """Every link frame of the URDF at the zero pose (folded, the forearm's top highest)
    and at full reach (stretched out along base_link's x): the arm's extent."""
    reach = {name: math.radians(value) for name, value in FULL_REACH_DEG.items()}
    tool = model.link_poses("tool0", reach)[0, :3, 3]
    # the pose is the data sheet's full reach, or this test frames the wrong pose
    assert math.hypot(tool[0], tool[1]) == pytest.approx(DATA_SHEET_REACH_M, rel=0.02)
    return np.array([model.link_poses(link, positions)[0, :3, 3]
                     for positions in ({}, reach) for link in model.links])


def half_extent(points):
    return max(np.linalg.norm(a - b) for a in points for b in points) / 2.0


@pytest.mark.parametrize("name", FRAMING_VIEWS)
def test_the_view_is_centred_on_the_arm(rviz, arm_points, name):
    view = views(rviz)[name]
    assert view["Class"] == "rviz/Orbit" and view["Target Frame"] == "base_link"
    focal = np.array([view["Focal Point"][k] for k in "XYZ"], dtype=float)
    farthest = np.linalg.norm(arm_points - focal, axis=1).max()
    assert farthest <= CENTRED * half_extent(arm_points), (name, focal, farthest)


@pytest.mark.parametrize("name", FRAMING_VIEWS)
def test_the_view_shows_the_whole_arm_and_fills_the_picture(rviz, arm_points, name):
    """From the focal point's distance, a sphere holding the whole arm (stretched to its
    1.64 m reach, or folded) fits the vertical field of view, whatever the orbit's angle;
    and the view is not much further away than that (the arm is not small)."""
    view = views(rviz)[name]
    focal = np.array([view["Focal Point"][k] for k in "XYZ"], dtype=float)
    radius = np.linalg.norm(arm_points - focal, axis=1).max()
    just_fits = radius / math.sin(view["Field of View"] / 2.0)
    assert just_fits <= view["Distance"] <= FILLED * just_fits, (name, view["Distance"],
                                                                  just_fits)
    # and so every point is inside the view's cone (the smaller, vertical, field of view)
    camera = eye(view)
    axis = (focal - camera) / np.linalg.norm(focal - camera)
    for point in arm_points:
        direction = (point - camera) / np.linalg.norm(point - camera)
        angle = math.acos(min(1.0, float(direction @ axis)))
        assert angle < view["Field of View"] / 2.0, (name, point)


def test_the_framing_check_refuses_the_old_small_view(arm_points):
    """The view as it was (4.2 m away, focal point 0.5 m out): the arm a third of the
    picture. The checks above must fail it."""
    focal = np.array([0.5, 0.0, 0.3])
    radius = np.linalg.norm(arm_points - focal, axis=1).max()
    assert radius > CENTRED * half_extent(arm_points)
    assert 4.2 > FILLED * radius / math.sin(0.785 / 2.0)
