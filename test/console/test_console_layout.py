"""A console whose layout never moves (issue 19, item 4): the window built at 1280x800 and
at 1024x768, offscreen and without rviz or ROS (a bridge of plain data), fed the
longest texts it can be given at once (every part of the display silent or stopped, with
long reasons and node names, so that the clearance badge says "CLEARANCE NOT CHECKED" with
long link names; a long link message, every joint with every flag and not a number, a
stopped recording's long reason, the preview's verdict, the master arm's commands, a
camera picture) and, for comparison, short ones. Once its layout has settled, the banner
is as high as with short texts, each of its badges takes at most BADGE_SHARE of its width
and its detail keeps DETAIL_SHARE, the 3D view is at least half the window's height, the
window is no larger than the screen it was given, and no two of the plots' labels (joint
name and value, axis unit, the clearance's) overlap or leave their plot."""
import math
import os

import numpy as np
import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
from python_qt_binding.QtCore import QPoint, QRect  # noqa: E402
from python_qt_binding.QtWidgets import QApplication  # noqa: E402

from raptor_viz.console import link_banner, table_model  # noqa: E402
from raptor_viz.console.preview_model import PreviewReport  # noqa: E402
from raptor_viz.console.ros_bridge import (  # noqa: E402
    Batch, CameraFrame, ClearanceSample, JointSample, RecordingStatus)
from raptor_viz.console.window import ConsoleWindow  # noqa: E402
from raptor_viz.display import liveness  # noqa: E402
from raptor_viz.link import health, severity  # noqa: E402
from raptor_viz.model import joints  # noqa: E402

NOW = 1000.0
SCREENS = ((1280, 800), (1024, 768))
EVERY_FLAG = sum(health.FLAG_NAMES)
LONG_LINK = ("serial link /dev/serial/by-id/usb-FTDI_FT232R_USB_UART_A50285BI-if00-port0: "
             "37 frames with a bad checksum in the last second, resynchronising on the start "
             "byte; 12 frames shorter than the protocol's 21 bytes; device clock jumped back")
LONG_RECORDING = ("recording stopped: /media/operator/dive-archive/2026-12-22/raptor/"
                  "dive42-manipulator-raw-serial-capture.raw: No space left on device")
LONG_STOPPED = ("config/vehicle/generic_workclass_with_tool_skid.yaml: vehicle.shapes[12]"
                ".size must be > 0 (a box of the port skid's manipulator tool basket)")
LONG_NODE = "raptor_manipulator_camera_bracket_overlay_publisher_port_side"
LONG_VERDICT = ("PREVIEW: out of reach by 0.210 m; nearest solution blocked by "
                "shoulder_elevation at its limit and wrist_pitch near its limit")


class Bridge(object):
    """What ConsoleWindow reads of a RosBridge: drain() -> the next Batch."""

    def __init__(self, batches):
        self.batches = batches
        self.index = 0

    def drain(self):
        batch = self.batches[min(self.index, len(self.batches) - 1)]
        self.index += 1
        return batch


def joint_samples(names, stamps, value):
    return [JointSample(t, t, tuple(names), tuple([value] * len(names))) for t in stamps]


def short_batches(names):
    """A healthy arm: LINK OK, a short message, a fresh clearance, no recording."""
    report = table_model.HealthReport(
        received_at=NOW, link_state=health.LINK_OK, link_message="ok", frame_rate=100.0,
        last_frame_age=0.01, frames=100, dropped=0, rejected=0,
        joints={name: (0, 0.5, 0.0) for name in names},
        tracking_error={name: 0.0 for name in names})
    clearance = ClearanceSample(NOW, NOW, severity.OK, 0.3, "jaw", "hull")
    stamps = np.arange(NOW - 5.0, NOW, 0.05)
    return [Batch(joints=joint_samples(names, stamps, 0.1), health=report, camera=None,
                  joint_rate=100.0, health_received=1, acknowledged=None, commands=(),
                  recording=None, clearances=[clearance], clearance=clearance)]


def worst_silences():
    """Every part of the display silent for long (one stopped with a long reason, one
    with a long name the launch expects), and tf far behind: display.liveness's own."""
    clock = {"now": NOW - 100.0}
    watch = liveness.Liveness(liveness.load(), list(liveness.PARTS) + [LONG_NODE],
                              wall=lambda: clock["now"])
    for node in liveness.PARTS:
        watch.on_status("%s: Status" % node)
    clock["now"] = NOW
    watch.on_status("raptor_preview: " + liveness.STOPPED_TASK, severity.ERROR, LONG_STOPPED)
    watch.tf_lag = 123.4
    return tuple(watch.silences())


def worst_batches(names):
    """Every text as long as it gets: all flags on every joint, not a number, an old
    clearance with long link names, a stopped recording, every part silent, a preview,
    commands, a picture."""
    report = table_model.HealthReport(
        received_at=NOW, link_state=health.LINK_STALE, link_message=LONG_LINK,
        frame_rate=123456.0, last_frame_age=12.5, frames=123456789, dropped=98765432,
        rejected=87654321, joints={name: (EVERY_FLAG, -1.0, 99.0) for name in names},
        tracking_error={name: math.nan for name in names})
    old = NOW - 37.5       # a clearance figure long gone: "CLEARANCE ?" and its last
    clearance = ClearanceSample(old, old, severity.ERROR, -0.0042,
                                "forearm_with_camera_bracket_and_cable_guide",
                                "vehicle/hull_port_skid_and_tool_basket")
    stamps = np.arange(NOW - 20.0, NOW - 10.0, 0.05)    # stale by now
    arm = [n for n in names if n != "jaw"]
    preview = PreviewReport(
        received=NOW, verdict_text=LONG_VERDICT[len("PREVIEW: "):], names=arm,
        measured=[0.0] * len(arm), preview=[0.5] * len(arm), delta=[0.5] * len(arm),
        levels=[severity.ERROR] * len(arm), flags=["blocked"] * len(arm))
    picture = np.full((480, 640, 3), 90, dtype=np.uint8)
    camera = CameraFrame(picture, "rgb8", 640, 480, NOW, None)
    return [Batch(joints=joint_samples(names, stamps, math.nan), health=report,
                  camera=camera, joint_rate=123456.0, health_received=1, acknowledged=None,
                  commands=joint_samples(names, stamps, -3.0),
                  recording=RecordingStatus(severity.ERROR, LONG_RECORDING, NOW),
                  clearances=[clearance], clearance=clearance, preview=preview,
                  silences=worst_silences(), watched=tuple(liveness.PARTS) + (LONG_NODE,))]


@pytest.fixture(scope="module")
def app():
    return QApplication.instance() or QApplication(["test_console_layout"])


def settle(app, window, ticks=6):
    """A few updates and redraws, with Qt's events (layouts, resizes) between them."""
    for _ in range(ticks):
        window.plots_due_at = -math.inf
        window.tick()
        for _ in range(3):
            app.processEvents()


def build(app, batches, screen):
    """The window at the screen's size, as raptor_console places it, then settled."""
    window = ConsoleWindow(Bridge(batches), joints.load(), rviz_config="",
                           clock=lambda: NOW, rviz=False)
    window.timer.stop()            # ticked here
    window.setGeometry(0, 0, screen[0], screen[1])
    window.show()
    app.processEvents()
    window.arrange()
    settle(app, window)
    window.arrange()               # as after a resize: the splitters for the settled size
    settle(app, window)
    return window


def global_rect(widget):
    return QRect(widget.mapToGlobal(QPoint(0, 0)), widget.size())


def text_rect(view, text_item):
    """A QGraphicsTextItem's text (without its document's empty margin) as a rectangle
    on the screen; view: the QGraphicsView that shows it."""
    margin = text_item.document().documentMargin()
    text = text_item.boundingRect().adjusted(margin, margin, -margin, -margin)
    rect = view.mapFromScene(text_item.mapToScene(text)).boundingRect()
    return QRect(view.mapToGlobal(rect.topLeft()), rect.size())


def plot_labels(window):
    """(what, rectangle on the screen, rectangle of its plot area) of every plot label:
    each joint's name-and-value label and unit, the clearance plot's label and unit."""
    labels = []
    plots = [(p.display_name, p.plot, p.label, window.plots.graphics)
             for p in window.plots.plots]
    plots.append(("clearance", window.clearance_plot.plot, window.clearance_plot.label,
                  window.clearance_plot.graphics))
    for name, plot, label, view in plots:
        area = global_rect(view)
        labels.append(("%s label" % name, text_rect(view, label.item), area))
        unit = plot.getAxis("left").label
        labels.append(("%s unit" % name, text_rect(view, unit), area))
    return labels


def measure(window):
    return {"window": (window.width(), window.height()),
            "minimum": (window.minimumSizeHint().width(), window.minimumSizeHint().height()),
            "banner": window.banner.height(),
            "rviz": window.rviz.height(),
            "share": window.rviz.height() / float(window.height())}


@pytest.fixture(params=SCREENS, ids=["%dx%d" % s for s in SCREENS])
def screens(request, app):
    """The window with short texts and with the worst, at one screen size."""
    names = list(joints.load())
    short = build(app, short_batches(names), request.param)
    worst = build(app, worst_batches(names), request.param)
    yield request.param, short, worst
    short.close()
    worst.close()


def test_the_worst_texts_are_the_ones_meant(screens):
    """The worst window does show all of them (else the checks below prove nothing)."""
    screen, short, worst = screens
    assert worst.banner.clearance.isVisible() and worst.banner.recording.isVisible()
    assert worst.banner.silent.isVisible() and not short.banner.silent.isVisible()
    # and LONG_NODE, and tf; not raptor_clearance, which the clearance badge says
    count = len(liveness.PARTS) + 2 - 1
    assert worst.banner.silent.text().startswith("%d PARTS SILENT\n" % count)
    assert LONG_STOPPED in worst.banner.silent.text() and LONG_NODE in worst.banner.silent.text()
    assert worst.banner.clearance.text().startswith("CLEARANCE NOT CHECKED\nraptor_clearance")
    assert LONG_RECORDING in worst.banner.recording.text()
    assert LONG_LINK in worst.banner.detail.text()
    assert worst.preview.isVisible() and worst.camera.has_image()
    assert worst.clearance_plot.isVisible()
    assert all(r.flags == EVERY_FLAG and "not a number" in r.flags_text and
               "not measured" in r.flags_text and "jumped, not back" in r.flags_text
               for r in worst.rows)
    assert all(p.commanded_text is not None for p in worst.plots.plots)


def test_the_banner_keeps_its_height_with_the_longest_texts(screens):
    screen, short, worst = screens
    assert worst.banner.height() == short.banner.height(), (measure(short), measure(worst))


def test_no_badge_takes_more_than_its_share_of_the_banner(screens):
    """The badges are cut to BADGE_SHARE of the banner's width each, so that the link's
    detail keeps DETAIL_SHARE of it with all of them shown at their longest."""
    screen, short, worst = screens
    banner = worst.banner
    badges = [banner.silent, banner.clearance, banner.recording]
    assert all(badge.isVisible() for badge in badges)
    for badge in badges:
        assert badge.width() <= link_banner.BADGE_SHARE * banner.width() + 1, (
            badge.objectName(), badge.width(), banner.width())
        assert badge.shown_lines()[-1].endswith("\u2026"), badge.objectName()   # it is cut
    assert banner.detail.width() >= int(link_banner.DETAIL_SHARE * banner.width())
    assert banner.geometry().right() <= worst.width()


def test_the_3d_view_keeps_half_the_window(screens):
    screen, short, worst = screens
    for window in (short, worst):
        assert window.rviz.height() >= 0.5 * window.height(), measure(window)


def test_the_window_is_never_larger_than_the_screen(screens):
    screen, short, worst = screens
    for window in (short, worst):
        size = measure(window)
        assert size["window"][0] <= screen[0] and size["window"][1] <= screen[1], size
        assert size["minimum"][0] <= screen[0] and size["minimum"][1] <= screen[1], size


def test_no_two_plot_labels_overlap_or_leave_their_plot(screens):
    screen, short, worst = screens
    for window in (short, worst):
        labels = plot_labels(window)
        for what, rect, area in labels:
            assert rect.width() > 0 and rect.height() > 0, what
            assert area.contains(rect), (what, rect, area)
        for index, (what, rect, _) in enumerate(labels):
            for other, other_rect, _ in labels[index + 1:]:
                assert not rect.intersects(other_rect), (what, rect, other, other_rect)


def test_the_tables_texts_are_all_in_its_tooltips(screens):
    """A flags text too long for its column is cut; its tooltip has it whole."""
    screen, short, worst = screens
    flags = worst.table.horizontalHeader().count() - 1
    for row, joint_row in enumerate(worst.rows):
        assert worst.table.item(row, flags).toolTip() == joint_row.flags_text
