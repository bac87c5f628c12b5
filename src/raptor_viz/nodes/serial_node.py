"""raptor_serial_node: the arm's serial frames (docs/protocol.md) -> the ROS graph.

Publishes
  raptor         sensor_msgs/JointState, one per valid frame, stamped with the host time
                 the frame was received; nothing when no valid pose arrives (stale)
  raptor/health  raptor_viz/ArmHealth, per-joint flags and the link's state
  /diagnostics   the same for rqt_robot_monitor and the diagnostic aggregator
Private params (each overrides config/raptor/serial.yaml): ~port, ~baud, ~joints,
~calibration, ~reopen_backoff_min_s, ~reopen_backoff_max_s; and ~record_raw (a file to
append the raw byte stream to, for raptor_replay), ~status_rate (Hz, default 10).
"""
import math
import threading

import diagnostic_updater
import rospy
from diagnostic_msgs.msg import DiagnosticStatus
from sensor_msgs.msg import JointState

from raptor_viz.link import health, port_reader, protocol, settings as link_settings
from raptor_viz.model import data_files, joints
from raptor_viz.msg import ArmHealth

READ_TIMEOUT_S = 0.005   # keeps stale detection and status within a few ms
STATUS_CHECK_S = 0.005   # how often the loop looks for a change of health to publish
DIAGNOSTICS_PERIOD_S = 1.0
LOG = {"info": rospy.loginfo, "warn": rospy.logwarn, "error": rospy.logerr}


def private_overrides(settings):
    return {key: rospy.get_param("~" + key) for key in settings if rospy.has_param("~" + key)}


class SerialNode(object):

    def __init__(self):
        defaults = link_settings.load()
        self.settings = link_settings.load(private_overrides(defaults))
        self.joint_names = list(self.settings["joints"])
        self.calibration = link_settings.calibrations(self.settings)
        thresholds = health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
        self.monitor = health.HealthMonitor(self.joint_names, joints.load(), thresholds)
        self.decoder = protocol.StreamDecoder()
        self.reader = port_reader.PortReader(
            self.settings["port"], int(self.settings["baud"]),
            float(self.settings["reopen_backoff_min_s"]),
            float(self.settings["reopen_backoff_max_s"]),
            report=lambda level, message: LOG[level](message))
        self.opened_count = 0
        record = rospy.get_param("~record_raw", "")
        # Unbuffered: what was received is on disk even if the node is killed.
        self.record = open(record, "ab", buffering=0) if record else None
        # rospy keeps this many messages per subscriber that is behind, then drops the
        # oldest (the subscriber sees a gap in header.seq): 1 s at 500 frames/s.
        self.joint_pub = rospy.Publisher("raptor", JointState, queue_size=500)
        self.joint_message = JointState(name=self.joint_names)
        self.health_pub = rospy.Publisher("raptor/health", ArmHealth, queue_size=10, latch=True)
        self.status_period = 1.0 / float(rospy.get_param("~status_rate", 10.0))
        self.last_status = None
        self.last_status_at = 0.0
        # The health monitor is read by the diagnostics timer's thread too.
        self.lock = threading.Lock()
        self.last_status_check = 0.0
        self.updater = diagnostic_updater.Updater()
        self.updater.setHardwareID("raptor@%s" % self.settings["port"])
        self.updater.add("Serial link", self.diagnose_link)
        for index, name in enumerate(self.joint_names):
            self.updater.add("Joint %s" % name,
                             lambda stat, index=index: self.diagnose_joint(stat, index))
        # Updater.update() asks the parameter server for its period 4 times a second, a
        # blocking call that would delay frames: publish from a timer thread instead.
        self.diagnostics_timer = rospy.Timer(rospy.Duration(DIAGNOSTICS_PERIOD_S),
                                             lambda _: self.updater.force_update())

    # -- the loop ---------------------------------------------------------------------

    def spin(self):
        while not rospy.is_shutdown():
            data = self.reader.read(READ_TIMEOUT_S)
            if self.reader.opened_count != self.opened_count:
                # A reopened port starts mid-stream: drop the unfinished frame from
                # before, counting its bytes, and keep the totals of every counter.
                self.opened_count = self.reader.opened_count
                fresh = protocol.StreamDecoder()
                fresh.counters = self.decoder.counters
                fresh.counters["skipped_bytes"] += self.decoder.buffered()
                self.decoder = fresh
            if data:
                if self.record is not None:
                    self.record.write(data)
                with self.lock:
                    for frame in self.decoder.feed(data):
                        self.handle(frame)
            now = rospy.get_time()
            if now - self.last_status_check >= STATUS_CHECK_S:
                self.last_status_check = now
                with self.lock:
                    self.monitor.port_open = self.reader.is_open
                    self.publish_status(now)
        self.diagnostics_timer.shutdown()
        self.reader.close()
        if self.record is not None:
            self.record.close()

    def handle(self, frame):
        received = rospy.Time.now()
        positions = link_settings.apply(self.calibration, frame.positions)
        if self.monitor.update(received.to_sec(), frame.sequence, frame.device_time_us,
                               positions, frame.status):
            # One message object for every frame: rospy serializes it inside publish().
            message = self.joint_message
            message.header.stamp = received
            message.position = positions
            self.joint_pub.publish(message)

    # -- status -----------------------------------------------------------------------

    def rejected(self):
        counters = self.decoder.counters
        return sum(value for key, value in counters.items() if key not in ("frames", "nonfinite"))

    def publish_status(self, now):
        key = self.monitor.state(now)
        if key == self.last_status and now - self.last_status_at < self.status_period:
            return
        self.last_status, self.last_status_at = key, now
        snapshot = self.monitor.snapshot(now)
        message = ArmHealth(
            link_state=snapshot["link_state"], link_message=self.link_message(snapshot),
            frame_rate=snapshot["frame_rate"], last_frame_age=snapshot["last_frame_age"],
            frames=snapshot["frames"], dropped=snapshot["dropped"], rejected=self.rejected(),
            name=[j["name"] for j in snapshot["joints"]],
            position=[j["position"] for j in snapshot["joints"]],
            flags=[j["flags"] for j in snapshot["joints"]],
            limit_margin=[j["margin"] for j in snapshot["joints"]],
            unchanged_for=[j["unchanged_for"] for j in snapshot["joints"]])
        message.header.stamp = rospy.Time.from_sec(now)
        self.health_pub.publish(message)

    def link_message(self, snapshot):
        state = snapshot["link_state"]
        text = "%s on %s" % (health.LINK_NAMES[state], self.settings["port"])
        if state == health.LINK_STALE:
            text += ": no valid frame for %.2f s" % snapshot["last_frame_age"]
        elif state == health.LINK_OK:
            text += ": %.0f frames/s" % snapshot["frame_rate"]
        return text

    def diagnose_link(self, stat):
        now = rospy.get_time()
        with self.lock:
            snapshot = self.monitor.snapshot(now)
            counters = dict(self.decoder.counters)
        state = snapshot["link_state"]
        level = (DiagnosticStatus.OK if state == health.LINK_OK else
                 DiagnosticStatus.WARN if state == health.LINK_NO_DATA else DiagnosticStatus.ERROR)
        stat.summary(level, self.link_message(snapshot))
        stat.add("Frame rate (frames/s)", "%.1f" % snapshot["frame_rate"])
        stat.add("Last valid frame age (s)", "%.3f" % snapshot["last_frame_age"])
        stat.add("Frames decoded", snapshot["frames"])
        stat.add("Frames dropped (sequence gaps)", snapshot["dropped"])
        for key, value in counters.items():
            stat.add("Decoder %s" % key.replace("_", " "), value)
        return stat

    def diagnose_joint(self, stat, index):
        with self.lock:
            joint = self.monitor.snapshot(rospy.get_time())["joints"][index]
        flags = joint["flags"]
        serious = (health.FLAG_OUT_OF_LIMITS | health.FLAG_NOT_FINITE | health.FLAG_FROZEN |
                   health.FLAG_SENSOR_FAULT | health.FLAG_STALE)
        level = (DiagnosticStatus.OK if flags == 0 else
                 DiagnosticStatus.ERROR if flags & serious else DiagnosticStatus.WARN)
        stat.summary(level, health.describe_flags(flags))
        stat.add("Position (as measured)", "%.6f" % joint["position"])
        stat.add("Margin to nearest limit", "%.6f" % joint["margin"]
                 if math.isfinite(joint["margin"]) else "unknown")
        stat.add("Unchanged for (s)", "%.3f" % joint["unchanged_for"])
        stat.add("Flags", flags)
        return stat


def main():
    rospy.init_node("raptor_serial_node")
    SerialNode().spin()


if __name__ == "__main__":
    main()
