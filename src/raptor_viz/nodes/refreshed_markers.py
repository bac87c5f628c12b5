"""Markers that go away with the node that drew them.

Not a node itself: the nodes that draw into the 3D view publish through it.

A latched MarkerArray stays in rviz for ever: a node that dies or hangs leaves its last
warning, clearance line or preview verdict on screen as if current (issue 20). Here every
marker gets a lifetime (liveness.yaml marker_lifetime_s, 1.5 s), and the last message is
sent again every report_period_s (0.5 s) from a timer, changed or not: while the node
lives its markers stay, and within the lifetime of its last refresh after it stops they
are gone by themselves, in every rviz, also one that no watcher reaches. rviz counts the
lifetime from the marker's receipt on its own clock (the bag's in a replay), so the
senders' clock does not matter.

Still latched: a viewer opened later gets the last message at once.
"""
import threading

import rospy
from visualization_msgs.msg import Marker, MarkerArray

from raptor_viz.display import liveness
from raptor_viz.nodes import running


class RefreshedMarkers(object):
    """publisher: a rospy.Publisher of Marker or MarkerArray. publish(message) as the
    publisher's; start() begins the refreshes (after rospy.init_node)."""

    def __init__(self, publisher, settings=None):
        settings = liveness.load() if settings is None else settings
        self.publisher = publisher
        self.lifetime = rospy.Duration(settings.marker_lifetime_s)
        self.period = settings.report_period_s
        self.last = None
        self.lock = threading.Lock()
        self.timer = None

    def publish(self, message):
        markers = message.markers if isinstance(message, MarkerArray) else [message]
        for marker in markers:
            if marker.action != Marker.DELETEALL:
                marker.lifetime = self.lifetime
        with self.lock:
            self.last = message
            self.send(message)

    def refresh(self, _event=None):
        with self.lock:
            if self.last is not None:
                self.send(self.last)

    def send(self, message):
        with running.quiet_at_shutdown():
            self.publisher.publish(message)

    def start(self):
        self.timer = rospy.Timer(rospy.Duration(self.period), self.refresh)
        return self
