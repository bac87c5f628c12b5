"""raptor_serial_node: the arm's serial frames (docs/protocol.md) -> the ROS graph.

Publishes
  raptor         sensor_msgs/JointState, one per valid frame, stamped with the host time
                 the frame was received; nothing when no valid pose arrives (stale)
  raptor/health  raptor_viz/ArmHealth, per-joint flags and the link's state
  /diagnostics   the same for rqt_robot_monitor and the diagnostic aggregator, with the
                 levels of the severity table (raptor_viz.link.severity)
Private params (each overrides config/raptor/serial.yaml): ~port, ~baud, ~calibration,
~reopen_backoff_min_s, ~reopen_backoff_max_s; and ~record_raw (a file to append the raw
byte stream to, for raptor_replay), ~status_rate (Hz, default 10).

SerialNode holds the logic and takes everything it uses as arguments (settings, the
port reader, the publishers, the clock), so that pytest drives it without a master;
main() reads the parameters and makes the ROS connections.
"""
import math
import threading

import diagnostic_updater
import rospy
from sensor_msgs.msg import JointState

from raptor_viz.link import health, port_reader, protocol, settings as link_settings, severity
from raptor_viz.model import data_files, joints
from raptor_viz.msg import ArmHealth

NAME = "raptor_serial_node"
READ_TIMEOUT_S = 0.005   # keeps stale detection and status within a few ms
STATUS_CHECK_S = 0.005   # how often the loop looks for a change of health to publish
DIAGNOSTICS_PERIOD_S = 1.0
LOG = {"info": rospy.loginfo, "warn": rospy.logwarn, "error": rospy.logerr}


def private_overrides(settings):
    return {key: rospy.get_param("~" + key) for key in settings if rospy.has_param("~" + key)}


class SerialNode(object):
    """Frames from `reader` -> JointState on `joint_publisher`, ArmHealth on
    `health_publisher`; diagnose_link and diagnose_joint fill /diagnostics.

    settings: serial.yaml's settings (port, calibration ...); registry: the joints in
    frame order (model.joints); thresholds: health.Thresholds; reader: a
    link.port_reader.PortReader or anything with read(timeout), is_open, opened_count,
    close(); publishers: anything with publish(message); clock: () -> rospy.Time;
    record: a binary file the raw bytes are appended to, or None.
    """

    def __init__(self, settings, registry, thresholds, reader, joint_publisher,
                 health_publisher, clock, record=None, status_rate=10.0):
        self.settings = settings
        self.registry = registry
        self.joint_names = list(registry.names)
        self.calibration = link_settings.calibrations(settings, self.joint_names)
        self.monitor = health.HealthMonitor(registry, thresholds)
        self.decoder = protocol.StreamDecoder()
        self.reader = reader
        self.opened_count = 0
        self.record = record
        self.clock = clock
        self.joint_pub = joint_publisher
        self.joint_message = JointState(name=self.joint_names)
        self.health_pub = health_publisher
        if not status_rate > 0:
            raise ValueError("~status_rate must be positive, not %r" % status_rate)
        self.status_period = 1.0 / float(status_rate)
        self.last_status = None
        self.last_status_at = 0.0
        # The health monitor is read by the diagnostics timer's thread too.
        self.lock = threading.Lock()
        self.last_status_check = 0.0

    def diagnostic_tasks(self):
        """(name, function(stat)) for each /diagnostics status this node reports."""
        tasks = [("Serial link", self.diagnose_link)]
        for index, name in enumerate(self.joint_names):
            tasks.append(("Joint %s" % name,
                          lambda stat, index=index: self.diagnose_joint(stat, index)))
        return tasks

    # -- the loop ---------------------------------------------------------------------

    def spin(self, is_shutdown):
        """Runs the loop until is_shutdown() says so, then closes the port and record."""
        try:
            while not is_shutdown():
                self.poll()
        finally:
            self.close()

    def close(self):
        self.reader.close()
        if self.record is not None:
            self.record.close()

    def poll(self):
        """One pass: read what the port has (up to READ_TIMEOUT_S), publish its frames,
        and the health when it changed or its period is up."""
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
        now = self.clock().to_sec()
        if now - self.last_status_check >= STATUS_CHECK_S:
            self.last_status_check = now
            with self.lock:
                self.monitor.port_open = self.reader.is_open
                self.publish_status(now)

    def handle(self, frame):
        received = self.clock()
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
        now = self.clock().to_sec()
        with self.lock:
            snapshot = self.monitor.snapshot(now)
            counters = dict(self.decoder.counters)
        stat.summary(severity.of_link(snapshot["link_state"]), self.link_message(snapshot))
        stat.add("Frame rate (frames/s)", "%.1f" % snapshot["frame_rate"])
        stat.add("Last valid frame age (s)", "%.3f" % snapshot["last_frame_age"])
        stat.add("Frames decoded", snapshot["frames"])
        stat.add("Frames dropped (sequence gaps)", snapshot["dropped"])
        for key, value in counters.items():
            stat.add("Decoder %s" % key.replace("_", " "), value)
        return stat

    def diagnose_joint(self, stat, index):
        with self.lock:
            joint = self.monitor.snapshot(self.clock().to_sec())["joints"][index]
        flags = joint["flags"]
        stat.summary(severity.of_flags(flags), health.describe_flags(flags))
        stat.add("Position (as measured)", "%.6f" % joint["position"])
        stat.add("Margin to nearest limit", "%.6f" % joint["margin"]
                 if math.isfinite(joint["margin"]) else "unknown")
        stat.add("Unchanged for (s)", "%.3f" % joint["unchanged_for"])
        stat.add("Flags", flags)
        return stat


def run():
    """The node, once rospy.init_node() has been called: parameters -> SerialNode."""
    settings = link_settings.load(private_overrides(link_settings.load()))
    thresholds = health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
    reader = port_reader.PortReader(
        settings["port"], int(settings["baud"]), float(settings["reopen_backoff_min_s"]),
        float(settings["reopen_backoff_max_s"]),
        report=lambda level, message: LOG[level](message))
    record_path = rospy.get_param("~record_raw", "")
    # Unbuffered: what was received is on disk even if the node is killed.
    record = open(record_path, "ab", buffering=0) if record_path else None
    # rospy keeps this many messages per subscriber that is behind, then drops the
    # oldest (the subscriber sees a gap in header.seq): 1 s at 500 frames/s.
    joint_pub = rospy.Publisher("raptor", JointState, queue_size=500)
    health_pub = rospy.Publisher("raptor/health", ArmHealth, queue_size=10, latch=True)
    node = SerialNode(settings, joints.load(), thresholds, reader, joint_pub, health_pub,
                      rospy.Time.now, record, float(rospy.get_param("~status_rate", 10.0)))
    updater = diagnostic_updater.Updater()
    updater.setHardwareID("raptor@%s" % settings["port"])
    for name, task in node.diagnostic_tasks():
        updater.add(name, task)
    # Updater.update() asks the parameter server for its period 4 times a second, a
    # blocking call that would delay frames: publish from a timer thread instead.
    timer = rospy.Timer(rospy.Duration(DIAGNOSTICS_PERIOD_S), lambda _: updater.force_update())
    try:
        node.spin(rospy.is_shutdown)
    finally:
        timer.shutdown()
    return 0


def main():
    rospy.init_node(NAME)
    return run()


if __name__ == "__main__":
    main()
