"""The console names the parts that stopped reporting (issue 20, liveness), on its own:
RosBridge feeds every /diagnostics status to a display.liveness.Liveness (under its lock,
on a clock of its own, here a fake one) and hands the silences to the GUI thread with
drain(); the banner shows them in one ERROR badge ("CLEARANCE NOT CHECKED", or "N PARTS
SILENT" over their texts), gone when they report again; the clearance badge says
raptor_clearance silent as the liveness says it (ERROR), not the amber "CLEARANCE ?"
guess, and keeps link.causes' rule for the other causes; the self-report has the badge
under "silent_parts". Qt runs offscreen; rospy's Subscriber and clock are replaced."""
import os

import pytest
import rospy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
from python_qt_binding.QtWidgets import QApplication  # noqa: E402

from raptor_viz.console import link_banner, ros_bridge, table_model  # noqa: E402
from raptor_viz.console.palette import BANNER_COLOURS  # noqa: E402
from raptor_viz.console.ros_bridge import Batch, ClearanceSample, JointSample  # noqa: E402
from raptor_viz.console.window import ConsoleWindow  # noqa: E402
from raptor_viz.display import liveness  # noqa: E402
from raptor_viz.link import health as health_module, severity  # noqa: E402
from raptor_viz.model import joints  # noqa: E402

SETTINGS = liveness.load()
#: Just past the silence threshold: a part last heard this long ago is silent.
SILENT_S = SETTINGS.silent_after_s + 0.1
NOW = 1000.0
BAD_VEHICLE = "config/vehicle/x.yaml: vehicle.shapes[0].size must be > 0"


class Clock(object):
    def __init__(self, now=50.0):
        self.now = now

    def __call__(self):
        return self.now


@pytest.fixture
def clock():
    return Clock()


@pytest.fixture
def make_bridge(monkeypatch, clock):
    monkeypatch.setattr(rospy, "Subscriber", lambda *args, **kwargs: args[0])
    monkeypatch.setattr(rospy, "get_time", lambda: NOW)
    return lambda **kwargs: ros_bridge.RosBridge(wall=clock, **kwargs)


def diagnostics(*names, level=DiagnosticStatus.OK, message="ok"):
    return DiagnosticArray(status=[DiagnosticStatus(level=level, name=name, message=message,
                                                    hardware_id="raptor")
                                   for name in names])


def silences_of(clock, *nodes, stopped=None):
    """The Silences of a Liveness (fake clock) that heard `nodes` once, SILENT_S ago, and
    `stopped` (a node) saying it stays down for BAD_VEHICLE."""
    watch = liveness.Liveness(SETTINGS, wall=clock)
    for node in nodes:
        watch.on_status("%s: Status" % node)
    if stopped:
        watch.on_status("%s: %s" % (stopped, liveness.STOPPED_TASK), severity.ERROR,
                        BAD_VEHICLE)
    clock.now += SILENT_S
    if stopped:
        watch.on_status("%s: %s" % (stopped, liveness.STOPPED_TASK), severity.ERROR,
                        BAD_VEHICLE)
    return tuple(watch.silences())


# -- the bridge --------------------------------------------------------------------------

def test_the_bridge_names_a_part_that_stopped_reporting_and_forgets_it_when_back(
        make_bridge, clock):
    bridge = make_bridge()
    assert "/diagnostics" in bridge._subscribers
    assert bridge.drain().silences == () and bridge.drain().watched == ()
    bridge._on_diagnostics(diagnostics("raptor_clearance: Clearance", "raptor_camera: Camera",
                                       "someone_else: Status"))
    for _ in range(3):                         # raptor_clearance reports, the camera stops
        clock.now += SETTINGS.report_period_s
        bridge._on_diagnostics(diagnostics("raptor_clearance: Clearance"))
        assert bridge.drain().silences == ()
    clock.now += SILENT_S - 3 * SETTINGS.report_period_s
    batch = bridge.drain()
    assert batch.watched == ("raptor_clearance", "raptor_camera")     # not someone_else
    (silence,) = batch.silences
    assert (silence.node, silence.level) == ("raptor_camera", severity.ERROR)
    assert silence.text == "CAMERA STOPPED: raptor_camera silent for 1.6 s"
    bridge._on_diagnostics(diagnostics("raptor_camera: Camera"))      # respawned
    assert bridge.drain().silences == ()


def test_watched_parts_are_silent_if_never_heard(make_bridge, clock):
    bridge = make_bridge(watched="raptor_tracer /ns/raptor_preview raptor_tracer")
    assert bridge.drain().watched == ("raptor_tracer", "raptor_preview")
    clock.now += SILENT_S
    assert [s.node for s in bridge.drain().silences] == ["raptor_preview", "raptor_tracer"]
    assert ros_bridge.watched_nodes(["/raptor_camera", "ns/raptor_tracer/"]) == [
        "raptor_camera", "raptor_tracer"]
    assert ros_bridge.watched_nodes("") == [] and ros_bridge.watched_nodes(None) == []


def test_a_part_that_stays_down_is_named_with_its_reason(make_bridge, clock):
    bridge = make_bridge()
    bridge._on_diagnostics(diagnostics("raptor_clearance: Stopped", level=DiagnosticStatus.ERROR,
                                       message=BAD_VEHICLE))
    (silence,) = bridge.drain().silences
    assert silence.text == "CLEARANCE NOT CHECKED: raptor_clearance stopped: " + BAD_VEHICLE


def test_the_liveness_is_only_touched_under_the_bridges_lock(make_bridge, clock):
    """rospy's threads feed it, the GUI thread asks it: never both at once."""
    bridge = make_bridge()
    watch = bridge._liveness
    touched = []

    def locked(method):
        def call(*args, **kwargs):
            touched.append((method.__name__, bridge._lock.locked()))
            return method(*args, **kwargs)
        return call
    watch.on_status, watch.silences, watch.watched = (
        locked(watch.on_status), locked(watch.silences), locked(watch.watched))
    bridge._on_diagnostics(diagnostics("raptor_tracer: Trace", "raptor_clearance: Clearance"))
    bridge.drain()
    assert {name for name, _ in touched} == {"on_status", "silences", "watched"}
    assert all(held for _, held in touched), touched


# -- the banner's words -------------------------------------------------------------------

def test_one_silent_part_is_named_by_what_is_lost(clock):
    silences = silences_of(clock, "raptor_clearance")
    assert link_banner.silent_parts_text(silences) == (
        "CLEARANCE NOT CHECKED", "CLEARANCE NOT CHECKED: raptor_clearance silent for 1.6 s",
        severity.ERROR)
    assert link_banner.silent_parts_text(()) is None


def test_raptor_clearance_silent_is_left_to_the_clearance_badge_once_it_shows(clock):
    silences = silences_of(clock, "raptor_clearance", "raptor_tracer")
    assert [s.node for s in link_banner.for_the_parts_badge(silences, None)] == \
        ["raptor_clearance", "raptor_tracer"]       # no figure yet: no clearance badge
    assert [s.node for s in link_banner.for_the_parts_badge(silences, sample())] == \
        ["raptor_tracer"]


def test_several_silent_parts_are_counted_and_listed(clock):
    silences = silences_of(clock, "raptor_camera", "raptor_tracer", stopped="raptor_clearance")
    title, detail, level = link_banner.silent_parts_text(silences)
    assert (title, level) == ("3 PARTS SILENT", severity.ERROR)
    assert detail == ("CLEARANCE NOT CHECKED: raptor_clearance stopped: %s; "
                      "CAMERA STOPPED: raptor_camera silent for 1.6 s; "
                      "TRACE STOPPED: raptor_tracer silent for 1.6 s" % BAD_VEHICLE)


@pytest.fixture(scope="module")
def app():
    return QApplication.instance() or QApplication(["test_silent_parts"])


@pytest.fixture
def banner(app):
    made = link_banner.LinkBanner()
    yield made
    made.deleteLater()


def test_the_badge_is_red_while_a_part_is_silent_and_goes_when_it_reports(
        banner, make_bridge, clock):
    bridge = make_bridge()
    banner.set_silences(bridge.drain().silences)
    assert banner.silent.isHidden()
    bridge._on_diagnostics(diagnostics("raptor_clearance: Clearance", "raptor_tracer: Trace"))
    clock.now += SILENT_S
    banner.set_silences(bridge.drain().silences)
    assert not banner.silent.isHidden()
    assert banner.silent.text() == "2 PARTS SILENT\n" + (
        "CLEARANCE NOT CHECKED: raptor_clearance silent for 1.6 s; "
        "TRACE STOPPED: raptor_tracer silent for 1.6 s")
    assert BANNER_COLOURS[severity.ERROR] in banner.silent.styleSheet()
    # the whole list, one part a line, with what each loses
    assert banner.silent.toolTip().split("\n") == [
        "2 PARTS SILENT",
        "CLEARANCE NOT CHECKED: raptor_clearance silent for 1.6 s "
        "(no clearance is computed: a contact would not be shown)",
        "TRACE STOPPED: raptor_tracer silent for 1.6 s (the tool's trace is not drawn)"]
    bridge._on_diagnostics(diagnostics("raptor_tracer: Trace"))
    banner.set_silences(bridge.drain().silences)
    # one part: its title over who and how long (the title is not said twice)
    assert banner.silent.text() == ("CLEARANCE NOT CHECKED\n"
                                    "raptor_clearance silent for 1.6 s")
    bridge._on_diagnostics(diagnostics("raptor_clearance: Clearance"))
    banner.set_silences(bridge.drain().silences)
    assert banner.silent.isHidden()


def test_the_banner_keeps_when_it_first_named_each_part(banner, make_bridge, clock):
    """silent_since: the time of the update that first named a part (the self-report's
    silent_parts.since, which test/rostest/check_liveness times the console by)."""
    bridge = make_bridge()
    bridge._on_diagnostics(diagnostics("raptor_clearance: Clearance", "raptor_tracer: Trace"))
    clock.now += SILENT_S
    banner.set_silences(bridge.drain().silences, now=50.0)
    assert banner.silent_since == {"raptor_clearance": 50.0, "raptor_tracer": 50.0}
    clock.now += 0.04
    bridge._on_diagnostics(diagnostics("raptor_clearance: Clearance"))
    banner.set_silences(bridge.drain().silences, now=50.04)
    assert banner.silent_since == {"raptor_tracer": 50.0}          # not re-stamped
    bridge._on_diagnostics(diagnostics("raptor_tracer: Trace"))
    banner.set_silences(bridge.drain().silences, now=50.08)
    assert banner.silent_since == {}


# -- the clearance badge ------------------------------------------------------------------

def sample(distance=0.412, received=NOW, level=severity.OK):
    return ClearanceSample(received, received, level, distance, "forearm", "vehicle/hull")


def health(link_state=health_module.LINK_OK, received_at=NOW, age=0.01):
    return table_model.HealthReport(
        received_at=received_at, link_state=link_state, link_message="x", frame_rate=100.0,
        last_frame_age=age, frames=1, dropped=0, rejected=0, joints={})


LAST = "its last: +0.412 m, forearm \u2194 vehicle/hull"


def test_raptor_clearance_silent_reads_as_the_liveness_says_it(clock):
    silences = silences_of(clock, "raptor_clearance", "raptor_camera")
    later = NOW + 3.0
    for report in (health(received_at=later - 0.05), None,
                   health(health_module.LINK_STALE, received_at=later - 0.05, age=2.9),
                   health(received_at=NOW - 10.0)):     # serial node silent too
        assert link_banner.clearance_text(sample(), later, report, silences,
                                          ("raptor_clearance", "raptor_camera")) == (
            "CLEARANCE NOT CHECKED", "raptor_clearance silent for 1.6 s; " + LAST,
            severity.ERROR)


def test_raptor_clearance_stopped_reads_as_the_liveness_says_it(clock):
    silences = silences_of(clock, stopped="raptor_clearance")
    assert link_banner.clearance_text(sample(), NOW + 0.2, None, silences) == (
        "CLEARANCE NOT CHECKED", "raptor_clearance stopped: %s; %s" % (BAD_VEHICLE, LAST),
        severity.ERROR)


def test_other_parts_silent_leave_the_clearance_as_it_is(clock):
    silences = silences_of(clock, "raptor_camera")
    assert link_banner.clearance_text(sample(), NOW + 0.2, None, silences,
                                      ("raptor_clearance", "raptor_camera")) == (
        "CLEARANCE +0.412 m", "forearm \u2194 vehicle/hull", severity.OK)


def test_a_late_figure_of_a_raptor_clearance_that_reports_is_doubtful_not_silent():
    """The liveness watches raptor_clearance and hears it: its figure is late, it is not
    silent (a part silent is ERROR everywhere); amber until the liveness says more."""
    late = NOW + link_banner.CLEARANCE_TIMEOUT_S + 0.2
    title, detail, level = link_banner.clearance_text(
        sample(), late, health(received_at=late - 0.05), (), ("raptor_clearance",))
    assert (title, level) == ("CLEARANCE ?", severity.WARN)
    assert detail == ("clearance unknown: no figure for 1.2 s (raptor_clearance reports); "
                      + LAST)
    assert "silent" not in detail


def test_the_link_and_the_serial_node_are_still_blamed_first():
    later = NOW + 12.0
    watched = ("raptor_clearance",)
    stale = health(health_module.LINK_STALE, received_at=later - 0.05, age=11.9)
    _, detail, level = link_banner.clearance_text(sample(), later, stale, (), watched)
    assert level == severity.WARN
    assert detail.startswith("clearance unknown: no pose for 12 s (link stale); its last")
    _, detail, level = link_banner.clearance_text(sample(), later, health(), (), watched)
    assert level == severity.WARN
    assert detail.startswith("clearance unknown: no health report for 12 s "
                             "(raptor_serial_node silent)")


def test_the_clearance_plot_says_what_the_badge_says(app, clock):
    from raptor_viz.console import clearance_plot
    plot = clearance_plot.ClearancePlot()
    plot.resize(600, clearance_plot.HEIGHT_PX)
    plot.add([sample()])
    plot.silences = silences_of(clock, "raptor_clearance")
    plot.refresh((-30.0, 0.0), NOW - 30.0, 200, NOW + 3.0)
    assert "CLEARANCE NOT CHECKED" in plot.label_text
    assert severity.TEXT_HEX[severity.ERROR] in plot.label_text
    assert plot.toolTip().startswith("CLEARANCE NOT CHECKED  raptor_clearance silent for")
    plot.close()
    plot.deleteLater()


# -- the window and its self-report ----------------------------------------------------------

class Bridge(object):
    """What ConsoleWindow reads of a RosBridge: drain() -> a Batch with self.silences."""

    def __init__(self):
        self.silences = ()

    def drain(self):
        names = tuple(joints.load().names)
        joint = JointSample(NOW, NOW, names, tuple([0.0] * len(names)))
        return Batch(joints=[joint], health=health(), camera=None, joint_rate=100.0,
                     health_received=1, acknowledged=None, commands=(), recording=None,
                     clearances=[sample()], clearance=sample(), silences=self.silences,
                     watched=("raptor_clearance", "raptor_camera"))


def test_the_window_shows_the_silent_parts_and_reports_them(app, clock):
    bridge = Bridge()
    window = ConsoleWindow(bridge, joints.load(), rviz_config="", clock=lambda: NOW + 0.5,
                           rviz=False)
    window.timer.stop()
    window.resize(1280, 800)
    window.show()
    window.tick()
    app.processEvents()
    report = window.report()
    assert report["silent_parts"] is None and not window.banner.silent.isVisible()
    assert report["watched"] == ["raptor_clearance", "raptor_camera"]
    assert report["clearance_badge"]["title"] == "CLEARANCE +0.412 m"
    bridge.silences = silences_of(clock, "raptor_clearance", "raptor_camera")
    window.tick()
    app.processEvents()
    report = window.report()
    assert window.banner.silent.isVisible()
    # raptor_clearance silent is said once, by the clearance badge; the camera by the
    # silent-parts badge
    assert report["silent_parts"] == {
        "title": "CAMERA STOPPED",
        "detail": "CAMERA STOPPED: raptor_camera silent for 1.6 s",
        "level": "ERROR", "visible": True, "text": window.banner.silent.text(),
        "nodes": ["raptor_camera"],
        "texts": ["CAMERA STOPPED: raptor_camera silent for 1.6 s"],
        "since": [NOW + 0.5]}                 # the tick that first named it
    assert report["clearance_badge"]["title"] == "CLEARANCE NOT CHECKED"
    assert report["clearance_badge"]["level"] == "ERROR"
    assert report["clearance_badge"]["detail"].startswith(
        "raptor_clearance silent for 1.6 s; its last: +0.412 m")
    painted = window.banner.silent.text() + window.banner.clearance.text()
    assert painted.count("CLEARANCE NOT CHECKED") == 1, painted
    bridge.silences = ()
    window.tick()
    app.processEvents()
    assert window.report()["silent_parts"] is None and not window.banner.silent.isVisible()
    window.close()


class FloodingBridge(Bridge):
    """A source that sends 5000 made-up joint names beside the arm's, new ones each time."""

    def __init__(self):
        Bridge.__init__(self)
        self.batches = 0

    def drain(self):
        batch = Bridge.drain(self)
        self.batches += 1
        joint = batch.joints[0]
        extra = tuple("made_up_%d_%d" % (self.batches, i) for i in range(5000))
        return batch._replace(joints=[joint._replace(
            names=joint.names + extra, positions=joint.positions + (0.1,) * len(extra))])


def test_the_window_keeps_only_the_arm_s_joints_of_a_flooded_source(app):
    window = ConsoleWindow(FloodingBridge(), joints.load(), rviz_config="",
                           clock=lambda: NOW + 0.5, rviz=False)
    window.timer.stop()
    for _ in range(3):
        window.tick()
    assert set(window.samples) == set(joints.load().names)
    window.deleteLater()
