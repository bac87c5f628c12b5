"""The joint plots' axes are modified individually (thesis 5.2.5, console/plots.py): the
mouse on a plot's y axis zooms and pans that plot's y only, which redraws then keep; a
double click gives it its default range back; the mouse on a plot area moves the time
axis that all plots share. Driven with real mouse events, offscreen, without ROS.

Also run under Python 3.8 with pyqtgraph 0.10 and PyQt5 5.14 by the Noetic check
(tools/noetic-check), which is why it needs no ROS and no rviz.
"""
import gc
import os

import numpy as np
import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
from python_qt_binding.QtCore import QEvent, QPoint, QPointF, Qt  # noqa: E402
from python_qt_binding.QtGui import QMouseEvent, QWheelEvent  # noqa: E402
from python_qt_binding.QtWidgets import (  # noqa: E402
    QApplication, QGraphicsLineItem, QGraphicsRectItem)
from python_qt_binding.QtTest import QTest  # noqa: E402

from raptor_viz.console import history, plots, table_model  # noqa: E402
from raptor_viz.model import joints  # noqa: E402
from continuous_limits import continuous_registry  # noqa: E402

NOW = 1000.0
#: One notch of a mouse wheel (Qt's angleDelta units).
NOTCH = 120
#: Between two mouse moves, ms: pyqtgraph (0.12+) drops moves that come faster than its
#: mouse rate limit (100 Hz by default), as a hand never sends them.
MOVE_INTERVAL_MS = 25


@pytest.fixture(scope="module")
def app():
    return QApplication.instance() or QApplication(["test_plots"])


@pytest.fixture
def panel(app):
    registry = joints.load()
    widget = plots.PlotPanel(registry)
    widget.resize(800, 900)
    widget.show()
    QTest.qWaitForWindowExposed(widget)
    samples = history.JointHistory(registry.names)
    times = NOW - 20.0 + np.arange(2000) * 0.01
    samples.add(times, tuple(registry.names), np.zeros((times.size, len(registry.names))))
    rows = table_model.joint_rows(registry, {n: (NOW, 0.0) for n in registry.names}, None, NOW)
    widget.refresh(samples, rows)
    app.processEvents()
    yield widget, samples, rows
    # Gone for good before the next test builds its panel: pyqtgraph 0.10 (Noetic's) lays
    # out a LabelItem before its __init__ has run through if a garbage collection deletes
    # an old panel meanwhile, and PyQt5 aborts on that AttributeError.
    widget.close()
    widget.deleteLater()
    QApplication.sendPostedEvents(None, QEvent.DeferredDelete)
    del widget
    gc.collect()


def y_range(joint_plot):
    return tuple(joint_plot.plot.vb.viewRange()[1])


def y_ranges(panel_widget, but=None):
    """{joint: y range} of every plot but `but`, rounded: a view that scales one axis
    (pyqtgraph 0.10) recomputes the other with a rounding difference of 1e-14."""
    return {p.name: tuple(round(v, 9) for v in y_range(p))
            for p in panel_widget.plots if p is not but}


def x_ranges(panel_widget):
    """Every plot's x range, rounded as y_ranges."""
    return [tuple(round(v, 9) for v in p.plot.vb.viewRange()[0]) for p in panel_widget.plots]


def view_point(panel_widget, item):
    """The centre of `item` (a plot's ViewBox or axis), in the view's coordinates. An
    axis's own rectangle, not its bounding one: with grid lines that spans the plot."""
    rect = item.mapRectToScene(item.boundingRect()) if isinstance(item, plots.pg.ViewBox) \
        else item.parentItem().mapRectToScene(item.geometry())
    return panel_widget.graphics.mapFromScene(rect.center())


def wheel(panel_widget, item, notches):
    viewport = panel_widget.graphics.viewport()
    point = view_point(panel_widget, item)
    hover(panel_widget, point)
    event = QWheelEvent(QPointF(point), QPointF(viewport.mapToGlobal(point)), QPoint(0, 0),
                        QPoint(0, NOTCH * notches), Qt.NoButton, Qt.NoModifier,
                        Qt.NoScrollPhase, False)
    QApplication.sendEvent(viewport, event)
    QApplication.processEvents()


def send(panel_widget, kind, point, buttons):
    """One mouse event on the plots' viewport, as Qt makes them from a hand's: the button
    that changed (press, release, double click), the buttons held (move)."""
    button = Qt.NoButton if kind == QMouseEvent.MouseMove else Qt.LeftButton
    QApplication.sendEvent(panel_widget.graphics.viewport(), QMouseEvent(
        kind, QPointF(point), button, buttons, Qt.NoModifier))
    QTest.qWait(MOVE_INTERVAL_MS)


def hover(panel_widget, point):
    """The pointer comes to `point` first, as a hand's would: pyqtgraph sends a click to
    the item the last hover found (GraphicsScene.sendClickEvent)."""
    send(panel_widget, QMouseEvent.MouseMove, point, Qt.NoButton)


def drag(panel_widget, item, dy):
    """A left-button drag from the item's centre, dy pixels down, in steps."""
    start = view_point(panel_widget, item)
    hover(panel_widget, start)
    send(panel_widget, QMouseEvent.MouseButtonPress, start, Qt.LeftButton)
    for step in range(1, 6):
        send(panel_widget, QMouseEvent.MouseMove, start + QPoint(0, dy * step // 5),
             Qt.LeftButton)
    send(panel_widget, QMouseEvent.MouseButtonRelease, start + QPoint(0, dy), Qt.NoButton)


def double_click(panel_widget, item):
    """The events of a double click, in Qt's order (QTest.mouseDClick's are not: pyqtgraph
    would see no release after the double click)."""
    point = view_point(panel_widget, item)
    hover(panel_widget, point)
    for kind, buttons in ((QMouseEvent.MouseButtonPress, Qt.LeftButton),
                          (QMouseEvent.MouseButtonRelease, Qt.NoButton),
                          (QMouseEvent.MouseButtonDblClick, Qt.LeftButton),
                          (QMouseEvent.MouseButtonRelease, Qt.NoButton)):
        send(panel_widget, kind, point, buttons)


def left_axis(joint_plot):
    return joint_plot.plot.getAxis("left")


def test_the_wheel_on_a_y_axis_zooms_that_plot_only_and_redraws_keep_it(panel):
    widget, samples, rows = panel
    elbow = widget.plots[2]
    others = y_ranges(widget, but=elbow)
    before, times_before = y_range(elbow), x_ranges(widget)
    wheel(widget, left_axis(elbow), 3)                 # away from the user: zoom in
    zoomed = y_range(elbow)
    assert zoomed[1] - zoomed[0] < 0.9 * (before[1] - before[0])
    assert y_ranges(widget, but=elbow) == others
    assert x_ranges(widget) == times_before and widget.follow   # time is left alone
    # New data and a redraw: the plot keeps the range the user gave it.
    samples.add([NOW + 0.01], tuple(samples.names), [[0.1] * len(samples.names)])
    widget.refresh(samples, rows)
    assert y_range(elbow) == pytest.approx(zoomed)


def test_a_drag_on_a_y_axis_pans_that_plot_only(panel):
    widget, _, _ = panel
    wrist = widget.plots[3]
    before = y_range(wrist)
    others = y_ranges(widget, but=wrist)
    drag(widget, left_axis(wrist), 40)                 # down: the values move down
    after = y_range(wrist)
    assert after[1] - after[0] == pytest.approx(before[1] - before[0])
    assert after[0] > before[0] + 0.05 * (before[1] - before[0])
    assert y_ranges(widget, but=wrist) == others
    assert widget.follow


def test_a_double_click_gives_the_y_axis_its_default_range_back(panel):
    widget, samples, rows = panel
    jaw = widget.plots[-1]
    default = y_range(jaw)
    wheel(widget, left_axis(jaw), -2)
    assert y_range(jaw) != pytest.approx(default)
    double_click(widget, left_axis(jaw))
    assert y_range(jaw) == pytest.approx(default)
    # Redraws follow the data again: a value beyond the limits widens the range.
    samples.add([NOW + 0.01], tuple(samples.names), [[0.2] * len(samples.names)])
    widget.refresh(samples, rows)
    widened = y_range(jaw)
    assert widened[1] > default[1]              # 0.2 m = 200 mm, beyond the jaw's 100 mm
    # A double click on the plot area does the same as on its axis.
    wheel(widget, left_axis(jaw), 2)
    assert y_range(jaw) != pytest.approx(widened)
    double_click(widget, jaw.plot.vb)
    assert y_range(jaw) == pytest.approx(widened)


def test_the_wheel_on_a_plot_area_zooms_time_for_all_plots_and_no_y(panel):
    widget, _, _ = panel
    ys = y_ranges(widget)
    span = x_ranges(widget)[0][1] - x_ranges(widget)[0][0]
    wheel(widget, widget.plots[1].plot.vb, 2)
    xs = x_ranges(widget)
    assert xs[0][1] - xs[0][0] < 0.95 * span
    assert all(x == xs[0] for x in xs)          # shared
    assert y_ranges(widget) == ys
    assert not widget.follow                                    # scrolled back in time


# -- a joint without position limits (continuous wrist rotate) -----------------------------

def limit_items(joint_plot):
    """The plot's items that draw limits: dashed lines and tinted bands."""
    return [item for item in joint_plot.plot.items
            if isinstance(item, (QGraphicsLineItem, QGraphicsRectItem))]


def test_a_joint_without_limits_is_plotted_over_one_turn_without_limit_lines(app):
    registry = continuous_registry()
    widget = plots.PlotPanel(registry)
    try:
        by_name = {p.name: p for p in widget.plots}
        rotate, yaw = by_name["wrist_rotate"], by_name["wrist_yaw"]
        assert limit_items(rotate) == [] and rotate.limits == ()
        assert len(limit_items(yaw)) == 4 and yaw.limits == pytest.approx((-100.0, 100.0))
        # one turn, -180..180 deg, with the margin every plot has
        assert y_range(rotate) == pytest.approx((-180.0 - 43.2, 180.0 + 43.2))
        samples = history.JointHistory(registry.names)
        times = NOW - 5.0 + np.arange(500) * 0.01
        values = np.zeros((times.size, len(registry.names)))
        values[:, registry.index("wrist_rotate")] = np.radians(400.0)   # turned on past
        samples.add(times, tuple(registry.names), values)
        rows = table_model.joint_rows(registry, {n: (NOW, 0.0) for n in registry.names},
                                      None, NOW)
        widget.refresh(samples, rows)
        low, high = y_range(rotate)
        assert low == pytest.approx(-223.2) and 400.0 < high < 430.0   # widened to show it
    finally:
        widget.close()
        widget.deleteLater()
        QApplication.sendPostedEvents(None, QEvent.DeferredDelete)
        del widget
        gc.collect()


def test_a_joint_not_measured_is_labelled_so_once(panel):
    """'wrist yaw  not measured  -94.7° commanded (dashed)', never 'not measured
    measured'; a measured value keeps its word."""
    widget, _, rows = panel
    plot = widget.plots[0]
    plot.commanded_text = "-94.7\u00b0"
    row = rows[0]
    texts = list(row.texts)
    texts[table_model.COLUMN["Value"]] = table_model.NOT_MEASURED_TEXT
    plot.set_label(row._replace(texts=tuple(texts)))
    assert "not measured" in plot.label_text
    assert " measured" not in plot.label_text.split("not measured", 1)[1]
    plot.set_label(row)
    assert " measured" in plot.label_text
