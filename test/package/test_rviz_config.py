"""rviz/raptor.rviz holds what the operator needs (issue: display config), and
rviz/raptor_camera.rviz, which display.launch camera:=true gives rviz, is the same with a
Camera display: without a camera that display only says "No Image". Its Camera display
draws the 3D scene over the picture (issue 12: "background and overlay"). The
*_preview.rviz pair (display.launch preview:=true) is the same two with the preview's
displays and the Publish Point tool: without raptor_preview nothing would feed them, so
they are only there with the preview. The preview arm is raptor_preview's markers, not a
RobotModel: before the first target there are no preview/ frames, and a RobotModel
would then be drawn unplaced (white, at the zero pose). The default views frame the arm's
whole reach and the vehicle's front (issue 19; rviz/raptor.rviz's comment derives them)."""
import math
import os

import numpy as np
import pytest
import yaml

from conftest import PACKAGE_DIR
from raptor_viz.model import data_files

BASE = "raptor.rviz"
WITH_CAMERA = "raptor_camera.rviz"
#: Each configuration with the preview -> the one without it.
WITH_PREVIEW = {"raptor_preview.rviz": BASE, "raptor_camera_preview.rviz": WITH_CAMERA}
ALL = [BASE, WITH_CAMERA] + sorted(WITH_PREVIEW)
#: The preview's displays (launch/preview.launch, docs/reach.md), by name.
PREVIEW_DISPLAYS = ("Preview (PREVIEW)", "Preview target (drag)", "Workspace envelope")
#: The views that show the whole arm (the operator's ROV camera view is close on purpose).
FRAMING_VIEWS = ("Current View", "Front", "Side", "Top")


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
    markers = display(rviz, "rviz/MarkerArray") + display(rviz, "rviz/Marker")
    assert all(d["Enabled"] for d in markers if d["Name"] != "Workspace envelope")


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
    assert envelope["Class"] == "rviz/Marker"
    assert envelope["Marker Topic"] == "raptor/workspace_envelope"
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


#: The arm's whole reach: the forearm, wrist and jaw-tip frames over the joint limits
#: (config/raptor/joint_limits.yaml), the elbow to 130 deg (past its 120 deg limit, as a
#: faulty elbow sensor reports it and rviz then draws it), and the vehicle's front
#: (config/vehicle/generic_workclass.yaml: the frame's front face at x -1.10 m, its
#: corners, the pilot camera and the lamps) which the arm can reach.
REACH_LINKS = ("forearm", "wrist_pitch", "wrist_yaw", "tool0")
ELBOW_AS_REPORTED_MAX_DEG = 130.0
#: "In frame": inside this fraction of the picture's half-height and half-width ...
IN_FRAME = 0.95
#: ... at rviz's own 3D view (700 x 630 px in its 1080 x 720 window: the narrowest; the
#: console's is wider, and rviz's Field of View is the vertical one, so a wider view
#: shows more at the sides and the same height).
ASPECT = 700.0 / 630.0
#: And not needlessly small: no further than this much more than the distance at which
#: the reach just fits, from the same focal point and angle.
FILLED = 1.15


@pytest.fixture(scope="module")
def arm_points(model):
    names = ("shoulder_azimuth", "shoulder_elevation", "elbow_pivot", "wrist_pitch",
             "wrist_yaw")
    bounds = {n: (model.joints[n].lower, model.joints[n].upper) for n in names}
    bounds["elbow_pivot"] = (0.0, math.radians(ELBOW_AS_REPORTED_MAX_DEG))
    rng = np.random.default_rng(19)
    samples = {n: rng.uniform(low, high, 60000) for n, (low, high) in bounds.items()}
    # and every corner and mid-point of the joint box, where the extremes are
    grid = np.stack(np.meshgrid(*[np.array([low, (low + high) / 2, high])
                                  for low, high in bounds.values()]), -1).reshape(-1, 5)
    positions = {n: np.concatenate([samples[n], grid[:, i]]) for i, n in enumerate(names)}
    points = np.concatenate([model.link_poses(link, positions)[:, :3, 3]
                             for link in REACH_LINKS])
    # the reach is as the data sheet's (1.64 m), or this test frames the wrong arm
    assert np.hypot(points[:, 0], points[:, 1]).max() == pytest.approx(1.64, rel=0.02)
    vehicle = data_files.load_yaml("generic_workclass.yaml", model="vehicle")["vehicle"]["shapes"]
    front = vehicle["frame"]["xyz"][0] + vehicle["frame"]["size"][0] / 2
    extra = [(front, y * vehicle["frame"]["size"][1] / 2, z)
             for y in (-1, 1)
             for z in (vehicle["skid"]["xyz"][2] - vehicle["skid"]["size"][2] / 2,
                       vehicle["frame"]["xyz"][2] + vehicle["frame"]["size"][2] / 2)]
    extra += [vehicle[k]["xyz"] for k in ("pilot_camera", "light_port", "light_starboard")]
    return np.concatenate([points, np.array(extra, dtype=float)])


def in_picture(view, points, aspect=ASPECT):
    """Where points fall in the view's picture: (x, y) per point, -1..1 from edge to edge
    (rviz's orbit camera: looks at the focal point from eye(view), z up, vertical Field
    of View), and their depth in front of the camera (m)."""
    focal = np.array([view["Focal Point"][k] for k in "XYZ"], dtype=float)
    camera = eye(view)
    forward = (focal - camera) / np.linalg.norm(focal - camera)
    right = np.cross(forward, (0.0, 0.0, 1.0))
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    relative = points - camera
    depth = relative @ forward
    half = math.tan(view["Field of View"] / 2.0)
    return np.stack([relative @ right / (depth * half * aspect),
                     relative @ up / (depth * half)], axis=-1), depth


def fits(view, points, aspect=ASPECT):
    where, depth = in_picture(view, points, aspect)
    return bool((depth > view["Near Clip Distance"]).all() and np.abs(where).max() <= IN_FRAME)


def just_fitting_distance(view, points):
    low, high = 0.1, 50.0
    for _ in range(40):
        middle = (low + high) / 2.0
        low, high = (low, middle) if fits(dict(view, Distance=middle), points) else (middle, high)
    return high


@pytest.mark.parametrize("name", FRAMING_VIEWS)
def test_the_view_shows_the_arm_s_whole_reach_and_the_vehicle_s_front(rviz, arm_points, name):
    view = views(rviz)[name]
    assert view["Class"] == "rviz/Orbit" and view["Target Frame"] == "base_link"
    where, _ = in_picture(view, arm_points)
    assert fits(view, arm_points), (name, np.abs(where).max(axis=0))
    # the console's wider 3D view (about 695 x 400 px) shows it too
    assert fits(view, arm_points, aspect=695.0 / 400.0)


@pytest.mark.parametrize("name", FRAMING_VIEWS)
def test_the_view_is_no_further_away_than_the_reach_needs(rviz, arm_points, name):
    view = views(rviz)[name]
    needed = just_fitting_distance(view, arm_points)
    assert view["Distance"] <= FILLED * needed, (name, view["Distance"], needed)


def test_the_framing_check_refuses_the_old_views(arm_points):
    """Focal point 0.8 m out at 2.4 m (the arm at the picture's right edge, the jaws out
    of its top at elbow 130 deg, the vehicle out of it), and 0.5 m out at 4.2 m (the
    reach behind the base out of the picture): the checks above must fail them."""
    current = views(load(BASE)["Visualization Manager"])["Current View"]
    for x, distance in ((0.8, 2.4), (0.5, 4.2)):
        old = dict(current, Distance=distance,
                   **{"Focal Point": {"X": x, "Y": 0.0, "Z": 0.3}})
        assert not fits(old, arm_points), (x, distance)
