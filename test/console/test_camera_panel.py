"""The console's camera panel: the arm drawn over synthetic pictures (console/image.py,
pure), the panel's switch, opacity and age (Qt, offscreen), and the camera bridge's tf
lookups at the picture's stamp (a real tf2 buffer, fed by the test; no master)."""
import os
import shutil

import numpy as np
import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
from python_qt_binding.QtWidgets import QApplication  # noqa: E402

from raptor_viz.camera import projection  # noqa: E402
from raptor_viz.console import image  # noqa: E402
from raptor_viz.model import kinematics, transforms  # noqa: E402

INFO = {"K": [300.0, 0.0, 159.5, 0.0, 300.0, 119.5, 0.0, 0.0, 1.0], "D": [0.0] * 5,
        "width": 320, "height": 240, "distortion_model": "plumb_bob"}
CAMERA = projection.camera_model(INFO)
#: camera_link 1.6 m behind and 0.9 m above the base, pitched down to see the arm.
LINK = projection.pose_matrix((-1.6, 0.0, 0.9), (0.0, 0.35, 0.0))
OPTICAL = projection.optical_from_link(LINK)
Q = {name: value for name, value in zip(kinematics.ARM_JOINTS, (0.2, -0.9, 1.3, 0.4, 0.2, 0.5))}


def origins_in_optical(model, links, q=Q):
    """Each link's origin in camera_optical_frame, from the URDF's own FK."""
    to_optical = np.linalg.inv(OPTICAL)
    out = {}
    for link in links.chain + links.jaws:
        origin = model.link_poses(link, q)[0][:, 3]
        out[link] = tuple((to_optical @ origin)[:3])
    return out


@pytest.fixture(scope="module")
def links(model):
    return image.arm_links(model)


def test_the_links_drawn_are_the_chain_to_tool0_and_the_jaws(links, model):
    assert links.chain[0] == model.root and links.chain[-1] == "tool0"
    assert len(links.chain) == len(model.chain("tool0")) + 1
    assert links.gripper == model.chain("tool0")[-1].parent
    # the jaws hang from the gripper and are not on the way to tool0
    assert len(links.jaws) == 2 and not set(links.jaws) & set(links.chain)


def test_tool0_is_drawn_where_it_projects(links, model):
    drawing = image.arm_drawing(links, origins_in_optical(model, links), CAMERA)
    tool0 = model.link_poses("tool0", Q)[0][:3, 3]
    expected = projection.project(tool0, OPTICAL, CAMERA).pixels[0]
    assert np.allclose(drawing.tip, expected, atol=1e-9)
    assert len(drawing.segments) == len(links.chain) - 1 + len(links.jaws)
    # tool0 through the D-H model: the same pixel (the URDF and D-H agree)
    dh = kinematics.forward(np.array(list(Q.values())), kinematics.load_dh_table())[:3, 3]
    assert np.allclose(projection.project(dh, OPTICAL, CAMERA).pixels[0], expected, atol=1e-6)


def test_links_behind_the_lens_are_left_out(links, model):
    origins = origins_in_optical(model, links)
    x, y, z = origins["tool0"]
    origins["tool0"] = (x, y, -z)          # behind the camera
    drawing = image.arm_drawing(links, origins, CAMERA)
    assert drawing.tip is None
    # the segment to tool0 is gone (and the jaws, drawn along gripper -> tool0, may be)
    assert len(drawing.segments) < len(links.chain) - 1 + len(links.jaws)
    assert all(np.all(np.isfinite(end)) for segment in drawing.segments for end in segment)
    everything_behind = {name: (x, y, -abs(z)) for name, (x, y, z) in origins.items()}
    nothing = image.arm_drawing(links, everything_behind, CAMERA)
    assert nothing.segments == [] and nothing.tip is None


def grey(value=50, shape=(240, 320)):
    return np.full(shape, value, np.uint8)


def one_line():
    return image.ArmDrawing([((20.0, 120.0), (300.0, 120.0))], (160.0, 60.0), 320, 240)


def test_overlay_blends_the_arm_over_the_picture_at_the_opacity():
    shown = image.compose(grey(), one_line(), "overlay", 0.6)
    assert shown.shape == (240, 320, 3)
    on_line = shown[120, 160].astype(float)
    expected = 0.6 * np.array(image.ARM_RGB) + 0.4 * 50
    assert np.allclose(on_line, expected, atol=2)
    assert np.all(shown[200, 160] == 50)                  # off the arm: the picture
    assert np.all(image.compose(grey(), one_line(), "overlay", 0.0) == 50)


def test_picture_only_and_model_only():
    picture = image.compose(grey(), one_line(), "picture", 0.6)
    assert np.all(picture == 50)
    model = image.compose(grey(), one_line(), "model", 0.6)
    assert np.all(model[120, 160] == image.ARM_RGB)         # opaque, whatever the opacity
    assert np.all(model[200, 160] == image.BACKGROUND_RGB)  # no picture
    assert np.all(image.compose(grey(), None, "model", 0.6)[5, 5] == image.BACKGROUND_RGB)


def test_a_colour_picture_keeps_its_colours():
    picture = np.zeros((240, 320, 3), np.uint8)
    picture[:, :, 0] = 200
    shown = image.compose(picture, one_line(), "overlay", 1.0)
    assert tuple(shown[200, 10]) == (200, 0, 0)
    assert tuple(shown[120, 160]) == image.ARM_RGB


def test_a_drawing_for_another_size_is_refused():
    with pytest.raises(ValueError, match="camera_info is for 320x240 pixels, the picture "
                                         "is 640x480"):
        image.compose(grey(shape=(480, 640)), one_line(), "overlay", 0.5)


@pytest.mark.parametrize("mode, opacity", [("both", 0.5), ("overlay", 1.5)])
def test_a_bad_mode_or_opacity_is_refused(mode, opacity):
    with pytest.raises(ValueError):
        image.compose(grey(), one_line(), mode, opacity)


def test_the_age_says_stale_past_the_cameras_threshold():
    assert image.age_text(image.picture_age(99.92, 100.0), 1.0) == ("picture 0.08 s old", False)
    assert image.age_text(image.picture_age(96.6, 100.0), 1.0) == ("STALE picture 3.40 s old",
                                                                    True)
    assert image.age_text(image.picture_age(0.0, 100.0), 1.0)[1] is True   # unstamped
    assert image.picture_age(100.5, 100.0) == 0.0


# -- the widget --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def app():
    return QApplication.instance() or QApplication(["test_camera_panel"])


def view(stamp=100.0, drawing="line", pixels=None, note=""):
    from raptor_viz.console.camera_bridge import CameraView
    return CameraView(grey() if pixels is None else pixels, "mono8", 320, 240, stamp, None,
                      stamp, one_line() if drawing == "line" else drawing, note, True)


def pixel_of(qimage, x, y):
    colour = qimage.pixelColor(x, y)
    return colour.red(), colour.green(), colour.blue()


@pytest.fixture
def panel(app):
    from raptor_viz.console.camera_panel import CameraPanel
    widget = CameraPanel("camera/image_raw", stale_after=1.0)
    widget.resize(640, 520)
    widget.show()
    yield widget
    widget.close()


def test_the_panel_shows_the_overlay_and_switches(panel):
    assert not panel.has_image() and not panel.controls.isVisible()
    assert panel.set_frame(view(), now=100.05) is True
    assert panel.has_image() and panel.controls.isVisible()
    assert (panel.image.width(), panel.image.height()) == (320, 240)
    blended = pixel_of(panel.image, 160, 120)
    assert blended != (50, 50, 50) and blended != image.ARM_RGB
    panel.mode_buttons["model"].click()
    assert panel.mode == "model"
    assert pixel_of(panel.image, 160, 120) == image.ARM_RGB
    assert pixel_of(panel.image, 160, 200) == image.BACKGROUND_RGB
    panel.mode_buttons["picture"].click()
    assert pixel_of(panel.image, 160, 120) == (50, 50, 50)


def test_the_opacity_slider_moves_the_blend(panel):
    panel.set_frame(view(), now=100.0)
    panel.slider.setValue(100)
    assert pixel_of(panel.image, 160, 120) == image.ARM_RGB
    panel.slider.setValue(0)
    assert pixel_of(panel.image, 160, 120) == (50, 50, 50)
    assert panel.opacity == 0.0


def test_the_age_counts_and_turns_stale(panel):
    frame = view(stamp=100.0)
    panel.set_frame(frame, now=100.25)
    assert panel.age_label.text().startswith("picture 0.25 s old") and not panel.stale
    panel.set_frame(frame, now=103.5)           # the same picture, later: it ages
    assert panel.age_label.text().startswith("STALE picture 3.50 s old") and panel.stale
    panel.set_frame(view(stamp=103.45), now=103.5)
    assert not panel.stale


def test_without_camera_info_the_picture_is_shown_and_the_panel_says_why(panel):
    panel.set_frame(view(drawing=None, note="no camera_info on camera/camera_info: "
                                            "overlay off"), now=100.0)
    assert pixel_of(panel.image, 160, 120) == (50, 50, 50)
    assert "no camera_info on camera/camera_info: overlay off" in panel.age_label.text()


def test_a_ros_bridge_frame_without_a_stamp_still_shows(panel):
    from raptor_viz.console.ros_bridge import CameraFrame
    frame = CameraFrame(grey(90), "mono8", 320, 240, 100.0, None)
    assert panel.set_frame(frame, now=100.1)
    assert pixel_of(panel.image, 160, 120) == (90, 90, 90)
    assert panel.age_label.text().startswith("received 0.10 s old")


def test_an_undecodable_frame_shows_its_error(panel):
    from raptor_viz.console.camera_bridge import CameraView
    bad = CameraView(None, "yuv422", 320, 240, 100.0, "unsupported image encoding 'yuv422'",
                     100.0, None, "", True)
    panel.set_frame(bad, now=100.0)
    assert not panel.has_image() and "yuv422" in panel.picture.text()


# -- the bridge --------------------------------------------------------------------------

def transform(parent, child, matrix, stamp):
    import rospy
    from geometry_msgs.msg import TransformStamped
    message = TransformStamped()
    message.header.frame_id, message.child_frame_id = parent, child
    message.header.stamp = rospy.Time.from_sec(stamp)
    t = message.transform.translation
    t.x, t.y, t.z = matrix[:3, 3]
    r = message.transform.rotation
    r.x, r.y, r.z, r.w = transforms.quaternion_from_matrix(matrix[:3, :3])
    return message


class Subscribers(object):
    def __init__(self):
        self.callbacks = {}

    def __call__(self, topic, kind, callback, **options):
        self.callbacks[topic] = callback
        return self

    def unregister(self):
        pass


@pytest.mark.usefixtures("ros_wall_clock")
def test_the_bridge_draws_the_arm_of_the_pictures_stamp(model):
    import rospy
    import tf2_ros
    from sensor_msgs.msg import CameraInfo, Image
    from raptor_viz.console import camera_bridge

    links = image.arm_links(model)
    buffer = tf2_ros.Buffer(debug=False)   # debug: a service, which needs a master
    # the arm at Q at t = 10 s and folded (all zero) at t = 20 s; the camera fixed
    for stamp, q in ((10.0, Q), (20.0, {})):
        for link in links.chain[1:] + links.jaws:
            buffer.set_transform(transform("base_link", link, model.link_poses(link, q)[0],
                                           stamp), "test")
    buffer.set_transform_static(transform("base_link", "camera_optical_frame", OPTICAL, 0.0),
                                "test")
    subscribers = Subscribers()
    bridge = camera_bridge.CameraBridge("camera/image_raw", tf_buffer=buffer,
                                        subscribe=subscribers, model=model)
    assert set(subscribers.callbacks) == {"camera/image_raw", "camera/camera_info"}
    picture = Image(height=240, width=320, encoding="mono8", step=320, data=bytes(320 * 240))
    picture.header.frame_id = "camera_optical_frame"
    picture.header.stamp = rospy.Time.from_sec(10.0)
    subscribers.callbacks["camera/image_raw"](picture)
    first = bridge.drain()
    assert first.drawing is None and first.overlay_note.startswith("no camera_info")
    info = CameraInfo(width=320, height=240, K=INFO["K"], D=INFO["D"],
                      distortion_model="plumb_bob")
    subscribers.callbacks["camera/camera_info"](info)
    picture2 = Image(height=240, width=320, encoding="mono8", step=320, data=bytes(320 * 240))
    picture2.header = picture.header
    subscribers.callbacks["camera/image_raw"](picture2)
    at_ten = bridge.drain()
    assert at_ten is bridge.drain()                 # the same view until a new picture
    assert at_ten.stamp == 10.0 and at_ten.tf_at_stamp and at_ten.overlay_note == ""
    tool0 = model.link_poses("tool0", Q)[0][:3, 3]
    assert np.allclose(at_ten.drawing.tip, projection.project(tool0, OPTICAL, CAMERA).pixels[0],
                       atol=1e-6)
    # a picture newer than tf's newest pose: the newest (folded, t = 20 s), said so
    later = Image(height=240, width=320, encoding="mono8", step=320, data=bytes(320 * 240))
    later.header.frame_id = "camera_optical_frame"
    later.header.stamp = rospy.Time.from_sec(25.0)
    subscribers.callbacks["camera/image_raw"](later)
    newest = bridge.drain()
    folded = model.link_poses("tool0", {})[0][:3, 3]
    assert not newest.tf_at_stamp
    assert np.allclose(newest.drawing.tip, projection.project(folded, OPTICAL, CAMERA).pixels[0],
                       atol=1e-6)
    # a picture of another size than camera_info's: no overlay, and why
    small = Image(height=120, width=160, encoding="mono8", step=160, data=bytes(160 * 120))
    small.header = picture.header
    subscribers.callbacks["camera/image_raw"](small)
    assert "camera_info is for 320x240 pixels, the picture is 160x120" in \
        bridge.drain().overlay_note


def test_camera_info_is_the_image_topics_sibling():
    from raptor_viz.console import camera_bridge
    assert camera_bridge.info_topic("camera/image_raw") == "camera/camera_info"
    assert camera_bridge.info_topic("/rov/cam/image") == "/rov/cam/camera_info"
    assert camera_bridge.info_topic("image") == "camera_info"


def murky_water(drawing, seed=0):
    """A 640 x 480 RGB picture of turbid water (green-grey, darker at the bottom, noise and
    silt specks) with the arm faint in it: drawing's segments thick, blurred and of low
    contrast, the arm as a camera would show it in the murk. Everything stays darker than
    the panel's white tool0 ring (whose pixels the test finds as min(RGB) > 150)."""
    import cv2
    rng = np.random.default_rng(seed)
    shade = np.linspace(110, 50, 480)[:, None, None] + rng.normal(0, 10, (480, 640, 1))
    water = shade * np.array([0.55, 0.8, 0.7])
    arm = np.zeros((480, 640), float)
    for a, b in drawing.segments:
        cv2.line(arm, tuple(int(round(c)) for c in a), tuple(int(round(c)) for c in b), 1.0,
                 30, cv2.LINE_AA)
    arm = cv2.GaussianBlur(arm, (0, 0), 6.0)[:, :, None] * 0.4
    water = water * (1 - arm) + arm * np.array([120.0, 118.0, 85.0])
    silt = np.zeros((480, 640), float)
    for _ in range(320):
        cv2.circle(silt, (int(rng.uniform(0, 640)), int(rng.uniform(0, 480))),
                   int(rng.choice([1, 1, 1, 2, 4])), float(rng.uniform(8, 30)), -1, cv2.LINE_AA)
    water += cv2.GaussianBlur(silt, (0, 0), 1.2)[:, :, None] * np.array([0.8, 1.0, 0.95])
    return np.clip(water, 0, 140).astype(np.uint8)


def test_the_panel_draws_tool0_where_the_camera_sees_it(panel, model, links):
    """The whole way: the URDF's link origins at Q, seen by a 640 x 480 camera, drawn by the
    panel and scaled into it; the ring round tool0 is centred on tool0's projection,
    within a screen pixel. The picture is murky water with the arm faint in it; the grab
    is kept (build/screenshots/console_camera_panel.png; with RAPTOR_DOC_PICTURES=1 also
    docs/images/console_overlay.png)."""
    from raptor_viz.console.camera_bridge import CameraView
    from raptor_viz.model import data_files
    camera = projection.camera_model(dict(INFO, K=[600.0, 0, 319.5, 0, 600.0, 239.5, 0, 0, 1],
                                          width=640, height=480))
    drawing = image.arm_drawing(links, origins_in_optical(model, links), camera)
    water = murky_water(drawing)
    panel.set_frame(CameraView(water, "rgb8", 640, 480, 100.0, None, 100.0, drawing, "",
                               True), now=100.04)
    panel.set_opacity(1.0)
    panel.resize(800, 640)
    QApplication.processEvents()
    shown = panel.picture.grab().toImage()
    pixmap = panel.picture.pixmap()
    scale = pixmap.width() / 640.0
    # where the label put the picture: the box of what is not the panel's background
    columns = [x for x in range(shown.width())
               if pixel_of(shown, x, shown.height() // 2) != image.BACKGROUND_RGB]
    rows = [y for y in range(shown.height())
            if pixel_of(shown, shown.width() // 2, y) != image.BACKGROUND_RGB]
    left, top = columns[0], rows[0]
    assert (columns[-1] - left + 1, rows[-1] - top + 1) == (pixmap.width(), pixmap.height())
    u, v = drawing.tip
    expected = np.array([left + (u + 0.5) * scale - 0.5, top + (v + 0.5) * scale - 0.5])
    ring = []
    radius = 3 * 2 * scale      # the ring's radius: 3 line widths, 2 px at 640 px wide
    for y in range(int(expected[1] - 2 * radius), int(expected[1] + 2 * radius) + 1):
        for x in range(int(expected[0] - 2 * radius), int(expected[0] + 2 * radius) + 1):
            if min(pixel_of(shown, x, y)) > 150:      # light grey to white: the ring
                ring.append((x, y))
    folder = os.path.join(data_files.package_dir(), "build", "screenshots")
    os.makedirs(folder, exist_ok=True)
    assert len(ring) > 10
    assert np.linalg.norm(np.mean(ring, axis=0) - expected) < 1.0, np.mean(ring, axis=0) - expected
    panel.set_opacity(0.6)
    QApplication.processEvents()
    shot = os.path.join(folder, "console_camera_panel.png")
    assert panel.grab().save(shot)
    if os.environ.get("RAPTOR_DOC_PICTURES") == "1":   # the docs' copy, on request only
        shutil.copyfile(shot, os.path.join(data_files.package_dir(), "docs", "images",
                                           "console_overlay.png"))


def test_the_bridge_s_own_tf_refuses_what_would_end_the_console_or_cut_the_arm(model):
    """Its own buffer is nodes.tf_buffer.CheckedBuffer with the URDF's tree: a tf stamped
    from 2038 on would end the console (tf2 crashes), one naming tool0 under another
    parent would cut the overlay's tool0 off the arm."""
    from raptor_viz.console import camera_bridge
    from raptor_viz.nodes import tf_buffer
    bridge = camera_bridge.CameraBridge("camera/image_raw", subscribe=Subscribers(),
                                        model=model)
    buffer = bridge._buffer
    assert isinstance(buffer, tf_buffer.CheckedBuffer)
    buffer.clock = lambda: 1000.0
    junk = transform("junk", "tool0", np.eye(4), 999.0)
    late = transform(model.joints[[n for n, j in model.joints.items()
                                   if j.child == "tool0"][0]].parent, "tool0", np.eye(4),
                     2.0 ** 31)
    assert buffer.set_transform(junk, "fuzz") is False
    assert buffer.set_transform_static(late, "fuzz") is False
    assert buffer.refused == 2
    bridge.close()
