"""rospy subscribers -> plain data the GUI thread collects (RosBridge.drain()).

rospy calls back in its own threads; Qt widgets may only be touched in the GUI thread.
So the callbacks do nothing but convert and queue under a lock, and the console's QTimer
drains the queue 25 times a second. Joint states are queued (every one is kept for the
plots, up to 30 s of them at 500 Hz should the GUI stall); of health reports and camera
images only the newest counts. The master arm's commands (raptor/command, JointState)
are queued the same way, thinned to history.COMMAND_RATE_HZ by their stamps (a
history.Thinner) and kept at most MAX_PENDING_COMMANDS: they are the plots' reference
curve, not data the console judges.

Joint names are renamed by name_map ({old: registry name}, the console's ~name_map) as
they arrive; a name the joint registry does not have is warned about once on the log
(display.joint_names), and then ignored by the history and the table.

The raw recording's state (raptor_serial_node's "Raw recording" status, ~record_raw) comes
from /diagnostics, the only place the node reports it: the newest one is kept as a
RecordingStatus, so that the banner says when the recording has stopped. Every status on
/diagnostics also goes to a display.liveness.Liveness (under the same lock), which knows
when each raptor_viz part was last heard: drain() hands the GUI thread its silences then
(Batch.silences, on the Liveness's own clock, the console's monotonic one by default) and
the parts it watches (Batch.watched), for the banner's silent-parts badge. The console
watches what it is told (~watched, the launch's nodes) and every part it has heard once,
independently of raptor_watch, which may be one of the parts that stopped.

raptor_clearance's figures (raptor/clearance, raptor_viz/Clearance, up to clearance.yaml's
rate_hz) are queued as ClearanceSamples like the joint states (every one for the
clearance plot, at most MAX_PENDING_CLEARANCES); the newest also comes on its own, for
the banner. Nothing comes while no raptor_clearance runs (the console then shows none).

raptor_preview's answer (raptor/preview, raptor_viz/Preview: the verdict and the preview's
joint values for a clicked or dragged target) is kept, the newest only, as a
console.preview_model.PreviewReport; nothing comes while no raptor_preview runs
(preview:=false), and the console then shows no preview.

acknowledge() calls the service raptor/acknowledge (std_srvs/Trigger) in a thread of its
own, so that the GUI never waits for it; its outcome (console.acknowledge.Outcome) comes
with the next drain().
"""
import collections
import threading
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import Image, JointState
from std_srvs.srv import Trigger

from raptor_viz.console import acknowledge as ack
from raptor_viz.console import history
from raptor_viz.console import image as image_data
from raptor_viz.console import preview_model
from raptor_viz.console import table_model
from raptor_viz.display import health_markers, joint_names, liveness
from raptor_viz.model import joints as joint_registry
from raptor_viz.msg import ArmHealth, Clearance, Preview

#: Joint states held for the GUI thread at most (30 s at 500 frames/s).
MAX_PENDING = 15000
#: Commands held for the GUI thread at most (30 s at history.COMMAND_RATE_HZ).
MAX_PENDING_COMMANDS = int(30 * history.COMMAND_RATE_HZ)
#: Clearance figures held for the GUI thread at most (30 s at 500 a second: more than
#: any rate_hz raptor_clearance is likely to be given).
MAX_PENDING_CLEARANCES = int(30 * history.MAX_RATE_HZ)

JointSample = collections.namedtuple("JointSample", "stamp received names positions")
CameraFrame = collections.namedtuple("CameraFrame", "pixels encoding width height received error")
RecordingStatus = collections.namedtuple("RecordingStatus", "level message received")
"""raptor_serial_node's "Raw recording" status: level (the severity table's), its one
line, and when it arrived (the console's clock)."""
#: The status raptor_serial_node's diagnostic_updater publishes as "<node>: Raw recording".
RECORDING_STATUS_SUFFIX = ": Raw recording"
ClearanceSample = collections.namedtuple(
    "ClearanceSample", "stamp received level min_distance link_a link_b not_checked_joints",
    defaults=((),))
"""One raptor/clearance figure: stamp (the joint state's, s; its arrival if it has none),
received (the console's clock), level (the severity table's), min_distance (m, signed;
+inf: no pair checked) and its pair (link_a "" when none); not_checked_joints: the joints
without a value in the pose, whose links were left out (not measured)."""
Batch = collections.namedtuple(
    "Batch", "joints health camera joint_rate health_received acknowledged commands "
             "recording clearances clearance preview silences watched",
    defaults=((), None, (), None, None, (), ()))
"""acknowledged: the newest acknowledge outcome (console.acknowledge.Outcome) or None;
commands: the master arm's commands since the last drain, as JointSamples (thinned);
recording: the newest RecordingStatus, or None (no recording asked for, or not heard);
clearances: raptor_clearance's figures since the last drain (ClearanceSamples);
clearance: the newest ClearanceSample ever, or None (no raptor_clearance heard);
preview: the newest preview_model.PreviewReport, or None (no raptor_preview heard);
silences: the parts that have stopped reporting on /diagnostics at the drain
(display.liveness.Silence, in its order), () when none; watched: the parts the console
watches (expected or heard once), in order."""


def watched_nodes(value):
    """The node names of ~watched: space-separated ("raptor_clearance raptor_camera"), or
    a list; a namespace is dropped ("/ns/raptor_camera" -> "raptor_camera"), as
    liveness.node_of drops it from the statuses' names."""
    if not value:
        return []
    names = value.split() if isinstance(value, str) else [str(name) for name in value]
    nodes = [name.rstrip("/").rsplit("/", 1)[-1] for name in names]
    return [node for index, node in enumerate(nodes) if node and node not in nodes[:index]]


class RosBridge(object):

    def __init__(self, joint_topic="raptor", health_topic="raptor/health",
                 image_topic="camera/image_raw", name_map=None,
                 acknowledge_service=ack.SERVICE, command_topic="raptor/command",
                 diagnostics_topic="/diagnostics", clearance_topic="raptor/clearance",
                 preview_topic="raptor/preview", watched=(), liveness_settings=None,
                 wall=time.monotonic):
        """name_map: {old joint name: registry name}, checked (joint_names.parse_name_map);
        command_topic: the master arm's commands (JointState), "" for none;
        diagnostics_topic: where the recording's state and the parts' reports come from,
        "" for none;
        watched: node names that must report (~watched), silent if never heard;
        liveness_settings: display.liveness.Settings (default: liveness.yaml's);
        wall: () -> s, the Liveness's clock (this process's monotonic clock);
        clearance_topic: raptor_clearance's figures (Clearance), "" for none;
        preview_topic: raptor_preview's answers (Preview), "" for none."""
        self._lock = threading.Lock()
        self._joints = collections.deque(maxlen=MAX_PENDING)
        self._commands = collections.deque(maxlen=MAX_PENDING_COMMANDS)
        self._thinner = history.Thinner(1.0 / history.COMMAND_RATE_HZ)
        self._arrivals = collections.deque()
        self._health = None
        self._health_count = 0
        self._camera = None
        self._recording = None
        self._clearances = collections.deque(maxlen=MAX_PENDING_CLEARANCES)
        self._clearance = None
        self._preview = None
        self._liveness = liveness.Liveness(
            liveness.load() if liveness_settings is None else liveness_settings,
            watched_nodes(watched), wall=wall)
        self._acknowledged = None
        self._ack_call = None     # (number, started at) of the call under way
        self._ack_calls = 0
        known = joint_registry.load().names
        self.names = joint_names.JointNames(
            known, joint_names.parse_name_map(name_map, known),
            what="the joint registry (config/raptor/joints.yaml)")
        self.dropped = 0          # joint states the GUI never collected (queue full)
        self.commands_dropped = 0     # commands the GUI never collected (queue full)
        self.clearances_dropped = 0   # clearance figures the GUI never collected
        self.topics = {"joints": rospy.resolve_name(joint_topic),
                       "health": rospy.resolve_name(health_topic),
                       "image": rospy.resolve_name(image_topic) if image_topic else "",
                       "commands": rospy.resolve_name(command_topic) if command_topic else "",
                       "clearance": (rospy.resolve_name(clearance_topic) if clearance_topic
                                     else ""),
                       "preview": rospy.resolve_name(preview_topic) if preview_topic else "",
                       "acknowledge": rospy.resolve_name(acknowledge_service)}
        self._subscribers = [
            rospy.Subscriber(joint_topic, JointState, self._on_joints, queue_size=1000,
                             tcp_nodelay=True),
            rospy.Subscriber(health_topic, ArmHealth, self._on_health, queue_size=10)]
        if command_topic:
            self._subscribers.append(rospy.Subscriber(
                command_topic, JointState, self._on_command, queue_size=1000,
                tcp_nodelay=True))
        if image_topic:
            self._subscribers.append(rospy.Subscriber(
                image_topic, Image, self._on_image, queue_size=1, buff_size=2 ** 24))
        if diagnostics_topic:
            self._subscribers.append(rospy.Subscriber(
                diagnostics_topic, DiagnosticArray, self._on_diagnostics, queue_size=10))
        if clearance_topic:
            self._subscribers.append(rospy.Subscriber(
                clearance_topic, Clearance, self._on_clearance, queue_size=100,
                tcp_nodelay=True))
        if preview_topic:
            self._subscribers.append(rospy.Subscriber(
                preview_topic, Preview, self._on_preview, queue_size=10))

    # -- rospy threads ----------------------------------------------------------------

    def _sample(self, message):
        """A JointSample of a JointState (names mapped and checked), or None if it has
        no names or not a position for each."""
        received = rospy.get_time()
        if len(message.position) != len(message.name) or not message.name:
            return None
        stamp = message.header.stamp.to_sec() if not message.header.stamp.is_zero() else received
        header = getattr(message, "_connection_header", None) or {}
        names, warnings = self.names.check(message.name, header.get("callerid", "?"))
        for warning in warnings:
            rospy.logwarn(warning)
        return JointSample(stamp, received, names, tuple(message.position))

    def _on_joints(self, message):
        sample = self._sample(message)
        if sample is None:
            return
        received = sample.received
        with self._lock:
            if len(self._joints) == self._joints.maxlen:
                self.dropped += 1
            self._joints.append(sample)
            self._arrivals.append(received)

    def _on_command(self, message):
        sample = self._sample(message)
        if sample is None:
            return
        with self._lock:
            if not self._thinner.keep(sample.stamp):
                return
            if len(self._commands) == self._commands.maxlen:
                self.commands_dropped += 1
            self._commands.append(sample)

    def _on_health(self, message):
        received = rospy.get_time()
        stamp = message.header.stamp
        with self._lock:
            if self._health is None:
                # A latched report already old when it comes: its sender went silent.
                received = health_markers.first_arrival(
                    received, None if stamp.is_zero() else stamp.to_sec(),
                    table_model.HEALTH_TIMEOUT_S)
            self._health = table_model.report_from_message(message, received)
            self._health_count += 1

    def _on_diagnostics(self, message):
        received = rospy.get_time()
        with self._lock:
            for status in message.status:
                self._liveness.on_status(status.name, int(status.level), status.message)
                if (status.name.endswith(RECORDING_STATUS_SUFFIX)
                        and status.hardware_id.startswith("raptor@")):
                    self._recording = RecordingStatus(int(status.level), status.message,
                                                      received)

    def _on_clearance(self, message):
        received = rospy.get_time()
        stamp = message.header.stamp.to_sec() if not message.header.stamp.is_zero() else received
        sample = ClearanceSample(stamp, received, int(message.level),
                                 float(message.min_distance), message.link_a, message.link_b,
                                 tuple(message.not_checked_joints))
        with self._lock:
            if len(self._clearances) == self._clearances.maxlen:
                self.clearances_dropped += 1
            self._clearances.append(sample)
            self._clearance = sample

    def _on_preview(self, message):
        report = preview_model.report_from_message(message, rospy.get_time())
        with self._lock:
            self._preview = report

    def _on_image(self, message):
        received = rospy.get_time()
        pixels, error = image_data.pixels_of(message)
        frame = CameraFrame(pixels, message.encoding, message.width, message.height, received,
                            error)
        with self._lock:
            self._camera = frame

    def _call_acknowledge(self, number):
        """The worker thread of acknowledge(): wait for the service, call it."""
        service = self.topics["acknowledge"]
        try:
            rospy.wait_for_service(service, timeout=ack.WAIT_S)
        except rospy.ROSException:
            kind, message = ack.MISSING, ""
        else:
            try:
                response = rospy.ServiceProxy(service, Trigger)()
                kind = ack.DONE if response.success else ack.REFUSED
                message = response.message
            except (rospy.ServiceException, rospy.ROSException, OSError) as problem:
                kind, message = ack.FAILED, str(problem)
        with self._lock:
            if self._ack_call is None or self._ack_call[0] != number:
                return            # given up on (no answer in time): the GUI said so
            self._ack_call = None
            outcome = self._acknowledged = ack.Outcome(kind, message, service,
                                                       rospy.get_time())
        rospy.loginfo("raptor_console: %s", ack.describe(outcome))

    def acknowledge(self):
        """Calls raptor/acknowledge in a worker thread; returns at once. The outcome comes
        with a later drain(). False if a call is still under way."""
        with self._lock:
            if self._ack_call is not None:
                self._acknowledged = ack.Outcome(ack.BUSY, "", self.topics["acknowledge"],
                                                 rospy.get_time())
                return False
            self._ack_calls += 1
            self._ack_call = (self._ack_calls, rospy.get_time())
            number = self._ack_calls
        threading.Thread(target=self._call_acknowledge, args=(number,), daemon=True,
                         name="acknowledge").start()
        return True

    # -- GUI thread -------------------------------------------------------------------

    def drain(self):
        """Everything that arrived since the last call (joints), and the newest health
        report, camera frame and acknowledge outcome (None if none ever arrived), and the
        parts silent now."""
        now = rospy.get_time()
        with self._lock:
            joints = list(self._joints)
            self._joints.clear()
            commands = list(self._commands)
            self._commands.clear()
            clearances = list(self._clearances)
            self._clearances.clear()
            while self._arrivals and self._arrivals[0] < now - 1.0:
                self._arrivals.popleft()
            rate = float(len(self._arrivals))
            if (self._ack_call is not None
                    and now - self._ack_call[1] > ack.WAIT_S + ack.CALL_TIMEOUT_S):
                # rospy's service calls have no timeout: stop waiting for this one.
                self._ack_call = None
                self._acknowledged = ack.Outcome(ack.NO_ANSWER, "", self.topics["acknowledge"],
                                                 now)
            return Batch(joints, self._health, self._camera, rate, self._health_count,
                         self._acknowledged, commands, self._recording, clearances,
                         self._clearance, self._preview, tuple(self._liveness.silences()),
                         tuple(self._liveness.watched()))

    def close(self):
        for subscriber in self._subscribers:
            subscriber.unregister()
