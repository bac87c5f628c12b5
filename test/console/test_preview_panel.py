"""The preview in the console's widgets, offscreen: the joint table's PREVIEW and delta
columns (console/joint_table.py), hidden without a preview, each cell in the preview
row's level's colours (the severity table's), an OK value in the preview's cyan, never in
the measured row's colours; and the verdict line (console/preview_panel.py)."""
import math
import os

import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
from python_qt_binding.QtCore import Qt  # noqa: E402
from python_qt_binding.QtWidgets import QApplication, QWidget  # noqa: E402

from raptor_viz.console import joint_table, preview_model, preview_panel, table_model  # noqa: E402
from raptor_viz.console.joint_table import WIDGET_COLUMN  # noqa: E402
from raptor_viz.console.preview_model import PreviewReport  # noqa: E402
from raptor_viz.link import health, severity  # noqa: E402
from raptor_viz.model import joints  # noqa: E402

ARM = ["shoulder_azimuth", "shoulder_elevation", "elbow_pivot", "wrist_pitch", "wrist_yaw",
       "wrist_rotate"]
NOW = 10.0
PREVIEW, DELTA = WIDGET_COLUMN["PREVIEW"], WIDGET_COLUMN["\u0394 to set"]


@pytest.fixture(scope="module")
def app():
    return QApplication.instance() or QApplication(["test_preview_panel"])


@pytest.fixture
def table(app):
    made = joint_table.JointTable(list(joints.load()))
    made.show()
    yield made
    made.close()


@pytest.fixture
def verdict(app):
    window = QWidget()
    made = preview_panel.PreviewVerdict(window)
    window.show()
    yield made
    window.close()


def status(levels, preview=True, text="reachable", flags=None):
    values = [math.radians(v) for v in (10, -60, 100, 30, 0, 0)]
    report = PreviewReport(received=0.0, verdict_text=text, names=ARM, measured=[0.0] * 6,
                           preview=values if preview else [], delta=values if preview else [],
                           levels=list(levels), flags=flags or [""] * 6)
    return preview_model.preview_status(report, joints.load(), {})


def background(table, row, column):
    colour = table.item(row, column).data(Qt.BackgroundRole)
    return None if colour is None else colour.name()


def foreground(table, row, column):
    colour = table.item(row, column).data(Qt.ForegroundRole)
    return None if colour is None else colour.name()


def test_no_preview_columns_without_a_preview(table):
    assert table.isColumnHidden(PREVIEW) and table.isColumnHidden(DELTA)
    assert table.horizontalHeaderItem(PREVIEW).text() == "PREVIEW"
    # beside the measured value
    assert PREVIEW == WIDGET_COLUMN["Value"] + 1 and DELTA == PREVIEW + 1


def test_the_preview_beside_the_measured_value_in_its_levels_colours(table):
    table.set_preview(status((0, severity.WARN, severity.ERROR, 0, 0, 0),
                             flags=["", "near limit", "at limit", "", "", ""]))
    assert not table.isColumnHidden(PREVIEW) and not table.isColumnHidden(DELTA)
    assert table.item(2, PREVIEW).text() == "100.0\u00b0"
    assert table.item(2, DELTA).text() == "+100.0\u00b0"
    assert table.item(1, DELTA).toolTip() == "near limit"
    assert background(table, 0, PREVIEW) is None
    assert foreground(table, 0, PREVIEW) == joint_table.PREVIEW_TEXT
    assert background(table, 1, PREVIEW) == severity.HEX[severity.WARN].lower()
    assert background(table, 2, DELTA) == severity.HEX[severity.ERROR].lower()
    # the jaw is not in the preview: empty cells
    assert table.item(6, PREVIEW).text() == "" and background(table, 6, PREVIEW) is None


def test_the_measured_rows_colours_do_not_touch_the_previews_cells(table):
    table.set_preview(status((0,) * 6))
    flagged = table_model.HealthReport(
        received_at=NOW, link_state=health.LINK_OK, link_message="ok", frame_rate=100.0,
        last_frame_age=0.0, frames=1, dropped=0, rejected=0,
        joints={n: (health.FLAG_FROZEN if n == "elbow_pivot" else 0, 0.1, 0.0)
                for n in joints.load()})
    rows = table_model.joint_rows(joints.load(), {n: (NOW, 0.0) for n in joints.load()},
                                  flagged, NOW)
    table.set_rows(rows)
    assert background(table, 2, WIDGET_COLUMN["Value"]) == severity.HEX[severity.ERROR].lower()
    assert background(table, 2, PREVIEW) is None            # the preview is fine there
    assert table.item(2, WIDGET_COLUMN["Flags"]).text() == "frozen"


def test_a_cell_that_turns_ok_loses_its_red_and_the_columns_hide_again(table):
    table.set_preview(status((0,) * 6))
    table.set_preview(status((0, 0, severity.ERROR, 0, 0, 0)))   # same texts, now red
    assert background(table, 2, PREVIEW) == severity.HEX[severity.ERROR].lower()
    table.set_preview(status((0,) * 6))
    assert background(table, 2, PREVIEW) is None
    table.set_preview(preview_model.preview_status(None, joints.load(), {}))
    assert table.isColumnHidden(PREVIEW) and table.isColumnHidden(DELTA)


def test_blocked_without_a_solution_leaves_the_blocking_joint_red(table):
    table.set_preview(status((0, 0, severity.ERROR, 0, 0, 0), preview=False,
                             flags=["", "", "blocked", "", "", ""]))
    assert table.item(2, PREVIEW).text() == "\u2014"
    assert background(table, 2, PREVIEW) == severity.HEX[severity.ERROR].lower()
    assert background(table, 0, PREVIEW) is None


def test_the_verdict_line(verdict):
    assert not verdict.isVisible()
    verdict.set_status(status((0, severity.WARN, 0, 0, 0, 0), text="reachable, near a limit"))
    assert verdict.isVisible() and verdict.text() == "PREVIEW: reachable, near a limit"
    assert severity.TEXT_HEX[severity.WARN] in verdict.styleSheet()
    verdict.set_status(status((0,) * 6))
    assert joint_table.PREVIEW_TEXT in verdict.styleSheet()
    verdict.set_status(preview_model.preview_status(None, joints.load(), {}))
    assert not verdict.isVisible()
