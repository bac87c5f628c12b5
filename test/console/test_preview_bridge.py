"""The console hears raptor_preview: RosBridge keeps the newest raptor/preview
(raptor_viz/Preview) as a PreviewReport and hands it over with drain(); none before one
came (no preview: the console shows none of it). rospy's Subscriber and clock are replaced."""
import math

import pytest
import rospy

from raptor_viz.console import preview_model, ros_bridge
from raptor_viz.link import severity
from raptor_viz.model import joints
from raptor_viz.msg import Preview

ARM = ["shoulder_azimuth", "shoulder_elevation", "elbow_pivot", "wrist_pitch", "wrist_yaw",
       "wrist_rotate"]


@pytest.fixture
def bridge(monkeypatch):
    subscribed = []
    clock = {"now": 1000.0}
    monkeypatch.setattr(rospy, "Subscriber",
                        lambda topic, kind, *args, **kwargs: subscribed.append((topic, kind)))
    monkeypatch.setattr(rospy, "get_time", lambda: clock["now"])
    made = ros_bridge.RosBridge()
    made.subscribed = subscribed
    return made


def preview_message(has_solution=True):
    radians = [math.radians(v) for v in (10, -60, 100, 30, 0, 0)]
    return Preview(verdict=Preview.REACHABLE if has_solution else Preview.BLOCKED_BY_LIMIT,
                   text="reachable" if has_solution else "blocked by elbow_pivot",
                   has_solution=has_solution, name=ARM, measured=[0.0] * 6, preview=radians,
                   delta=radians, level=[0, 0, 1 if has_solution else 2, 0, 0, 0],
                   flag=["", "", "near limit" if has_solution else "blocked", "", "", ""],
                   clearance_checked=True, clearance_level=0)


def test_the_bridge_subscribes_to_raptor_preview(bridge):
    assert ("raptor/preview", Preview) in bridge.subscribed
    assert bridge.drain().preview is None          # no raptor_preview heard: no panel


def test_the_newest_preview_comes_with_drain_and_stays(bridge):
    bridge._on_preview(preview_message(has_solution=False))
    bridge._on_preview(preview_message())
    report = bridge.drain().preview
    assert report.received == 1000.0 and report.names == ARM
    assert report.verdict_text == "reachable" and report.levels == [0, 0, 1, 0, 0, 0]
    assert report.preview[2] == pytest.approx(math.radians(100))
    assert bridge.drain().preview is report       # the preview stays until a new one
    status = preview_model.preview_status(report, joints.load(), {})
    assert status.shown and status.level == severity.WARN
    assert status.rows[2].texts[preview_model.COLUMN["Flag"]] == "near limit"


def test_a_serialised_preview_reads_the_same(bridge):
    """Through rospy's (de)serialisation, as it comes off the wire: uint8[] as bytes."""
    import io
    buffer = io.BytesIO()
    preview_message(has_solution=False).serialize(buffer)
    received = Preview()
    received.deserialize(buffer.getvalue())
    bridge._on_preview(received)
    report = bridge.drain().preview
    assert report.levels == [0, 0, 2, 0, 0, 0] and report.preview == []
    status = preview_model.preview_status(report, joints.load(), {})
    assert status.level == severity.ERROR and status.rows[2].level == severity.ERROR
