"""raptor_state_publisher: robot_state_publisher's job for the live arm, frame by frame.

Subscribes joint_states (sensor_msgs/JointState) and publishes, for every message, one
tf2_msgs/TFMessage on /tf with the message's own stamp: each moving joint's transform
(raptor_viz.model.joint_transforms); the fixed joints once on /tf_static (latched).
display.launch feeds it raptor/latest on a live source: the newest frame at most 100
times a second (serial.yaml latest_rate_hz), as tf of each of 500 to 1,818 frames a
second cost this node and every tf listener far more than rviz's 30 pictures a second
can show (docs/performance.md, issue 21).

Why not robot_state_publisher on the live path (docs/performance.md): Debian's 1.15
subscribes with a queue of one message and makes three parameter-server calls per
message (ros/robot_state_publisher#200), so at the arm's 500 frames/s it skips frames and
loads the master. Here every message read from the socket is taken (no queue trimming;
if this node falls behind, it is the publisher's own queue that overflows, and the gap
in header.seq is reported), nothing is throttled, and a message is never re-stamped: a
joint state without a stamp or with names and positions of different lengths is
refused, a repeated stamp is published once.

A joint a message leaves out (raptor_serial_node leaves out a joint that is not measured:
docs/health.md, "Per-joint validity") or gives as NaN is *held*: its transform is
published at each message's stamp with its last finite value, so that the links it moves
stay where the last valid reading put them and the rest of the arm stays live, instead of
rviz drawing those links at the fixed frame (a link without tf) or the whole chain at an
old time. tf carries no validity: what is measured is what /raptor names, and
raptor/health flags the joint "not measured" (the 3D view draws its links so). This node
says what it holds too, on /diagnostics ("Held joints", ERROR while one is held, with
how long). A joint never given a finite value gets no transform.

One source: the joint states of one publisher go to tf, the first heard, until it has
been silent one_source.WINDOW_S (a respawned or replaced source is then followed). Another
one sending at the same time is counted and left out, not interleaved with the arm's
poses, and the "Sources" status is ERROR naming both ("two sources on /raptor: A and B").
With ~source_topic (display.launch: raptor, when joint_states is raptor/latest, which
only the serial node publishes) the sources are those of that topic: the master is asked
twice a second who publishes it, and only while two nodes do is it read
(display.source_watch).

Joint names: ~name_map ({old name: URDF name}, default none) renames the joints of
incoming messages before tf is computed, for publishers of the thesis's time (Code 5.7
names them joint0 ... joint4). A name the URDF still does not have is ignored, as
robot_state_publisher does, but not silently: one warning per name on the log (with the
publisher and a ~name_map hint, display.joint_names) and a WARN status "Joint names" on
/diagnostics listing them.

Frame prefix: ~frame_prefix (default empty: the URDF's link names, unchanged) names a
second copy of the arm on tf, e.g. the master arm's commanded pose (display.launch
ghost:=true: joint_states remapped to raptor/command, ~frame_prefix command/). Every frame
this node publishes, parent and child, moving and fixed, then starts with the prefix, so
that copy can never be taken for the measured arm; one more transform on /tf_static, the
identity from the URDF's unprefixed root link (base_link, or the mount's parent) to the
prefixed root, puts it where the arm's base is in rviz's fixed frame. The prefix is
given with or without its trailing slash: "command" and "command/" both name frames
"command/<link>", which is where rviz's RobotModel with "TF Prefix: command" looks for
them (rviz/raptor.rviz, "Commanded (ghost)"); leading slashes are dropped, as tf2 frame
names have none.

Params: robot_description (URDF, as robot_state_publisher), ~name_map, ~frame_prefix,
~source_topic (default none: joint_states' own publishers).

StatePublisher takes the tf tree, the publishers and the clock as arguments, so that
pytest drives it without a master; main() makes the ROS connections.
"""
import math
import threading
import time

import rosgraph
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import JointState
from tf2_msgs.msg import TFMessage

from raptor_viz.display import joint_names, one_source, source_watch, stamps
from raptor_viz.link import severity
from raptor_viz.model import joint_transforms, urdf_model
from raptor_viz.nodes import reporting, running
from raptor_viz.nodes.master_watch import watch_master

NAME = "raptor_state_publisher"
WARNING_PERIOD = 10.0   # s between repeats of one warning
SOURCE_CHECK_S = 0.5    # s between questions to the master about ~source_topic


def normalized_prefix(frame_prefix):
    """"command", "command/" and "/command/" -> "command/"; "" (or None) -> "": the
    string put in front of each link name, as rviz's RobotModel "TF Prefix" does."""
    stripped = str(frame_prefix or "").strip().strip("/")
    return stripped + "/" if stripped else ""


def root_link(tree):
    """The link that is no joint's child: the URDF's root (base_link, or the mount's
    parent link)."""
    moving, _ = tree.moving({name: 0.0 for name in tree.moving_joint_names})
    joints = list(tree.static) + moving
    roots = {t.parent for t in joints} - {t.child for t in joints}
    if len(roots) != 1:
        raise ValueError("expected one root link, found %s" % sorted(roots))
    (root,) = roots
    return root


def to_message(transform, stamp, prefix=""):
    message = TransformStamped()
    message.header.stamp = stamp
    message.header.frame_id = prefix + transform.parent
    message.child_frame_id = prefix + transform.child
    t, r = message.transform.translation, message.transform.rotation
    t.x, t.y, t.z = transform.translation
    r.x, r.y, r.z, r.w = transform.rotation
    return message


class StatePublisher(object):
    """tree: model.joint_transforms.JointTransforms; publisher: takes TFMessage (/tf);
    static_broadcaster: takes a list of TransformStamped (/tf_static); clock: () ->
    rospy.Time, for the static transforms' stamp; names: display.joint_names.JointNames
    (the URDF's joints and ~name_map; default: the tree's moving joints, no map);
    frame_prefix: ~frame_prefix (normalized_prefix), default none."""

    def __init__(self, tree, publisher, static_broadcaster, clock, names=None,
                 frame_prefix="", topic="joint_states", wall=time.monotonic):
        self.tree = tree
        self.source = one_source.OneSource(topic, wall=wall)
        self.tree_joints = tree.input_names
        self.prefix = normalized_prefix(frame_prefix)
        self.names = (joint_names.JointNames(tree.moving_joint_names) if names is None
                      else names)
        # rospy calls back from one thread per publisher of joint_states.
        self.lock = threading.Lock()
        self.last_stamp = None
        self.held = {}           # URDF name -> last finite value
        self.fresh_at = {}       # URDF name -> stamp (s) of that value
        self.newest = None       # stamp (s) of the newest message published
        self.last_seq = {}
        self.skipped = 0
        self.refused_stamps = 0
        self.publisher = publisher
        stamp = clock()
        static = [to_message(t, stamp, self.prefix) for t in tree.static]
        if self.prefix:
            # The prefixed copy hangs from the real root, at its place: identity.
            root = root_link(tree)
            static.append(to_message(joint_transforms.Transform(
                root, self.prefix + root, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)), stamp))
        static_broadcaster.sendTransform(static)

    def on_joint_state(self, message):
        with self.lock:
            self.publish(message)

    def publish(self, message):
        caller = message._connection_header["callerid"]
        self.count_skipped(caller, message)
        if not self.source.follows(caller):
            return
        stamp = message.header.stamp
        if stamp.is_zero():
            rospy.logerr_throttle(WARNING_PERIOD, "joint state from %s has no stamp: not "
                                  "published to tf" % caller)
            return
        refused = stamps.refusal(stamp.to_sec(), rospy.get_time())
        if refused:     # it would end or hold every tf listener, rviz too (display.stamps)
            self.refused_stamps += 1
            rospy.logerr_throttle(WARNING_PERIOD, "joint state from %s %s: not published "
                                  "to tf (%d so far)" % (caller, refused, self.refused_stamps))
            return
        if len(message.name) != len(message.position):
            rospy.logerr_throttle(WARNING_PERIOD, "joint state from %s has %d names and %d "
                                  "positions: not published to tf"
                                  % (caller, len(message.name), len(message.position)))
            return
        if stamp == self.last_stamp:
            return
        self.last_stamp = stamp
        names, warnings = self.names.check(message.name, caller)
        for warning in warnings:
            rospy.logwarn(warning)
        transforms = self.hold(names, message.position, stamp.to_sec())
        if transforms:
            with running.quiet_at_shutdown():   # /tf closes under a callback at shutdown
                self.publisher.publish(TFMessage([to_message(t, stamp, self.prefix)
                                                  for t in transforms]))

    def hold(self, names, positions, stamp):
        """The transforms for a message: its finite values, and the last finite value of
        every joint it leaves out or gives as NaN (held)."""
        for name, value in zip(names, positions):
            # only the tree's joints are kept: a publisher of made-up names grows nothing
            if name in self.tree_joints and math.isfinite(value):
                self.held[name] = value
                self.fresh_at[name] = stamp
        self.newest = stamp
        transforms, _ = self.tree.moving(self.held)
        return transforms

    def held_joints(self):
        """(name, s held) of each joint published with an older value than the newest
        message's, in the tree's order."""
        newest = self.newest
        return [(name, newest - self.fresh_at[name]) for name in self.tree.moving_joint_names
                if name in self.fresh_at and self.fresh_at[name] < newest]

    def diagnose_held(self, stat):
        """The "Held joints" status: ERROR while a joint's tf is its last valid value."""
        with self.lock:
            held = self.held_joints()
        if held:
            stat.summary(severity.ERROR, "held at the last valid value (not measured): %s"
                         % ", ".join("%s for %.1f s" % item for item in held))
        else:
            stat.summary(severity.OK, "every joint's tf is from the newest joint state")
        for name, seconds in held:
            stat.add("%s held for (s)" % name, "%.3f" % seconds)
        return stat

    def diagnose_names(self, stat):
        """The "Joint names" status: WARN while some joint state named a joint the URDF
        does not have (since the start), listing them."""
        with self.lock:
            unknown = self.names.summary()
            mapped = dict(self.names.name_map)
        if unknown:
            stat.summary(severity.WARN, "not in the URDF, ignored: %s" % unknown)
        else:
            stat.summary(severity.OK, "every joint named is in the URDF")
        stat.add("Name map (~name_map)", ", ".join("%s -> %s" % item
                                                  for item in sorted(mapped.items()))
                 or "none")
        return stat

    def diagnose_sources(self, stat):
        """The "Sources" status: ERROR while two publishers send joint states at once,
        naming both and the one followed (display.one_source); OK with one."""
        with self.lock:
            level, message = self.source.status("tf")
            followed, ignored = self.source.followed, self.source.ignored
        stat.summary(level, message)
        stat.add("Followed", followed or "none")
        stat.add("Joint states of other sources not put on tf", ignored)
        stat.add("Joint states refused for their stamp", self.refused_stamps)
        return stat

    def on_source(self, message):
        """A message of ~source_topic (raw: never decoded), read only while two nodes
        publish it: who sends, for the "Sources" status."""
        caller = (getattr(message, "_connection_header", None) or {}).get("callerid", "?")
        with self.lock:
            self.source.follows(caller)

    def count_skipped(self, caller, message):
        """Gaps in one publisher's header.seq (rospy numbers each message it sends) are
        joint states lost before they reached us: the publisher's queue overflowed
        because this node fell behind."""
        if caller not in self.last_seq and self.last_seq:
            rospy.logwarn("joint states from %s as well as %s: two sources; tf follows one "
                          "at a time (the \"Sources\" status)"
                          % (caller, ", ".join(sorted(self.last_seq))))
        last = self.last_seq.get(caller)
        self.last_seq[caller] = message.header.seq
        if last is not None and message.header.seq > last + 1:
            self.skipped += message.header.seq - last - 1
            rospy.logwarn_throttle(WARNING_PERIOD, "%d joint states lost before tf so far: "
                                   "this node fell behind %s" % (self.skipped, caller))


def watch_sources(node, topic):
    """Reads `topic` (raw) into node.on_source while two nodes publish it."""
    master = rosgraph.Master(rospy.get_name())

    def publishers(name):
        published, _, _ = master.getSystemState()
        return next((nodes for topic_name, nodes in published if topic_name == name), [])

    watch = source_watch.SourceWatch(
        topic, publishers,
        lambda name: rospy.Subscriber(name, rospy.AnyMsg, node.on_source, queue_size=None),
        lambda subscriber: subscriber.unregister())
    rospy.Timer(rospy.Duration(SOURCE_CHECK_S), lambda _: watch.check())
    return watch


def main():
    rospy.init_node(NAME)
    watch_master(keep=("robot_description",))
    model = urdf_model.UrdfModel(rospy.get_param("robot_description"))
    tree = joint_transforms.JointTransforms(model)
    # The moving joints first, base to tool: the hint for jointN counts in that order.
    known = tree.moving_joint_names + [n for n in model.joints
                                       if n not in tree.moving_joint_names]
    names = joint_names.JointNames(
        known, joint_names.parse_name_map(rospy.get_param("~name_map", None), known))
    if names.name_map:
        rospy.loginfo("%s: joint names mapped: %s", NAME, ", ".join(
            "%s -> %s" % item for item in sorted(names.name_map.items())))
    source_topic = rospy.get_param("~source_topic", "")
    node = StatePublisher(tree, rospy.Publisher("/tf", TFMessage, queue_size=1000),
                          tf2_ros.StaticTransformBroadcaster(), rospy.Time.now, names,
                          rospy.get_param("~frame_prefix", ""),
                          topic=rospy.resolve_name(source_topic or "joint_states"))
    if source_topic:
        watch_sources(node, rospy.resolve_name(source_topic))
    if node.prefix:
        rospy.loginfo("%s: frames prefixed %s, hung from %s", rospy.get_name(),
                      node.prefix, root_link(tree))
    rospy.Subscriber("joint_states", JointState, node.on_joint_state, queue_size=None,
                     tcp_nodelay=True)
    reporting.start("raptor", [("Joint names", node.diagnose_names),
                               ("Held joints", node.diagnose_held),
                               ("Sources", node.diagnose_sources)])
    rospy.spin()


if __name__ == "__main__":
    main()
