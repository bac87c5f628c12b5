"""The console's rospy side without a master: RosBridge's callbacks (joint names renamed
and warned about once, the first health report's arrival and its tracking errors, the
master arm's commands queued and thinned) and its acknowledge call (in a worker thread; a
missing, refusing or silent service), with rospy's Subscriber, service calls and clock
replaced; the pure texts of console.acknowledge."""
import threading
import time

import pytest
import rospy
from sensor_msgs.msg import JointState
from std_srvs.srv import TriggerResponse

from raptor_viz.console import acknowledge as ack
from raptor_viz.console import history, ros_bridge, table_model
from raptor_viz.model import joints
from raptor_viz.msg import ArmHealth

NAMES = joints.load().names


class Clock(object):
    def __init__(self, now=1000.0):
        self.now = now

    def __call__(self):
        return self.now


@pytest.fixture
def clock(monkeypatch):
    clock = Clock()
    monkeypatch.setattr(rospy, "Subscriber", lambda *args, **kwargs: None)
    monkeypatch.setattr(rospy, "get_time", clock)
    return clock


@pytest.fixture
def warnings(monkeypatch):
    logged = []
    monkeypatch.setattr(rospy, "logwarn", logged.append)
    monkeypatch.setattr(rospy, "loginfo", lambda *args: None)
    return logged


def joint_state(names, stamp=999.99, caller="/thesis_publisher"):
    message = JointState(name=list(names), position=[0.1] * len(names))
    message.header.stamp = rospy.Time.from_sec(stamp)
    message._connection_header = {"callerid": caller}
    return message


def health(stamp):
    message = ArmHealth(link_state=ArmHealth.LINK_OK, link_message="ok", name=list(NAMES),
                        flags=[0] * len(NAMES), limit_margin=[0.1] * len(NAMES),
                        unchanged_for=[0.0] * len(NAMES))
    message.header.stamp = rospy.Time.from_sec(stamp)
    return message


def test_joint_names_are_mapped_and_unknown_ones_warned_about_once(clock, warnings):
    bridge = ros_bridge.RosBridge(name_map={"joint0": "shoulder_azimuth"})
    for _ in range(5):
        bridge._on_joints(joint_state(["joint0", "joint1"]))
    samples = bridge.drain().joints
    assert len(samples) == 5 and samples[0].names == ("shoulder_azimuth", "joint1")
    (warning,) = warnings
    assert warning.startswith("joint state from /thesis_publisher names joint1, which is "
                              "not in the joint registry")
    assert "~name_map" in warning
    with pytest.raises(ValueError):
        ros_bridge.RosBridge(name_map={"joint0": "no_such_joint"})


def test_health_counts_from_arrival_but_an_old_first_report_is_already_lost(clock, warnings):
    bridge = ros_bridge.RosBridge()
    bridge._on_health(health(stamp=960.0))          # latched, 40 s old: its sender is gone
    report = bridge.drain().health
    assert report.received_at == 960.0
    assert table_model.link_status(report, clock.now).title == "HEALTH LOST"
    clock.now = 1001.0
    bridge._on_health(health(stamp=970.0))          # a later one counts from its arrival
    assert bridge.drain().health.received_at == 1001.0
    fresh = ros_bridge.RosBridge()
    fresh._on_health(health(stamp=1000.9))          # 0.1 s on the way: fresh
    assert fresh.drain().health.received_at == clock.now


def test_the_health_reports_tracking_errors_reach_the_table(clock, warnings):
    bridge = ros_bridge.RosBridge()
    message = health(stamp=1000.0)
    message.tracking_error = [0.02] + [float("nan")] * (len(NAMES) - 2) + [0.001]
    bridge._on_health(message)
    report = bridge.drain().health
    assert report.tracking_error[NAMES[0]] == pytest.approx(0.02)
    rows = table_model.joint_rows(joints.load(), {n: (clock.now, 0.0) for n in NAMES},
                                  report, clock.now)
    texts = [r.texts[table_model.COLUMN["Tracking"]] for r in rows]
    assert texts == ["+1.1\u00b0"] + ["\u2014"] * (len(NAMES) - 2) + ["+1.0 mm"]
    bridge._on_health(health(stamp=1000.0))              # no commands: no tracking errors
    assert {r.tracking_text for r in table_model.joint_rows(
        joints.load(), {n: (clock.now, 0.0) for n in NAMES}, bridge.drain().health,
        clock.now)} == {"\u2014"}


def test_commands_are_subscribed_queued_apart_from_the_joints_and_thinned(clock, warnings,
                                                                           monkeypatch):
    subscribed = []
    monkeypatch.setattr(rospy, "Subscriber",
                        lambda topic, kind, callback, **kwargs: subscribed.append(
                            (topic, kind, callback)))
    bridge = ros_bridge.RosBridge(name_map={"joint0": "shoulder_azimuth"})
    (command,) = [c for t, k, c in subscribed if t == "raptor/command"]
    assert command == bridge._on_command and bridge.topics["commands"] == "/raptor/command"
    for index in range(500):                            # 1 s of commands at 500 Hz
        bridge._on_command(joint_state(["joint0", "elbow_pivot"], stamp=990.0 + index / 500.0))
    bridge._on_command(JointState(name=["jaw"], position=[]))       # malformed: ignored
    batch = bridge.drain()
    assert batch.joints == []                           # not measured values
    assert len(batch.commands) == pytest.approx(history.COMMAND_RATE_HZ, abs=2)
    assert batch.commands[0].names == ("shoulder_azimuth", "elbow_pivot")
    assert batch.commands[0].stamp == pytest.approx(990.0)
    assert bridge.drain().commands == []                # taken once
    subscribed.clear()
    quiet = ros_bridge.RosBridge(command_topic="")
    assert [t for t, k, c in subscribed] == ["raptor", "raptor/health", "camera/image_raw",
                                             "/diagnostics", "raptor/clearance",
                                             "raptor/preview"]
    assert quiet.topics["commands"] == "" and quiet.drain().commands == []


def test_commands_wait_for_the_gui_at_most_so_many(clock, warnings):
    bridge = ros_bridge.RosBridge()
    pending = ros_bridge.MAX_PENDING_COMMANDS
    for index in range(pending + 10):
        bridge._on_command(joint_state(NAMES, stamp=1.0 + index / 100.0))   # 100 Hz
    commands = bridge.drain().commands
    assert len(commands) == pending and bridge.commands_dropped == 10
    assert commands[0].stamp == pytest.approx(1.0 + 10 / 100.0)               # the newest


def wait_for(condition, timeout=5.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.01)
    return False


def test_acknowledge_calls_the_service_in_a_worker_thread(clock, warnings, monkeypatch):
    calls = []

    def proxy(name, kind):
        def call():
            calls.append((name, threading.current_thread().name))
            return TriggerResponse(success=True, message="cleared: wrist_yaw")
        return call
    monkeypatch.setattr(rospy, "wait_for_service", lambda name, timeout: None)
    monkeypatch.setattr(rospy, "ServiceProxy", proxy)
    bridge = ros_bridge.RosBridge()
    assert bridge.drain().acknowledged is None
    assert bridge.acknowledge()
    assert wait_for(lambda: bridge.drain().acknowledged is not None)
    outcome = bridge.drain().acknowledged
    assert outcome.kind == ack.DONE and outcome.service == "/raptor/acknowledge"
    assert calls == [("/raptor/acknowledge", "acknowledge")]      # not the caller's thread
    assert ack.describe(outcome) == "Jumps acknowledged: cleared: wrist_yaw"


def test_a_missing_service_is_said_not_raised(clock, warnings, monkeypatch):
    def no_service(name, timeout):
        raise rospy.ROSException("timeout exceeded while waiting for service %s" % name)
    monkeypatch.setattr(rospy, "wait_for_service", no_service)
    bridge = ros_bridge.RosBridge()
    bridge.acknowledge()
    assert wait_for(lambda: bridge.drain().acknowledged is not None)
    outcome = bridge.drain().acknowledged
    assert outcome.kind == ack.MISSING and ack.is_alarm(outcome)
    assert "no service /raptor/acknowledge" in ack.describe(outcome)


def test_a_service_that_never_answers_is_given_up_on(clock, warnings, monkeypatch):
    release = threading.Event()

    def proxy(name, kind):
        def call():
            release.wait(10.0)
            return TriggerResponse(success=True, message="late")
        return call
    monkeypatch.setattr(rospy, "wait_for_service", lambda name, timeout: None)
    monkeypatch.setattr(rospy, "ServiceProxy", proxy)
    bridge = ros_bridge.RosBridge()
    bridge.acknowledge()
    assert not bridge.acknowledge()                                 # one call at a time
    assert bridge.drain().acknowledged.kind == ack.BUSY
    clock.now += ack.WAIT_S + ack.CALL_TIMEOUT_S + 0.1
    assert bridge.drain().acknowledged.kind == ack.NO_ANSWER
    release.set()                                                   # its late answer ...
    time.sleep(0.2)
    assert bridge.drain().acknowledged.kind == ack.NO_ANSWER       # ... is not taken


def test_what_each_outcome_says():
    def outcome(kind, message=""):
        return ack.Outcome(kind, message, "/raptor/acknowledge", 10.0)
    assert not ack.is_alarm(outcome(ack.DONE, "cleared"))
    assert "refused" in ack.describe(outcome(ack.REFUSED, "no jump to clear"))
    assert "no jump to clear" in ack.describe(outcome(ack.REFUSED, "no jump to clear"))
    assert "failed: connection refused" in ack.describe(outcome(ack.FAILED,
                                                               "connection refused"))
    assert "no answer" in ack.describe(outcome(ack.NO_ANSWER))
    for kind in (ack.REFUSED, ack.MISSING, ack.FAILED, ack.NO_ANSWER, ack.BUSY):
        assert ack.is_alarm(outcome(kind))
    assert ack.still_shown(outcome(ack.DONE), 10.0 + ack.SHOW_S - 1)
    assert not ack.still_shown(outcome(ack.DONE), 10.0 + ack.SHOW_S + 1)
    assert not ack.still_shown(None, 10.0)
