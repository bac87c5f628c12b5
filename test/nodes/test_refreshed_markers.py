"""nodes/refreshed_markers.py: markers get their lifetime, and a refresh in rospy's
shutdown does not end the timer's thread (a CI log showed "Exception in thread" from
publish() to a closed topic: rospy closes its topics before is_shutdown() turns true)."""
import pytest
import rospy
from visualization_msgs.msg import Marker, MarkerArray

from raptor_viz.display import liveness
from raptor_viz.nodes import refreshed_markers

pytestmark = pytest.mark.usefixtures("ros_wall_clock")


class ClosedAfter(object):
    """A publisher that takes `good` messages, then raises as a closed rospy topic."""

    def __init__(self, good):
        self.good = good
        self.sent = []

    def publish(self, message):
        if len(self.sent) >= self.good:
            raise rospy.ROSException("publish() to a closed topic")
        self.sent.append(message)


def markers():
    return MarkerArray(markers=[Marker(action=Marker.ADD), Marker(action=Marker.DELETEALL)])


def test_each_drawn_marker_gets_the_lifetime_and_is_sent_again():
    publisher = ClosedAfter(good=2)
    refreshed = refreshed_markers.RefreshedMarkers(publisher)
    refreshed.publish(markers())
    refreshed.refresh()
    first, again = publisher.sent
    assert again is first
    assert first.markers[0].lifetime.to_sec() == liveness.load().marker_lifetime_s
    assert first.markers[1].lifetime.to_sec() == 0.0     # DELETEALL: no lifetime


def test_a_closed_topic_in_shutdown_is_quiet(monkeypatch):
    refreshed = refreshed_markers.RefreshedMarkers(ClosedAfter(good=1))
    refreshed.publish(markers())
    monkeypatch.setattr(rospy.core, "is_shutdown_requested", lambda: True)
    monkeypatch.setattr(rospy.core, "is_shutdown", lambda: False)    # the hook's window
    refreshed.refresh()
    refreshed.publish(markers())


def test_a_closed_topic_outside_shutdown_is_raised(monkeypatch):
    refreshed = refreshed_markers.RefreshedMarkers(ClosedAfter(good=1))
    refreshed.publish(markers())
    monkeypatch.setattr(rospy.core, "is_shutdown_requested", lambda: False)
    with pytest.raises(rospy.ROSException):
        refreshed.refresh()
