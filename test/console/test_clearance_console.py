"""The console shows raptor_clearance's figure (issue 10): RosBridge queues raptor/clearance
as ClearanceSamples (every one, and the newest for the banner); the banner's badge says
the minimum clearance and its pair in the severity table's colour, "CLEARANCE ?" in amber
once no figure came for a second (never an old OK), and nothing without raptor_clearance;
the clearance plot draws the figures over the joint plots' time window with the
thresholds of clearance.yaml. Qt runs offscreen; rospy's Subscriber and clock are replaced.
"""
import os

import numpy as np
import pytest
import rospy

from raptor_viz.clearance import thresholds as thresholds_module
from raptor_viz.console import link_banner, ros_bridge, table_model
from raptor_viz.console.palette import BANNER_COLOURS
from raptor_viz.link import health as health_module, severity
from raptor_viz.msg import Clearance

NOW = 1000.0


@pytest.fixture
def bridge(monkeypatch):
    clock = {"now": NOW}
    subscribed = []
    monkeypatch.setattr(rospy, "Subscriber",
                        lambda topic, kind, callback, **kwargs: subscribed.append(
                            (topic, kind, callback)) or topic)
    monkeypatch.setattr(rospy, "get_time", lambda: clock["now"])
    made = ros_bridge.RosBridge()
    made.clock, made.subscribed = clock, subscribed
    return made


def clearance(stamp, distance, level=Clearance.OK, a="forearm", b="vehicle/hull"):
    message = Clearance(level=level, min_distance=distance, link_a=a, link_b=b)
    message.header.stamp = rospy.Time.from_sec(stamp)
    return message


def sample(distance, level=severity.OK, received=NOW, a="forearm", b="vehicle/hull"):
    return ros_bridge.ClearanceSample(received, received, level, distance, a, b)


def test_the_bridge_subscribes_to_the_clearance_and_queues_every_figure(bridge):
    (callback,) = [c for t, k, c in bridge.subscribed if t == "raptor/clearance"]
    assert callback == bridge._on_clearance and bridge.topics["clearance"] == "/raptor/clearance"
    assert [k for t, k, c in bridge.subscribed if t == "raptor/clearance"] == [Clearance]
    batch = bridge.drain()
    assert batch.clearance is None and batch.clearances == []       # none heard: none shown
    for index in range(10):
        bridge._on_clearance(clearance(999.0 + index * 0.01, 0.2 - index * 0.01))
    batch = bridge.drain()
    assert [s.stamp for s in batch.clearances] == pytest.approx(
        [999.0 + i * 0.01 for i in range(10)])
    assert batch.clearance == batch.clearances[-1]
    assert batch.clearance.min_distance == pytest.approx(0.11)
    assert (batch.clearance.link_a, batch.clearance.link_b) == ("forearm", "vehicle/hull")
    assert batch.clearance.received == NOW
    again = bridge.drain()
    assert again.clearances == [] and again.clearance == batch.clearance    # newest kept


def test_without_a_clearance_topic_nothing_is_subscribed(monkeypatch):
    subscribed = []
    monkeypatch.setattr(rospy, "Subscriber", lambda topic, *a, **k: subscribed.append(topic))
    quiet = ros_bridge.RosBridge(clearance_topic="")
    assert "raptor/clearance" not in subscribed and quiet.topics["clearance"] == ""


@pytest.fixture(scope="module")
def app():
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from python_qt_binding.QtWidgets import QApplication
    return QApplication.instance() or QApplication(["test_clearance_console"])


@pytest.fixture
def banner(app):
    return link_banner.LinkBanner()


def test_no_clearance_node_no_badge(banner):
    banner.set_clearance(None, NOW)
    assert banner.clearance.isHidden()
    assert link_banner.clearance_text(None, NOW) is None


@pytest.mark.parametrize("level,distance,title,detail", [
    (severity.OK, 0.412, "CLEARANCE +0.412 m", "forearm \u2194 vehicle/hull"),
    (severity.WARN, 0.061, "CLEARANCE +0.061 m", "forearm \u2194 vehicle/hull"),
    (severity.ERROR, -0.004, "CLEARANCE -0.004 m", "forearm \u2194 vehicle/hull (overlap)"),
])
def test_the_badge_says_the_distance_and_pair_in_the_levels_colour(banner, level, distance,
                                                                   title, detail):
    banner.set_clearance(sample(distance, level), NOW + 0.5)
    assert not banner.clearance.isHidden()
    assert banner.clearance.text() == "%s\n%s" % (title, detail)
    assert BANNER_COLOURS[level] in banner.clearance.styleSheet()


def test_an_old_ok_is_never_shown_as_ok(banner):
    old = sample(0.412, severity.OK)
    banner.set_clearance(old, NOW + 0.9)
    assert banner.clearance.text().startswith("CLEARANCE +0.412 m")
    banner.set_clearance(old, NOW + link_banner.CLEARANCE_TIMEOUT_S + 0.2)
    assert banner.clearance.text().startswith(
        "CLEARANCE ?\nclearance unknown: raptor_clearance silent for 1.2 s; its last: +0.412 m")
    assert BANNER_COLOURS[severity.WARN] in banner.clearance.styleSheet()
    assert BANNER_COLOURS[severity.OK] not in banner.clearance.styleSheet()


def health(link_state=health_module.LINK_OK, received_at=NOW, age=0.01):
    return table_model.HealthReport(
        received_at=received_at, link_state=link_state, link_message="x", frame_rate=100.0,
        last_frame_age=age, frames=1, dropped=0, rejected=0, joints={})


def test_an_old_figure_blames_the_stale_link_not_raptor_clearance():
    """Issue 19: while the link was stale the console said "no word from
    raptor_clearance"; raptor_clearance ran and simply got no poses."""
    old = sample(0.412, severity.OK)
    later = NOW + 12.0
    stale = health(health_module.LINK_STALE, received_at=later - 0.05, age=11.9)
    title, detail, level = link_banner.clearance_text(old, later, stale)
    assert title == "CLEARANCE ?" and level == severity.WARN
    assert detail.startswith("clearance unknown: no pose for 12 s (link stale); its last")
    lost = health(received_at=NOW)
    _, detail, _ = link_banner.clearance_text(old, later, lost)
    assert detail.startswith("clearance unknown: no health report for 12 s "
                             "(raptor_serial_node silent)")
    fine = health(received_at=later - 0.05)
    _, detail, _ = link_banner.clearance_text(old, later, fine)
    assert detail.startswith("clearance unknown: raptor_clearance silent for 12 s")


def test_a_pose_without_a_joint_says_the_clearance_is_incomplete():
    partial = sample(0.2, severity.OK)._replace(not_checked_joints=("wrist_yaw",))
    _, detail, _ = link_banner.clearance_text(partial, NOW + 0.1)
    assert detail.endswith("; clearance incomplete: wrist_yaw not measured")


def test_no_pair_checked_says_so():
    title, detail, level = link_banner.clearance_text(
        sample(float("inf"), severity.OK, a="", b=""), NOW)
    assert (title, detail, level) == ("CLEARANCE \u2014", "no pair checked", severity.OK)


@pytest.fixture
def plot(app):
    from raptor_viz.console import clearance_plot
    widget = clearance_plot.ClearancePlot()
    widget.resize(600, clearance_plot.HEIGHT_PX)
    yield widget
    widget.close()
    widget.deleteLater()


def line_heights(widget):
    return {key: line.line().y1() for key, line in widget.lines.items()}


def test_the_plot_is_hidden_until_a_figure_comes_and_draws_the_thresholds(plot):
    loaded = thresholds_module.load()
    assert plot.isHidden()
    assert not plot.refresh((-30.0, 0.0), 970.0, 200, NOW)     # nothing to draw
    assert line_heights(plot) == {"warn_distance_m": loaded.warn_distance_m,
                                  "self_warn_distance_m": loaded.self_warn_distance_m,
                                  "contact_distance_m": loaded.contact_distance_m}
    plot.add([sample(0.3, received=NOW)])
    assert not plot.isHidden()


def test_the_plot_follows_the_joint_plots_window_and_breaks_where_nothing_was_checked(plot):
    stamps = NOW - 20.0 + np.arange(2000) * 0.01
    distances = np.linspace(0.4, -0.01, stamps.size)
    distances[1000:1100] = np.inf                 # no pair checked for a second: a gap
    plot.add([ros_bridge.ClearanceSample(t, t, severity.OK, float(d), "forearm", "seabed")
              for t, d in zip(stamps, distances)])
    origin = NOW - 25.0
    assert plot.refresh((0.0, 10.0), origin, 2000, NOW)
    assert tuple(plot.plot.vb.viewRange()[0]) == pytest.approx((0.0, 10.0))
    x, y = plot.curve.getData()
    assert x.min() >= -0.02 and x.max() <= 10.02                # only the window's figures
    assert x.min() < 5.02                                        # they start at stamp - origin
    assert not np.isnan(y).any()                                 # no gap in 5..15 s
    plot.refresh((0.0, 25.0), origin, 2000, NOW)
    x, y = plot.curve.getData()
    assert np.isnan(y).sum() >= 1                                # the unchecked second
    assert np.nanmin(y) == pytest.approx(-0.01)
    low, high = plot.plot.vb.viewRange()[1]
    assert low <= plot.base_range[0] and high == pytest.approx(plot.base_range[1])
    assert plot.refresh((0.0, 25.0), origin, 2000, NOW) is False   # nothing new: no redraw


def test_the_plots_label_says_what_the_badge_says(plot):
    plot.add([sample(0.061, severity.WARN)])
    plot.refresh((-30.0, 0.0), NOW - 30.0, 200, NOW + 0.2)
    assert "CLEARANCE +0.061 m" in plot.label_text
    assert severity.TEXT_HEX[severity.WARN] in plot.label_text
    plot.add([sample(0.412, severity.OK, received=NOW + 0.3)])
    plot.refresh((-30.0, 0.0), NOW - 30.0, 200, NOW + 0.4)
    assert "CLEARANCE +0.412 m" in plot.label_text
    assert severity.TEXT_HEX[severity.WARN] not in plot.label_text
    plot.refresh((-30.0, 0.0), NOW - 30.0, 200, NOW + 5.0)          # an old OK
    assert "CLEARANCE ?" in plot.label_text
    assert severity.TEXT_HEX[severity.WARN] in plot.label_text
