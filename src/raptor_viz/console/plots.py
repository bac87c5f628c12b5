"""The joint plots: one pyqtgraph plot per joint, stacked, with its limits; the time axis.

Qt (python_qt_binding) and pyqtgraph, the console's only user of pyqtgraph. PlotPanel
follows the live data or stays where the user scrolled to; each JointPlot draws its
joint's decimated history (history.RingBuffer.view) between tinted limit bands, under
the joint's display name from the registry (model.joints).

With commands from the master arm (raptor/command, a history of their own), each plot
also draws the commanded value as a thinner dashed curve in a muted colour
(palette.COMMAND_CURVE), under the measured one; its label then names both:
"<joint>  <value> measured  <value> commanded (dashed)", the second part in the
commanded curve's colour. Without commands nothing of that is drawn and the label is the
joint's name and value only.

The axes are modified individually (thesis 5.2.5): the mouse on a plot's area moves time,
which all the plots share (drag: scroll, wheel or right drag: zoom; the view then stops
following the live data); on a plot's y axis, the numbers at its left, it moves that
plot's y only (wheel or right drag: zoom, drag: pan), which then keeps the range it was
given. A double click on a plot (area or y axis) gives its y axis back its default
range: the joint's limits with a margin, widened to show any value beyond them. A joint
without position limits (a continuous wrist rotate) has no limit lines or bands; its
default range is one turn (its motion range, model.joints) with that margin.

The labels never run into each other: each plot is at least MIN_PLOT_HEIGHT px high (the
panel's minimum height holds them all), enough for its name label and its rotated unit;
a label wider than its plot is shortened (fit_label: the longest of its variants that
fits, the last cut with an ellipsis), its whole text in the plot's tooltip.
"""
import math
import os
import time

import numpy as np
from python_qt_binding import QT_BINDING
from python_qt_binding.QtCore import Qt, Signal
from python_qt_binding.QtGui import QFont, QFontMetrics
from python_qt_binding.QtWidgets import (
    QGraphicsLineItem, QGraphicsRectItem, QVBoxLayout, QWidget)

# pyqtgraph must use the binding python_qt_binding chose (rviz's), not PyQt6 if present.
os.environ.setdefault("PYQTGRAPH_QT_LIB", "PyQt5" if QT_BINDING == "pyqt" else "PySide2")
import pyqtgraph as pg  # noqa: E402

from raptor_viz.console import table_model  # noqa: E402
from raptor_viz.console.palette import (  # noqa: E402
    BACKGROUND, COMMAND_CURVE, CURVE, DIM_TEXT, LIMIT_LINE, OUTSIDE_BRUSH, TEXT)
from raptor_viz.link import severity  # noqa: E402
from raptor_viz.model import joints  # noqa: E402

#: Time spans of the plots' live view, s (the "window" box; + and - step through them).
SPANS_S = (10.0, 30.0, 60.0, 120.0, 300.0, 600.0)
DEFAULT_SPAN_S = 30.0
#: A pause in the data longer than this (s) breaks the plotted line.
GAP_S = 0.5
#: A command this much (s) older than the newest measured sample is not shown as the
#: commanded value in the label, which says NONE_TEXT (its curve simply ends).
COMMAND_FRESH_S = 0.5
#: The commanded curve's dash: pattern in pen widths (dash, space).
COMMAND_DASH = (4, 3)
#: Extent of the limit lines and bands (plot units: s in x, the joint's unit in y).
FAR = 1e7
#: The least height of one joint's plot (px, without the time axis): its name label
#: (one 9 pt line) over its rotated unit, which must not reach the next plot's.
MIN_PLOT_HEIGHT = 40
#: The time axis under the last plot (px).
TIME_AXIS_HEIGHT = 26
#: The labels' offset from the plot's top left (px).
LABEL_OFFSET = 6
LABEL_POINT_SIZE = 9


def set_curve(curve, times, values):
    """A curve's data, broken at NaNs; none at all when no two neighbouring values are
    finite (a joint that is not a number, a single clearance figure): pyqtgraph's
    segment drawing then has no line and fails on every paint."""
    finite = np.isfinite(values)
    if not (finite[:-1] & finite[1:]).any():
        times, values = times[:0], values[:0]
    curve.setData(times, values, connect="finite")


def label_html(parts):
    """A plot label's rich text: parts of (colour, text, bold, point size)."""
    return "".join("<span style='color:%s; font-size:%dpt'>%s</span>"
                   % (colour, size, "<b>%s</b>" % text if bold else text)
                   for colour, text, bold, size in parts)


def plain_width(parts):
    """How wide the parts' text is drawn (px), for fit_label."""
    width = 0
    for colour, text, bold, size in parts:
        font = QFont()
        font.setPointSize(size)
        font.setBold(bold)
        width += QFontMetrics(font).horizontalAdvance(text.replace("&nbsp;", " "))
    return width


def fit_label(variants, width):
    """The first of variants (each a list of parts, the longest first) whose text fits
    width px; the last cut with an ellipsis in its last part when even it does not."""
    for parts in variants:
        if plain_width(parts) <= width:
            return parts
    parts = list(variants[-1])
    colour, text, bold, size = parts[-1]
    font = QFont()
    font.setPointSize(size)
    font.setBold(bold)
    room = max(width - plain_width(parts[:-1]), 0)
    parts[-1] = (colour, QFontMetrics(font).elidedText(text, Qt.ElideRight, room), bold, size)
    return parts


def label_room(plot):
    """The width a label has in its plot: the view box's, but for the label's offset."""
    return int(plot.vb.width()) - 2 * LABEL_OFFSET


class TimeAxis(pg.AxisItem):
    """x axis: time of day when the stamps are wall-clock times, else seconds."""

    def __init__(self, panel):
        super(TimeAxis, self).__init__("bottom")
        self.panel = panel

    def tickStrings(self, values, scale, spacing):
        origin = self.panel.origin or 0.0
        if origin < 1e8:   # a simulated or replayed clock: plain seconds
            return ["%g" % (origin + v) for v in values]
        digits = 0 if spacing >= 1.0 else 1 if spacing >= 0.1 else 2
        strings = []
        for value in values:
            stamp = round(origin + value, digits)
            whole = math.floor(stamp)
            text = time.strftime("%H:%M:%S", time.localtime(whole))
            if digits:
                text += ".%0*d" % (digits, int(round((stamp - whole) * 10 ** digits)))
            strings.append(text)
        return strings


class JointViewBox(pg.ViewBox):
    """A plot's view. The plot area's mouse events act on x only (time, shared through
    the plots' x link); those of the y axis, which pyqtgraph's AxisItem hands on with
    axis=1, on this plot's y only. Callbacks: x_moved(), y_moved() after the mouse moved
    that axis, y_reset() on a double click."""

    def __init__(self):
        super(JointViewBox, self).__init__()
        self.x_moved = self.y_moved = self.y_reset = lambda: None

    def _moved(self, axis):
        (self.y_moved if axis == 1 else self.x_moved)()

    def wheelEvent(self, event, axis=None):
        axis = 0 if axis is None else axis
        super(JointViewBox, self).wheelEvent(event, axis=axis)
        self._moved(axis)

    def mouseDragEvent(self, event, axis=None):
        axis = 0 if axis is None else axis
        super(JointViewBox, self).mouseDragEvent(event, axis=axis)
        self._moved(axis)

    def mouseClickEvent(self, event):
        if event.double() and event.button() == Qt.LeftButton:
            event.accept()
            self.y_reset()
            return
        super(JointViewBox, self).mouseClickEvent(event)


class JointPlot(object):
    """One joint's plot: the decimated curve, its limits as lines and tinted bands."""

    def __init__(self, plot, name, joint):
        """joint: the registry's entry (model.joints.Joint): limits and display name."""
        self.plot = plot
        self.name = name
        self.display_name = joint.display_name
        # A joint without position limits (a continuous wrist rotate): no limit lines or
        # bands, and the y range of one turn, its motion range (model.joints).
        self.has_limits = table_model.has_position_limits(joint)
        lower, upper = (table_model.to_display(name, end)
                        for end in joints.motion_range(joint.lower, joint.upper))
        self.limits = (lower, upper) if self.has_limits else ()   # none to draw
        span = upper - lower
        self.base_range = (lower - 0.12 * span, upper + 0.12 * span)
        self.limit_items = []
        if self.has_limits:
            self._add_limit_items(plot, lower, upper)
        # The command first: drawn under the measured curve, it shows where the two part.
        command_pen = pg.mkPen(COMMAND_CURVE, width=1, style=Qt.CustomDashLine)
        command_pen.setDashPattern(list(COMMAND_DASH))
        self.command_curve = pg.PlotCurveItem(pen=command_pen, connect="finite")
        plot.addItem(self.command_curve, ignoreBounds=True)     # the y range is set here
        # 1 px: Qt draws a width-1 pen on its fast path and strokes any wider one, 6 times
        # the paint (seven plots: 2.4 against 16.4 ms a repaint, 10 repaints a second)
        self.curve = pg.PlotCurveItem(pen=pg.mkPen(CURVE, width=1), connect="finite")
        plot.addItem(self.curve)
        self.label = pg.LabelItem("", justify="left")
        self.label.setParentItem(plot.vb)
        self.label.anchor(itemPos=(0, 0), parentPos=(0, 0), offset=(LABEL_OFFSET, 0))
        self.points = 0
        self.drawn = None              # (first, last) time drawn
        self.command_points = 0
        self.commanded_text = None     # the label's commanded value, None: no commands
        self.key = None
        self.y_range = None
        self.label_text = None         # the label's rich text, as shown
        self.label_key = None          # what it was made from: its variants and room
        self.default_y_range = self.base_range   # the last range computed from the data
        self.user_y = False        # the user zoomed or panned y: redraws keep their range
        plot.vb.y_moved = self.user_moved_y
        plot.vb.y_reset = self.reset_y
        self.set_y_range(self.base_range)

    def _add_limit_items(self, plot, lower, upper):
        """The limit lines and the tinted bands beyond them. Plain Qt items of a fixed,
        very wide extent rather than pyqtgraph's InfiniteLine and LinearRegionItem, which
        recompute their bounds on every view change (a few ms a redraw, taken from
        rviz). x is stamp - origin in seconds: FAR covers any history; the bands reach
        FAR beyond the limit in y."""
        for y0, y1 in ((upper, upper + FAR), (lower - FAR, lower)):
            band = QGraphicsRectItem(-FAR, y0, 2 * FAR, y1 - y0)
            band.setPen(pg.mkPen(None))
            band.setBrush(pg.mkBrush(*OUTSIDE_BRUSH))
            band.setZValue(-20)
            plot.addItem(band, ignoreBounds=True)
            self.limit_items.append(band)
        for level in (lower, upper):
            line = QGraphicsLineItem(-FAR, level, FAR, level)
            line.setPen(pg.mkPen(LIMIT_LINE, width=1, style=Qt.DashLine))   # cosmetic
            plot.addItem(line, ignoreBounds=True)
            self.limit_items.append(line)

    def set_y_range(self, y_range):
        if y_range != self.y_range:
            self.y_range = y_range
            self.plot.setYRange(y_range[0], y_range[1], padding=0)

    def user_moved_y(self):
        self.user_y = True
        self.y_range = tuple(self.plot.vb.viewRange()[1])

    def reset_y(self):
        """Back to the default y range, which redraws follow again."""
        self.user_y = False
        self.set_y_range(self.default_y_range)

    def redraw(self, buffer, t0, t1, bins, origin, commands=None):
        """buffer: the joint's measured history; commands: its commanded history (a
        RingBuffer) or None. Returns whether anything was drawn anew."""
        key = (t0, t1, bins, buffer.total, buffer.restarts, origin,
               None if commands is None else (commands.total, commands.restarts))
        if key == self.key:
            return False
        self.key = key
        times, values = buffer.view(t0, t1, bins, gap=GAP_S)
        shown = table_model.to_display(self.name, values)
        set_curve(self.curve, times - origin, shown)
        self.points = int(times.size)
        self.drawn = (float(times[0]), float(times[-1])) if times.size else None
        drawn = [shown]
        if commands is not None and len(commands):
            command_times, command_values = commands.view(t0, t1, bins, gap=GAP_S)
            commanded = table_model.to_display(self.name, command_values)
            set_curve(self.command_curve, command_times - origin, commanded)
            self.command_points = int(command_times.size)
            drawn.append(commanded)
        elif self.command_points:
            self.command_curve.setData([], [])
            self.command_points = 0
        self.commanded_text = self.commanded(buffer, commands)
        low, high = self.base_range
        margin = 0.05 * (high - low)
        for values in drawn:
            finite = values[np.isfinite(values)]
            if finite.size:
                data_low, data_high = float(finite.min()), float(finite.max())
                if data_low < self.base_range[0]:
                    low = min(low, data_low - margin)
                if data_high > self.base_range[1]:
                    high = max(high, data_high + margin)
        self.default_y_range = (low, high)
        if not self.user_y:
            self.set_y_range(self.default_y_range)
        return True

    def commanded(self, buffer, commands):
        """The label's commanded value: the newest command, NONE_TEXT if it is older than
        COMMAND_FRESH_S against the newest measured sample; None without commands."""
        if commands is None or not len(commands):
            return None
        stamp, value = commands.latest()
        measured = buffer.latest_time()
        if measured is not None and stamp < measured - COMMAND_FRESH_S:
            return table_model.NONE_TEXT
        return table_model.format_quantity(self.name, table_model.to_display(self.name, value))

    def set_label(self, row):
        """The name and value (and the commanded value) at the top left, in the row's
        colour, shortened to the plot's width (fit_label); the plot's tooltip has it
        whole."""
        colour = severity.TEXT_HEX.get(row.level, TEXT)
        value = row.texts[table_model.COLUMN["Value"]]
        gap = "&nbsp;&nbsp;"
        size = LABEL_POINT_SIZE
        if self.commanded_text is None:
            variants = [[(colour, self.display_name + gap, False, size),
                         (colour, value, True, size)]]
        else:
            named = [(colour, self.display_name + gap, False, size),
                     (colour, value, True, size)]
            # "not measured" is the whole of it: no "not measured measured"
            said = "" if value == table_model.NOT_MEASURED_TEXT else " measured"
            variants = [named + [(colour, said, False, size),
                                 (COMMAND_CURVE, gap + "&nbsp;%s commanded (dashed)"
                                  % self.commanded_text, False, size)],
                        named + [(COMMAND_CURVE, gap + "%s cmd" % self.commanded_text,
                                  False, size)],
                        named]
        key = (tuple(map(tuple, variants)), label_room(self.plot))
        if key == self.label_key:
            return
        self.label_key = key
        self.label_text = label_html(fit_label(variants, key[1]))
        self.label.setText(self.label_text)
        self.plot.setToolTip(" ".join(t.replace("&nbsp;", " ").strip()
                                      for c, t, b, z in variants[0]))


class PlotPanel(QWidget):
    """One plot per joint, stacked, time axes linked; follows live data or stays where
    the user scrolled to."""

    followChanged = Signal(bool)

    def __init__(self, limits, parent=None):
        super(PlotPanel, self).__init__(parent)
        pg.setConfigOptions(antialias=False, foreground=DIM_TEXT, background=BACKGROUND)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        self.graphics = pg.GraphicsLayoutWidget()
        self.graphics.ci.layout.setSpacing(2)
        self.graphics.ci.setContentsMargins(2, 2, 6, 2)
        layout.addWidget(self.graphics)
        # Every plot its least height, whatever the window: the labels stay apart.
        self.setMinimumHeight(len(limits) * MIN_PLOT_HEIGHT + TIME_AXIS_HEIGHT)
        self.origin = None             # plotted x = stamp - origin (s)
        self.restarts = 0              # history restarts seen (the origin follows them)
        self.follow = True
        self.span = DEFAULT_SPAN_S
        self.plots = []
        names = list(limits)
        for row, name in enumerate(names):
            last = row == len(names) - 1
            axis = {"bottom": TimeAxis(self)}
            plot = self.graphics.addPlot(row=row, col=0, axisItems=axis,
                                         viewBox=JointViewBox())
            # y too, for the y axis's own events: JointViewBox keeps the area's on x.
            plot.setMouseEnabled(x=True, y=True)
            plot.hideButtons()
            # Horizontal grid lines only, and the time axis under the last plot only:
            # each time axis is regenerated on every redraw while following live.
            plot.showGrid(x=False, y=True, alpha=0.15)
            plot.getAxis("left").setWidth(54)
            plot.setLabel("left", table_model.unit(name))
            if not last:
                plot.hideAxis("bottom")
            plot.vb.disableAutoRange()
            # Not sigRangeChangedManually, which a y zoom emits too: only time unfollows.
            plot.vb.x_moved = self._user_moved
            if self.plots:
                plot.setXLink(self.plots[0].plot)
            self.plots.append(JointPlot(plot, name, limits[name]))
        self.plots[0].plot.setXRange(-self.span, 0, padding=0)

    def _user_moved(self, *args):
        if self.follow:
            self.set_follow(False)

    def set_follow(self, follow):
        follow = bool(follow)
        if follow != self.follow:
            self.follow = follow
            self.followChanged.emit(follow)

    def set_span(self, span):
        self.span = float(span)
        if not self.follow:   # zoom about the view's centre
            x0, x1 = self.x_range()
            middle = 0.5 * (x0 + x1)
            self.plots[0].plot.setXRange(middle - 0.5 * self.span, middle + 0.5 * self.span,
                                         padding=0)

    def x_range(self):
        return tuple(self.plots[0].plot.vb.viewRange()[0])

    def show_all(self, history):
        first, last = history.earliest_time(), history.latest_time()
        if first is None or self.origin is None:
            return
        self.set_follow(False)
        self.plots[0].plot.setXRange(first - self.origin, last - self.origin, padding=0.01)

    def refresh(self, history, rows, commands=None):
        """Redraws from the history (and the commands' JointHistory, if any); returns how
        many plots changed."""
        latest = history.latest_time()
        if latest is None:
            return 0
        restarts = sum(b.restarts for b in history.buffers.values())
        if self.origin is None or restarts != self.restarts:
            self.restarts = restarts
            self.origin = history.earliest_time()
        if self.follow:
            end = latest - self.origin
            self.plots[0].plot.setXRange(end - self.span, end, padding=0)
        x0, x1 = self.x_range()
        bins = max(int(self.plots[0].plot.vb.width()), 100)
        changed = 0
        for joint_plot, row in zip(self.plots, rows):
            buffer = history.buffers[joint_plot.name]
            command_buffer = None if commands is None else commands.buffers[joint_plot.name]
            changed += joint_plot.redraw(buffer, x0 + self.origin, x1 + self.origin, bins,
                                         self.origin, command_buffer)
            joint_plot.set_label(row)
        # pyqtgraph applies a new view range to its items when the scene is about to be
        # painted, which asks for a second paint right after the first. Applied now,
        # one paint shows it all.
        for joint_plot in self.plots:
            joint_plot.plot.vb.prepareForPaint()
        return changed

    def plot_area(self):
        return self.graphics
