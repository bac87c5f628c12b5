"""The console's window shows the preview beside the joint table (console/window.py):
hidden while raptor_preview has sent nothing, shown with the verdict and the deltas from
the measured values once a preview comes, offscreen and without rviz or ROS (a bridge of
plain data)."""
import math
import os

import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
from python_qt_binding.QtWidgets import QApplication  # noqa: E402

from raptor_viz.console.joint_table import WIDGET_COLUMN  # noqa: E402
from raptor_viz.console.preview_model import PreviewReport  # noqa: E402
from raptor_viz.console.ros_bridge import Batch, JointSample  # noqa: E402
from raptor_viz.console.window import ConsoleWindow  # noqa: E402
from raptor_viz.model import joints  # noqa: E402

NOW = 100.0
ARM = ["shoulder_azimuth", "shoulder_elevation", "elbow_pivot", "wrist_pitch", "wrist_yaw",
       "wrist_rotate"]


class Bridge(object):
    """What ConsoleWindow reads of a RosBridge: drain() -> Batch."""

    def __init__(self):
        self.preview = None

    def drain(self):
        names = tuple(joints.load().names)
        sample = JointSample(NOW, NOW, names, tuple([0.0] * len(names)))
        return Batch(joints=[sample], health=None, camera=None, joint_rate=10.0,
                     health_received=0, acknowledged=None, commands=(), recording=None,
                     clearances=(), clearance=None, preview=self.preview)


@pytest.fixture(scope="module")
def app():
    return QApplication.instance() or QApplication(["test_preview_window"])


@pytest.fixture
def window(app):
    bridge = Bridge()
    made = ConsoleWindow(bridge, joints.load(), rviz_config="", clock=lambda: NOW, rviz=False)
    made.timer.stop()          # ticked by the test
    made.resize(1400, 800)
    made.show()
    made.arrange()
    yield made
    made.close()


def test_no_preview_no_panel(window):
    window.tick()
    assert window.table.isVisible()
    assert not window.preview.isVisible() and not window.preview_status.shown
    assert window.table.isColumnHidden(WIDGET_COLUMN["PREVIEW"])


def test_a_preview_shows_beside_the_table_with_deltas_from_the_measured_pose(window):
    window.bridge.preview = PreviewReport(
        received=NOW, verdict_text="reachable", names=ARM, measured=[0.1] * 6,
        preview=[math.radians(20)] + [0.0] * 5, delta=[0.0] * 6, levels=[0] * 6,
        flags=[""] * 6)
    window.plots_due_at = -math.inf
    height = window.left.sizes()[1]
    window.tick()
    assert window.preview.isVisible() and window.table.isVisible()
    assert window.preview.text() == "PREVIEW: reachable"
    # from the measured 0.0 the console has now, not the 0.1 the preview was solved from
    delta = window.table.item(0, WIDGET_COLUMN["\u0394 to set"]).text()
    assert delta == "+20.0\u00b0"
    assert window.preview_status.rows[0].delta == pytest.approx(math.radians(20))
    assert not window.table.isColumnHidden(WIDGET_COLUMN["PREVIEW"])
    # the verdict over the table, which keeps all its rows in view
    assert window.preview.geometry().bottom() <= window.table.geometry().top()
    assert window.left.sizes()[1] > height
    assert window.table.height() >= window.table.table_height() - 2
