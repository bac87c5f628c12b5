"""raptor_serial_node: the arm's serial frames (docs/protocol.md) -> the ROS graph.

Publishes
  raptor         sensor_msgs/JointState, one per valid telemetry frame (the slave arm),
                 stamped with the host time the frame was received, naming only the
                 joints measured in that frame: a joint whose value is NaN, infinite
                 or has its sensor-fault bit is left out (not measured), the others
                 stay live; nothing when no joint is usable (stale)
  raptor/latest  sensor_msgs/JointState, the newest of raptor at most ~latest_rate_hz
                 times a second (serial.yaml, 100 Hz), never held back longer than one
                 period (link.newest): for the nodes that show or check the pose now
                 (raptor_state_publisher, so tf; raptor_clearance, raptor_watch, the
                 preview), as each subscriber of raptor costs this node a hand-off
                 and a send per frame
  raptor/command sensor_msgs/JointState, one per command frame (the master arm's
                 commanded joint values, when the electronics send them), calibrated like
                 the telemetry and stamped with the host time it was received; a command
                 with a NaN is published as received (it is not a pose the arm shows)
  raptor/health  raptor_viz/ArmHealth, per-joint flags and the link's state
  /diagnostics   the same for rqt_robot_monitor and the diagnostic aggregator, with the
                 levels of the severity table (raptor_viz.link.severity); each report
                 gives the worst state since the one before, so a short fault between
                 two 1 Hz reports is not lost; with ~record_raw, a status "Raw
                 recording" of its own (ERROR once a write error has stopped it)
Serves
  raptor/acknowledge  std_srvs/Trigger: the operator has seen the jumps that did not
                 come back (flag "jumped, not back"); clears them
Private params (each overrides config/raptor/serial.yaml): ~port, ~baud, ~calibration,
~reopen_backoff_min_s, ~reopen_backoff_max_s, ~socket_connect_timeout_s,
~socket_silence_s, ~latest_rate_hz; and ~record_raw (a file to append the raw byte
stream to, for raptor_replay: link.port_writer.RawRecording; a write error stops the
recording, never the node), ~status_rate (Hz, default 10).

SerialNode holds the logic and takes everything it uses as arguments (settings, the
port reader, the publishers, the clock), so that pytest drives it without a master;
main() reads the parameters and makes the ROS connections.
"""
import math
import threading
import traceback

import rospy
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger, TriggerResponse

from raptor_viz.link import (health, newest, port_reader, port_writer, protocol,
                             settings as link_settings, severity)
from raptor_viz.model import data_files, joints
from raptor_viz.model.data_errors import DataFileError
from raptor_viz.msg import ArmHealth
from raptor_viz.nodes import parameters, reporting
from raptor_viz.nodes.master_watch import watch_master

NAME = "raptor_serial_node"
READ_TIMEOUT_S = 0.005   # keeps stale detection and status within a few ms
STATUS_CHECK_S = 0.005   # how often the loop looks for a change of health to publish
LOG = {"info": rospy.loginfo, "warn": rospy.logwarn, "error": rospy.logerr}


def private_overrides(settings):
    return {key: rospy.get_param("~" + key) for key in settings if rospy.has_param("~" + key)}


class SerialNode(object):
    """Frames from `reader` -> JointState on `joint_publisher` (telemetry) and on
    `command_publisher` (commands; None: not published, still checked), the newest
    telemetry at settings' latest_rate_hz on `latest_publisher` (None: not published),
    ArmHealth on `health_publisher`; diagnose_link and diagnose_joint fill /diagnostics.

    settings: serial.yaml's settings (port, calibration ...); registry: the joints in
    frame order (model.joints); thresholds: health.Thresholds; sensors: name ->
    health.SensorModel (sensors.yaml); reader: a
    link.port_reader.PortReader or anything with read(timeout), is_open, opened_count,
    failed_attempts, silent_reconnects, last_problem, close(); publishers: anything with
    publish(message); clock: () -> rospy.Time; recording: a link.port_writer.RawRecording
    the raw bytes are appended to, or None.
    """

    def __init__(self, settings, registry, thresholds, sensors, reader, joint_publisher,
                 health_publisher, clock, recording=None, status_rate=10.0,
                 command_publisher=None, latest_publisher=None):
        self.settings = settings
        self.registry = registry
        self.joint_names = list(registry.names)
        self.calibration = link_settings.calibrations(settings, self.joint_names)
        self.monitor = health.HealthMonitor(registry, thresholds, sensors)
        self.decoder = protocol.StreamDecoder()
        self.reader = reader
        self.opened_count = 0
        self.recording = recording
        self.clock = clock
        self.joint_pub = joint_publisher
        self.joint_message = JointState(name=self.joint_names)
        self.command_pub = command_publisher
        self.latest_pub = latest_publisher
        self.latest = newest.NewestThrottle(float(settings["latest_rate_hz"]))
        self.read_timeout_s = READ_TIMEOUT_S
        self.command_message = JointState(name=self.joint_names)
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
        if self.recording is not None:
            tasks.append(("Raw recording", self.diagnose_recording))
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
        if self.recording is not None:
            self.recording.close()

    def poll(self):
        """One pass: read what the port has (up to READ_TIMEOUT_S), publish its frames,
        and the health when it changed or its period is up."""
        data = self.reader.read(self.read_timeout_s)
        if self.reader.opened_count != self.opened_count:
            # A reopened port starts mid-stream: drop the unfinished frame from
            # before, counting its bytes, and keep the totals of every counter.
            self.opened_count = self.reader.opened_count
            fresh = protocol.StreamDecoder()
            fresh.counters = self.decoder.counters
            fresh.counters["skipped_bytes"] += self.decoder.buffered()
            self.decoder = fresh
            if self.recording is not None and self.opened_count > 1:
                self.recording.mark_reopen()
        if data:
            if self.recording is not None:
                self.recording.write(data)     # never raises: an error stops it
            with self.lock:
                for frame in self.decoder.feed(data):
                    self.handle(frame)
        now = self.clock().to_sec()
        if self.latest_pub is not None:     # only this thread touches self.latest
            held = self.latest.due(now)
            if held is not None:
                self.latest_pub.publish(held)
            # a frame held on raptor/latest goes when its period is up, not with the next
            # frame's read (which would replace it: link/newest.py)
            self.read_timeout_s = min(READ_TIMEOUT_S, self.latest.wait_s(now))
        if now - self.last_status_check >= STATUS_CHECK_S:
            self.last_status_check = now
            with self.lock:
                self.monitor.port_open = self.reader.is_open
                self.publish_status(now)

    def handle(self, frame):
        """One decoded frame (the caller holds the lock): a Telemetry or a Command."""
        received = self.clock()
        received_s = received.to_sec()
        positions = link_settings.apply(self.calibration, frame.positions)
        if frame.__class__ is protocol.Command:
            self.monitor.command(received_s, positions)
            if self.command_pub is not None:
                message = self.command_message
                message.header.stamp = received
                message.position = positions
                self.command_pub.publish(message)
            return
        usable = self.monitor.update(received_s, frame.sequence,
                                     frame.device_time_us, positions, frame.status)
        if all(usable):
            # One message object for every frame: rospy serializes it inside publish().
            message = self.joint_message
            message.position = positions
        elif any(usable):
            # Per-joint validity: only the joints measured in this frame (docs/health.md).
            message = JointState(
                name=[n for n, ok in zip(self.joint_names, usable) if ok],
                position=[v for v, ok in zip(positions, usable) if ok])
        else:
            return
        message.header.stamp = received
        self.joint_pub.publish(message)
        if (self.latest_pub is not None
                and self.latest.offer(message, received_s) is not None):
            self.latest_pub.publish(message)

    # -- status -----------------------------------------------------------------------

    def rejected(self):
        counters = self.decoder.counters
        return sum(value for key, value in counters.items()
                   if key not in protocol.DELIVERED_COUNTERS)

    def publish_status(self, now, force=False):
        key = self.monitor.state(now)
        if (not force and key == self.last_status
                and now - self.last_status_at < self.status_period):
            return
        self.last_status, self.last_status_at = key, now
        snapshot = self.monitor.snapshot(now)
        joint_snapshots = snapshot.joints
        message = ArmHealth(
            link_state=snapshot.link_state, link_message=self.link_message(snapshot),
            frame_rate=snapshot.frame_rate, last_frame_age=snapshot.last_frame_age,
            stale_after=snapshot.stale_after,
            frames=snapshot.frames, dropped=snapshot.dropped, rejected=self.rejected(),
            name=[joint.name for joint in joint_snapshots],
            position=[joint.position for joint in joint_snapshots],
            flags=[joint.flags for joint in joint_snapshots],
            limit_margin=[joint.margin for joint in joint_snapshots],
            unchanged_for=[joint.unchanged_for for joint in joint_snapshots],
            events=[joint.events for joint in joint_snapshots],
            measured_age=[joint.measured_age for joint in joint_snapshots],
            tracking_error=[joint.tracking_error for joint in joint_snapshots])
        message.header.stamp = rospy.Time.from_sec(now)
        self.health_pub.publish(message)

    def link_message(self, snapshot):
        """The link's state in words, from a health.LinkSnapshot."""
        state = snapshot.link_state
        text = "%s on %s" % (health.LINK_NAMES[state], self.settings["port"])
        if state == health.LINK_STALE:
            text += ": no valid frame for %.2f s" % snapshot.last_frame_age
        elif state == health.LINK_OK:
            text += ": %.0f frames/s" % snapshot.frame_rate
        return text

    def acknowledge(self, request=None):
        """raptor/acknowledge: clears the offsets the operator has seen."""
        with self.lock:
            cleared = self.monitor.acknowledge()
            self.publish_status(self.clock().to_sec(), force=True)
        message = ("acknowledged: %s" % ", ".join(cleared)) if cleared else "nothing to acknowledge"
        rospy.loginfo("raptor/acknowledge: %s", message)
        return TriggerResponse(success=True, message=message)

    def diagnose_link(self, stat):
        now = self.clock().to_sec()
        with self.lock:
            worst = self.monitor.take_worst_link(now)
            snapshot = self.monitor.snapshot(now)
            counters = dict(self.decoder.counters)
        state = snapshot.link_state
        level = max(severity.of_link(worst), severity.of_link(state))
        message = self.link_message(snapshot)
        if severity.of_link(worst) > severity.of_link(state):
            message += " (was %s since the last report)" % health.LINK_NAMES[worst]
        stat.summary(level, message)
        stat.add("Frame rate (frames/s)", "%.1f" % snapshot.frame_rate)
        stat.add("Newest valid pose age (s)", "%.3f" % snapshot.last_frame_age)
        stat.add("Stale after (s)", "%.3f" % snapshot.stale_after)
        stat.add("Frames decoded", snapshot.frames)
        stat.add("Frames dropped (sequence gaps)", snapshot.dropped)
        stat.add("Interface restarts (device time went back)", snapshot.restarts)
        for key, value in counters.items():
            stat.add("Decoder %s" % key.replace("_", " "), value)
        reader = self.reader
        stat.add("Port opened (times)", reader.opened_count)
        stat.add("Port open attempts failed", reader.failed_attempts)
        stat.add("Reconnects after silence (socket://)", reader.silent_reconnects)
        stat.add("Last port problem", reader.last_problem or "none")
        return stat

    def diagnose_recording(self, stat):
        """The raw recording (~record_raw): OK while it writes, ERROR once it stopped."""
        recording = self.recording
        state = (severity.RECORDING_ON if recording.is_recording
                 else severity.RECORDING_STOPPED)
        stat.summary(severity.of_recording(state),
                     recording.problem or "recording to %s" % recording.path)
        stat.add("File", recording.path)
        stat.add("Bytes written", recording.bytes_written)
        stat.add("Appended to earlier sessions", "yes" if recording.appended else "no")
        return stat

    def diagnose_joint(self, stat, index):
        now = self.clock().to_sec()
        with self.lock:
            worst = self.monitor.take_worst_flags(index, now)
            joint = self.monitor.snapshot(now).joints[index]
            sensor = self.monitor.joints[index].sensor
        flags = joint.flags
        message = health.describe_flags(flags)
        if worst & ~flags:
            message += " (since the last report: %s)" % health.describe_flags(worst & ~flags)
        stat.summary(severity.of_flags(worst), message)
        stat.add("Position (as measured)", "%.6f" % joint.position)
        stat.add("Margin to nearest limit", "%.6f" % joint.margin
                 if math.isfinite(joint.margin) else "unknown")
        stat.add("Unchanged for (s)", "%.3f" % joint.unchanged_for)
        stat.add("Last usable value (s ago)", "%.3f" % joint.measured_age
                 if math.isfinite(joint.measured_age) else "none yet")
        stat.add("Flags", flags)
        stat.add("Flags raised since start", joint.events)
        stat.add("Tracking error (command - measured)", "%.6f" % joint.tracking_error
                 if math.isfinite(joint.tracking_error) else "no command")
        stat.add("Frozen check", "reading bit-identical for frozen_after_s"
                 if sensor.at_rest == "dithers" else
                 "needs the master arm's command (sensor holds at rest)")
        return stat


def run():
    """The node, once rospy.init_node() has been called: parameters -> SerialNode."""
    settings = link_settings.load(private_overrides(link_settings.load()))
    registry = joints.load()
    thresholds = health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
    sensors = health.sensors_from_yaml(data_files.load_yaml("sensors.yaml"), registry)
    try:
        reader = port_reader.PortReader(
            settings["port"], int(settings["baud"]), float(settings["reopen_backoff_min_s"]),
            float(settings["reopen_backoff_max_s"]),
            report=lambda level, message: LOG[level](message),
            socket_connect_timeout_s=float(settings["socket_connect_timeout_s"]),
            socket_silence_s=float(settings["socket_silence_s"]))
    except ValueError as error:      # a malformed socket:// URL: one line, not a traceback
        raise DataFileError("config/raptor/serial.yaml (or ~port)", "serial.port", str(error))
    status_rate = parameters.positive_number("~status_rate", 10.0)
    record_path = record_raw_path(rospy.myargv(), rospy.get_param("~record_raw", ""))
    # A recording that cannot be written (read-only, full, not ours) stops on its own,
    # says why on the log and on /diagnostics, and the display goes on without it.
    recording = port_writer.RawRecording(
        record_path, lambda level, message: LOG[level](message)) if record_path else None
    # rospy keeps this many messages per subscriber that is behind, then drops the
    # oldest (the subscriber sees a gap in header.seq): 1 s at 500 frames/s.
    joint_pub = rospy.Publisher("raptor", JointState, queue_size=500)
    command_pub = rospy.Publisher("raptor/command", JointState, queue_size=500)
    latest_pub = rospy.Publisher("raptor/latest", JointState, queue_size=2)
    health_pub = rospy.Publisher("raptor/health", ArmHealth, queue_size=10, latch=True)
    node = SerialNode(settings, registry, thresholds, sensors, reader, joint_pub, health_pub,
                      rospy.Time.now, recording, status_rate,
                      command_publisher=command_pub, latest_publisher=latest_pub)
    rospy.Service("raptor/acknowledge", Trigger, node.acknowledge)
    # From a timer thread, at the liveness rate: the watchers' heartbeat (nodes.reporting).
    reporting.start("raptor@%s" % settings["port"], node.diagnostic_tasks())
    node.spin(rospy.is_shutdown)
    return 0


def record_raw_path(argv, param):
    """The raw recording's path: --record-raw PATH on the command line (display.launch
    gives it so: fixed for the launch's life, a respawn cannot be pointed elsewhere by
    a parameter set meanwhile), else ~record_raw (rosrun)."""
    if "--record-raw" in argv:
        index = argv.index("--record-raw")
        return argv[index + 1] if index + 1 < len(argv) else ""
    return param


def main():
    # The data files before the node registers: a bad one ends the process with one line
    # naming file and key, exit 2 (model/data_errors.py); a restart would not mend it, so
    # under roslaunch (respawn) the node stays down instead, saying why (nodes.reporting).
    try:
        link_settings.load()
        health.sensors_from_yaml(data_files.load_yaml("sensors.yaml"), joints.load())
        health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
    except DataFileError as error:
        if not reporting.started_by_roslaunch():
            raise
        rospy.init_node(NAME)
        rospy.logfatal("%s: %s", NAME, error)
        return reporting.stay_down(str(error))
    rospy.init_node(NAME)
    watch_master()
    try:
        return run()
    except (DataFileError, parameters.BadParameter) as error:
        # a bad private parameter (_baud:=abc, _status_rate:=0): one line too
        rospy.logfatal("%s: %s", NAME, error)
        return reporting.stay_down(str(error))
    except Exception:
        # roslaunch respawns the node (display.launch); its log must say why it died.
        rospy.logfatal("raptor_serial_node stopped on an error, the display shows the arm "
                       "stale until it is back:\n%s", traceback.format_exc())
        raise


if __name__ == "__main__":
    main()
