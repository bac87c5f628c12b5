"""raptor_clearance: the clearance of the measured pose, live (docs/clearance.md).

Subscribes raptor (sensor_msgs/JointState, the registry's joint names; ~name_map renames
others, as raptor_state_publisher) and evaluates the NEWEST pose with the clearance
engine (raptor_viz.clearance.engine) at most clearance.yaml's rate_hz times a second.
It is never behind: a pose that a newer one replaces before it was evaluated is dropped,
never queued, and counted (Clearance.poses_dropped, /diagnostics). For each pose it
evaluates it publishes:
  raptor/clearance          raptor_viz/Clearance, stamped with the joint state's own stamp;
  raptor/clearance_markers  visualization_msgs/MarkerArray (display/clearance_markers.py):
                            the closest points' line and distance, the pair coloured by
                            severity, the seabed plane; at most MARKER_RATE_HZ, and at
                            once when the level or the pair changes;
  /diagnostics              "Clearance" (OK; WARN below a warning distance; ERROR at
                            contact; the message names the pair and distance) and
                            "Seabed" (whether the seabed is checked, and why not).
A pose is only read: never altered, never hidden.

The seabed (optional): ~altimeter_topic (sensor_msgs/Range, e.g. the ROV's altimeter,
pointing straight down). Where the altimeter is (its height above base_link's origin, m,
negative below) is vehicle data: the vehicle file's altimeter.offset_m; only for a
vehicle file without one, or no vehicle, ~altimeter_offset_m gives it (both at once is
refused: one source). The seabed is taken as a level plane at range - offset below
base_link: the ROV is assumed level (a pitched or rolled vehicle puts the seabed nearer
on one side; no attitude is read). A Range in another frame than the vehicle file's
altimeter.frame_id, with limits that make no sense, or not finite or outside its own
[min_range, max_range] is ignored and counted by its reason (clearance/altimeter.py).
A range older than clearance.yaml's altimeter_timeout_s (time of arrival, this node's
clock) is dropped: the seabed is then not checked, and "Seabed" says so (WARN).

Params: robot_description; ~vehicle (a name in config/vehicle/, a path to a vehicle
file, or "" for none); ~name_map; ~altimeter_topic; ~altimeter_offset_m. Thresholds,
rate, the altimeter's timeout and geometry: config/raptor/clearance.yaml,
allowed_collisions.yaml, meshes/collision/. A bad param or data file stops the node
before it subscribes, with one line and exit status 2.

ClearanceNode takes the engine, the publishers and the clocks as arguments, so that
pytest drives it without a master; main() makes the ROS connections.
"""
import math
import sys
import threading
import time

import rospy
from geometry_msgs.msg import Point, Pose, Quaternion, Vector3
from sensor_msgs.msg import JointState, Range
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from raptor_viz.clearance import altimeter as altimeter_module
from raptor_viz.clearance.frames import BASE
from raptor_viz.display import clearance_markers, health_markers, joint_names, one_source
from raptor_viz.link import causes, severity
from raptor_viz.model import transforms, urdf_model, validation
from raptor_viz.msg import Clearance, PairClearance
from raptor_viz.nodes import refreshed_markers, reporting, running
from raptor_viz.nodes.master_watch import watch_master

try:
    from raptor_viz.clearance import builder, engine as engine_module
    #: Why there is no engine: coal (PyPI), its library, is not installed. The node then
    #: says so on /diagnostics and stays down (main), rather than dying at import,
    #: which left only "silent" for the watchers to say (issue 22).
    LIBRARY_MISSING = None
except ImportError as error:
    builder = engine_module = None
    LIBRARY_MISSING = str(error)

NAME = "raptor_clearance"
WARNING_PERIOD = 10.0      # s between repeats of one log warning
#: Markers are for the eye: 20 a second is smooth in rviz and spares it 100 arrays/s.
MARKER_RATE_HZ = 20.0
#: No evaluated pose for this long (s, this node's clock) and "Clearance" says the
#: figure is old (WARN): the same second raptor_health_markers waits (HEALTH_TIMEOUT_S).
POSE_TIMEOUT_S = health_markers.HEALTH_TIMEOUT_S
#: Params this node no longer reads, and where their value is now: set, they are refused
#: rather than silently ignored.
MOVED_PARAMS = {"~altimeter_timeout_s": "config/raptor/clearance.yaml's altimeter_timeout_s"}


def altimeter_settings(topic, offset_param, vehicle, timeout_s):
    """(topic or None, offset m, timeout s); ValueError naming the param or file.

    topic: ~altimeter_topic; offset_param: ~altimeter_offset_m or None (not set);
    vehicle: the Vehicle or None; timeout_s: clearance.yaml's altimeter_timeout_s (valid).
    The offset (the altimeter's height above base_link's origin) is the vehicle file's,
    or the param's for a vehicle file without one: never both (two sources of one
    number), never none with a topic (a guessed offset is a wrong seabed), never the
    param without a topic (it would place nothing)."""
    topic = str(topic or "").strip() or None
    in_file = vehicle.altimeter_offset_m if vehicle is not None else None
    if offset_param is not None and in_file is not None:
        raise ValueError("~altimeter_offset_m (%r) and %s's altimeter.offset_m (%r) both "
                         "place the altimeter: give one (the vehicle file's is the vehicle's "
                         "data; the param is for a vehicle file without it)"
                         % (offset_param, vehicle.path, in_file))
    if topic is None:
        if offset_param is not None:
            raise ValueError("~altimeter_offset_m (%r) is set but ~altimeter_topic is "
                             "empty: there is no altimeter to place" % (offset_param,))
        return None, None, None
    if offset_param is None and in_file is None:
        raise ValueError("~altimeter_topic (%s) needs the altimeter's height above "
                         "base_link's origin (m): altimeter.offset_m in the vehicle file%s, "
                         "or ~altimeter_offset_m" % (topic, " (%s)" % vehicle.path
                                                     if vehicle is not None else ""))
    if in_file is not None:
        return topic, in_file, float(timeout_s)
    if isinstance(offset_param, bool) or not isinstance(offset_param, (int, float)) \
            or not math.isfinite(offset_param):
        raise ValueError("~altimeter_offset_m must be a finite number, not %r"
                         % (offset_param,))
    if abs(offset_param) > validation.VEHICLE_EXTENT_M:     # the file's offset_m's bound
        raise ValueError("~altimeter_offset_m must be within %g m of base_link, as a vehicle "
                         "file's altimeter.offset_m, not %r" % (validation.VEHICLE_EXTENT_M,
                                                                offset_param))
    return topic, float(offset_param), float(timeout_s)


def refuse_moved_params(has_param):
    """ValueError for a param this node no longer reads (MOVED_PARAMS); has_param:
    name -> bool (rospy.has_param)."""
    for name, where in MOVED_PARAMS.items():
        if has_param(name):
            raise ValueError("%s is not a parameter any more: the value is %s" % (name, where))


def judge_range(message, range_filter):
    """range_filter's Verdict (clearance/altimeter.py) on a sensor_msgs/Range: its range
    (m) to use, or why it is ignored (another frame, limits that make no sense, nothing
    detected)."""
    return range_filter.judge(message.range, message.min_range, message.max_range,
                              message.header.frame_id)


def delete_all():
    """The marker that clears the previous array, in base_link: rviz (MarkerDisplay)
    applies a marker whose frame does not transform (an empty frame_id) at once, from its
    tf filter's failure callback, but queues the others for its next frame. An unframed
    DELETEALL that comes within one rviz frame of the previous array so runs before that
    array's markers are added, and they stay drawn for good: a red link after the contact
    has ended. With a frame it is queued in order with the rest."""
    marker = Marker(action=Marker.DELETEALL)
    marker.header.frame_id = BASE
    return marker


def to_point(vector):
    return Point(*[float(v) for v in vector])


class ClearanceNode(object):
    """engines: clearance.builder.Engines (the engines' seabed is set here);
    publisher: takes Clearance (raptor/clearance); marker_publisher: takes MarkerArray;
    clock: () -> s, this node's rospy time (arrivals and ages); wall: () -> s, a
    monotonic clock for the rate; urdf: the UrdfModel (the links' meshes for markers);
    vehicle: the Vehicle the engine checks, or None; names: display.joint_names.JointNames
    (default: the engine's joints, no map); altimeter: (topic, offset m, timeout s) or
    (None, None, None)."""

    def __init__(self, engines, publisher, marker_publisher, clock, urdf, rate_hz,
                 vehicle=None, names=None, altimeter=(None, None, None), wall=time.monotonic,
                 marker_rate_hz=MARKER_RATE_HZ, topic="raptor"):
        self.engines = engines
        self.engine = engines.full
        self.publisher = publisher
        self.marker_publisher = marker_publisher
        self.clock = clock
        self.wall = wall
        self.urdf = urdf
        self.period = 1.0 / float(rate_hz)
        self.marker_period = 1.0 / float(marker_rate_hz)
        self.vehicle = vehicle
        self.fixed_bodies = {engine_module.vehicle_body_name(s.name): s
                             for s in (vehicle.shapes if vehicle is not None else ())}
        self.names = (joint_names.JointNames(engines.joint_names) if names is None
                      else names)
        self.altimeter_topic, self.altimeter_offset, self.altimeter_timeout = altimeter
        # rospy calls back from one thread per publisher; the evaluation runs in another.
        self.lock = threading.Condition()
        self.pending = None           # the newest joint state not yet evaluated
        self.received = 0
        self.dropped = 0
        self.refused = 0
        self.evaluated = 0
        self.ranges = 0
        self.ranges_ignored = 0
        self.seabed = None            # (depth m, range m, arrival s) of the newest range
        self.last = None              # (Clearance message, arrival s) last evaluated
        self.not_evaluated = None     # the reason the last pose could not be evaluated
        self.next_start = None        # wall time before which no evaluation starts
        self.markers_shown = None     # (level, pair) drawn last
        self.markers_at = None        # wall time of the last MarkerArray
        # one publisher's poses are checked: another one's would be of another arm
        self.source = one_source.OneSource(topic, wall=wall)

    # -- input ------------------------------------------------------------------------
    def on_joint_state(self, message):
        """Keeps the newest pose of the one source followed (display.one_source); one
        replaced before its evaluation is dropped."""
        arrival = self.clock()
        caller = (getattr(message, "_connection_header", None) or {}).get("callerid", "?")
        with self.lock:
            if not self.source.follows(caller):
                return
            self.received += 1
            if self.pending is not None:
                self.dropped += 1
            self.pending = (message, arrival)
            self.lock.notify()

    def on_range(self, message):
        """An altimeter range: the seabed at range - offset below base_link, or ignored
        and counted by its reason (clearance/altimeter.py), with one log line per reason
        per WARNING_PERIOD."""
        arrival = self.clock()
        with self.lock:
            self.ranges += 1
            check = self.range_filter()
            verdict = judge_range(message, check)
            if verdict.reason is None:
                # The altimeter is offset above base_link and sees the seabed range below it.
                self.seabed = (verdict.range_m - self.altimeter_offset, verdict.range_m, arrival)
                return
            self.ranges_ignored += 1
            count = check.ignored[verdict.reason]
            log = check.due(verdict.reason, self.wall())
        if log:
            rospy.logwarn("%s: range ignored: %s (%d so far for this reason)"
                          % (self.altimeter_topic, verdict.text, count))

    def range_filter(self):
        """The altimeter's RangeFilter (clearance/altimeter.py), checking the frame the
        vehicle file gives (altimeter.frame_id), made at its first use; call it with the
        lock held."""
        if getattr(self, "_range_filter", None) is None:
            self._range_filter = altimeter_module.RangeFilter(
                getattr(self.vehicle, "altimeter_frame_id", None), WARNING_PERIOD)
        return self._range_filter

    # -- evaluation -------------------------------------------------------------------
    def take(self):
        """The newest pending joint state and its arrival, or None; it is no longer
        pending."""
        with self.lock:
            pending, self.pending = self.pending, None
            return pending

    def evaluate_pending(self):
        """Evaluates the newest pending pose now, whatever the rate (run() keeps the
        rate). Returns the Clearance published, or None."""
        pending = self.take()
        return None if pending is None else self.evaluate(*pending)

    def run(self, stop):
        """Evaluates the newest pose, at most once per period, until stop (an Event) is
        set. The rate is kept by waiting before the evaluation: the pose taken is the
        newest at the moment the evaluation starts."""
        while not stop.is_set():
            with self.lock:
                if self.pending is None:
                    self.lock.wait(0.1)
                    continue
            now = self.wall()
            if self.next_start is not None and now < self.next_start:
                stop.wait(self.next_start - now)
                continue
            self.next_start = self.wall() + self.period
            with running.quiet_at_shutdown():   # topics close under a pose evaluated
                self.evaluate_pending()

    def seabed_depth(self, now):
        """The seabed's depth (m) if a range is fresh enough, else None."""
        with self.lock:
            seabed = self.seabed
        if seabed is None or now - seabed[2] > self.altimeter_timeout:
            return None
        return seabed[0]

    def evaluate(self, message, arrival):
        caller = (getattr(message, "_connection_header", None) or {}).get("callerid", "?")
        if message.header.stamp.is_zero() or len(message.name) != len(message.position):
            with self.lock:
                self.refused += 1
            rospy.logerr_throttle(WARNING_PERIOD, "joint state from %s without a stamp or "
                                  "with %d names and %d positions: not evaluated" % (
                                      caller, len(message.name), len(message.position)))
            return None
        names, warnings = self.names.check(message.name, caller)
        for warning in warnings:
            rospy.logwarn(warning)
        positions = dict(zip(names, message.position))
        # A joint without a value, or not a number (as raptor_state_publisher, which
        # gives its links no tf): the links it moves are left out, and said to be. The
        # 0 put in its place moves only those links, which are not checked.
        missing = sorted(n for n in self.engines.joint_names
                         if not math.isfinite(positions.get(n, math.nan)))
        engine, left_out = self.engines.for_missing(missing)
        positions.update((n, 0.0) for n in missing)
        depth = self.seabed_depth(self.clock())
        if depth != engine.seabed_depth:
            engine.set_seabed(depth)
        try:
            result = engine.evaluate(positions)
        except ValueError as error:      # cannot happen with the names above; said if it does
            with self.lock:
                self.not_evaluated = str(error)
            rospy.logwarn_throttle(WARNING_PERIOD, "pose from %s not evaluated: %s"
                                   % (caller, error))
            return None
        clearance = self.to_message(result, message.header.stamp, depth, arrival)
        clearance.not_checked = left_out
        clearance.not_checked_joints = missing
        with self.lock:
            self.evaluated += 1
            self.last = (clearance, arrival)
            self.not_evaluated = None
        self.publisher.publish(clearance)
        self.show(result, message.header.stamp, depth, positions)
        return clearance

    def to_message(self, result, stamp, depth, arrival):
        clearance = Clearance()
        clearance.header.stamp = stamp
        clearance.header.frame_id = BASE
        clearance.level = result.level
        clearance.min_distance = result.distance
        if result.pair is not None:
            clearance.link_a, clearance.link_b = result.pair
            clearance.point_a, clearance.point_b = (to_point(result.point_a),
                                                    to_point(result.point_b))
        clearance.pairs = [PairClearance(p.a, p.b, p.distance, p.level)
                           for p in result.pairs]
        clearance.vehicle = self.vehicle.name if self.vehicle is not None else ""
        clearance.seabed_checked = depth is not None
        clearance.seabed_depth = depth if depth is not None else float("nan")
        with self.lock:
            seabed, dropped = self.seabed, self.dropped
        clearance.seabed_age = (arrival - seabed[2]) if depth is not None else float("nan")
        clearance.poses_dropped = dropped
        return clearance

    # -- markers ----------------------------------------------------------------------
    def show(self, result, stamp, depth, positions=None):
        """Publishes the markers when the level or the pair changed, else at most once
        per marker period. positions: {joint: value} of the pose, for the text's place
        above the arm."""
        now = self.wall()
        key = (result.level, result.pair)
        if key == self.markers_shown and self.markers_at is not None \
                and now - self.markers_at < self.marker_period:
            return
        self.markers_shown, self.markers_at = key, now
        arm_top = None
        if positions is not None and result.level != severity.OK:
            origins = health_markers.arm_origins(self.urdf, positions)
            arm_top = max(z for _, _, z in origins.values())
        items = clearance_markers.drawing(result, self.fixed_bodies, engine_module.SEABED,
                                          depth, arm_top)
        markers = [delete_all()]
        for index, item in enumerate(items):
            marker = self.marker_for(index, item, stamp)
            if marker is not None:
                markers.append(marker)
        self.marker_publisher.publish(MarkerArray(markers=markers))

    def marker_for(self, index, item, stamp):
        identity = Quaternion(0, 0, 0, 1)
        if isinstance(item, clearance_markers.Line):
            marker = Marker(type=Marker.LINE_LIST, ns="clearance_line", id=index,
                            points=[to_point(item.start), to_point(item.end)],
                            color=ColorRGBA(*item.color), scale=Vector3(0.006, 0, 0),
                            pose=Pose(orientation=identity))
        elif isinstance(item, clearance_markers.Label):
            marker = Marker(type=Marker.TEXT_VIEW_FACING, ns="clearance_text", id=index,
                            text=item.text, color=ColorRGBA(*item.color),
                            pose=Pose(position=to_point(item.position), orientation=identity),
                            scale=Vector3(0, 0, clearance_markers.TEXT_HEIGHT_M))
        elif isinstance(item, clearance_markers.LinkBody):
            visual = self.urdf.visual(item.link)
            if visual is None:
                return None
            marker = Marker(type=Marker.MESH_RESOURCE, ns="clearance_links", id=index,
                            mesh_resource=visual.filename, frame_locked=True,
                            color=ColorRGBA(*item.color), scale=Vector3(*visual.scale),
                            pose=Pose(position=Point(*visual.xyz), orientation=Quaternion(
                                *transforms.quaternion_from_rpy(visual.rpy))))
            marker.header.frame_id = item.link   # moves with the link, on tf
            return marker
        elif isinstance(item, clearance_markers.FixedBody):
            if item.type == "box":
                kind, scale = Marker.CUBE, Vector3(*item.dimensions)
            else:
                radius, length = item.dimensions
                kind, scale = Marker.CYLINDER, Vector3(2 * radius, 2 * radius, length)
            rotation = transforms.quaternion_from_matrix(item.pose[:3, :3])
            marker = Marker(type=kind, ns="clearance_vehicle", id=index, scale=scale,
                            color=ColorRGBA(*item.color), pose=Pose(
                                position=to_point(item.pose[:3, 3]),
                                orientation=Quaternion(*rotation)))
        else:   # SeabedPlane
            marker = Marker(type=Marker.CUBE, ns="clearance_seabed", id=index,
                            color=ColorRGBA(*item.color),
                            scale=Vector3(item.side, item.side, item.thickness),
                            pose=Pose(position=Point(0, 0, -item.depth - item.thickness / 2),
                                      orientation=identity))
        marker.header.frame_id = BASE
        marker.header.stamp = stamp
        return marker

    # -- diagnostics ------------------------------------------------------------------
    def diagnose(self, stat):
        """The "Clearance" status: the last evaluated pose's level, pair and distance;
        WARN when there is none yet, when the last pose could not be evaluated, or when
        none came for POSE_TIMEOUT_S."""
        now = self.clock()
        with self.lock:
            last, reason = self.last, self.not_evaluated
            counts = (self.received, self.evaluated, self.dropped, self.refused)
            source_level, source_text = self.source.status("the clearance")
            ignored = self.source.ignored
        if last is None:
            stat.summary(severity.WARN, "not checked: %s" % (
                reason or "no joint state evaluated yet"))
        else:
            clearance, arrival = last
            text = "%s: %s" % (severity.LEVEL_NAMES[clearance.level], describe(clearance))
            level = clearance.level
            if clearance.not_checked:
                # the one rule's words (link/causes.py), as the 3D view and the console
                text += "; %s (links not checked: %s)" % (
                    causes.no_answer("clearance", unmeasured=clearance.not_checked_joints),
                    ", ".join(clearance.not_checked))
            if reason:
                level = max(level, severity.WARN)
                text = "last pose not checked (%s); before it %s" % (reason, text)
            age = now - arrival
            if age > POSE_TIMEOUT_S:
                level = max(level, severity.WARN)
                text += "; no pose for %s" % causes.format_age(age)
            if source_level > severity.OK:       # two publishers on /raptor
                level = max(level, source_level)
                text += "; " + source_text
            stat.summary(level, text)
            stat.add("Minimum distance (m)", "%.4f" % clearance.min_distance)
            stat.add("Pair", "%s - %s" % (clearance.link_a, clearance.link_b))
            stat.add("Pairs checked", str(len(clearance.pairs)))
        stat.add("Vehicle", self.vehicle.name if self.vehicle is not None else "none")
        stat.add("Poses received", str(counts[0]))
        stat.add("Poses evaluated", str(counts[1]))
        stat.add("Poses dropped (a newer one came first)", str(counts[2]))
        stat.add("Poses refused (no stamp, or names and positions differ)", str(counts[3]))
        stat.add("Poses of another source left out", str(ignored))
        return stat

    def diagnose_seabed(self, stat):
        """The "Seabed" status: OK when checked or when no altimeter is configured (the
        message says it is not checked); WARN when an altimeter is configured and its
        range is missing or older than the timeout."""
        now = self.clock()
        with self.lock:
            seabed, ranges = self.seabed, self.ranges
            check = self.range_filter()
            ignored, last_ignored = dict(check.ignored), check.last_ignored
        if self.altimeter_topic is None:
            stat.summary(severity.OK, "no altimeter (~altimeter_topic empty): seabed not "
                         "checked")
            return stat
        # why ranges were refused, when that is why the seabed is not checked
        why = ("; %d ranges ignored, the last: %s" % (sum(ignored.values()), last_ignored)
               if last_ignored else "")
        if seabed is None:
            stat.summary(severity.WARN, "no valid range from %s yet: seabed not checked%s"
                         % (self.altimeter_topic, why))
        elif now - seabed[2] > self.altimeter_timeout:
            stat.summary(severity.WARN, "range from %s is %.1f s old (more than %.1f s): "
                         "seabed not checked%s" % (self.altimeter_topic, now - seabed[2],
                                                   self.altimeter_timeout, why))
        else:
            stat.summary(severity.OK, "seabed %.2f m below base_link (range %.2f m from the "
                         "altimeter %.2f m above base_link; ROV assumed level)" % (
                             seabed[0], seabed[1], self.altimeter_offset))
        stat.add("Ranges received", str(ranges))
        for reason, label in altimeter_module.REASONS.items():
            stat.add(label, str(ignored[reason]))
        stat.add("Last range ignored", last_ignored or "none")
        stat.add("Altimeter frame", check.frame_text())
        return stat


def describe(clearance):
    """'gripper - vehicle/porch: 43 mm' of a Clearance message."""
    if not clearance.link_a:
        return "no pair checked"
    return "%s - %s: %s" % (clearance.link_a, clearance.link_b,
                            clearance_markers.format_distance(clearance.min_distance))


def main():
    rospy.init_node(NAME)
    watch_master(keep=("robot_description",))
    if LIBRARY_MISSING:
        line = "clearance off: %s" % LIBRARY_MISSING
        sys.stderr.write("%s: %s\n" % (NAME, line))
        return reporting.stay_down(line)
    try:
        urdf = urdf_model.UrdfModel(rospy.get_param("robot_description"))
        refuse_moved_params(rospy.has_param)
        engines, limits, vehicle = builder.build_engines(urdf, rospy.get_param("~vehicle", ""))
        altimeter = altimeter_settings(rospy.get_param("~altimeter_topic", ""),
                                       rospy.get_param("~altimeter_offset_m", None),
                                       vehicle, limits.altimeter_timeout_s)
        known = engines.joint_names
        names = joint_names.JointNames(
            known, joint_names.parse_name_map(rospy.get_param("~name_map", None), known))
    except (ValueError, KeyError) as error:   # DataFileError is a ValueError
        sys.stderr.write("%s: %s\n" % (NAME, error))
        return reporting.stay_down(str(error))
    node = ClearanceNode(engines, rospy.Publisher("raptor/clearance", Clearance, queue_size=10),
                         refreshed_markers.RefreshedMarkers(rospy.Publisher(
                             "raptor/clearance_markers", MarkerArray, queue_size=2,
                             latch=True)).start(),
                         rospy.get_time, urdf, limits.rate_hz, vehicle, names, altimeter,
                         topic=rospy.resolve_name("raptor"))
    rospy.loginfo("%s: %d pairs checked at most %g poses/s; vehicle: %s; altimeter: %s",
                  NAME, len(engines.full.pairs), limits.rate_hz,
                  vehicle.name if vehicle else "none", altimeter[0] or "none")
    rospy.Subscriber("raptor", JointState, node.on_joint_state, queue_size=10,
                     tcp_nodelay=True)
    if altimeter[0]:
        rospy.Subscriber(altimeter[0], Range, node.on_range, queue_size=5)
    reporting.start("raptor", [("Clearance", node.diagnose), ("Seabed", node.diagnose_seabed)])
    running.WorkerThread(node.run, "clearance").start().spin()
    return 0


if __name__ == "__main__":
    sys.exit(main())
