"""The clearance plot: raptor_clearance's minimum distance over time, with its thresholds.

Qt (python_qt_binding) and pyqtgraph, in the style of the joint plots (console/plots.py):
the decimated history (history.RingBuffer.view) of Clearance.min_distance in the
measured curve's blue, the thresholds of config/raptor/clearance.yaml
(raptor_viz.clearance.thresholds) as horizontal lines in the severity table's colours:
the warning distance to the vehicle and the seabed (amber, dashed), the arm's own
warning distance (amber, dotted) and contact (red, solid). The label at its top left
says what the banner's clearance badge says (link_banner.clearance_text: the newest
figure and its pair, "CLEARANCE ?" once it is old, "CLEARANCE NOT CHECKED" while
raptor_clearance is silent), in that level's colour.

It has no time axis of its own: x is the joint plots' (PlotPanel.x_range() and its
origin), set on every refresh, so it always shows the same window as they do; the mouse
moves time on the joint plots. Its y range is fixed around the thresholds, where the
figure matters (a larger clearance leaves the top; the label says how large), and grows
down to show an overlap. A distance of +inf (no pair checked) is a gap in the curve.
Hidden until the first figure arrives: no raptor_clearance, no plot. Its label is
shortened to the plot's width as the joint plots' are (plots.fit_label: the thresholds'
legend goes first, then the pair is cut), its whole text in the plot's tooltip.
"""
import math
import os

import numpy as np
from python_qt_binding import QT_BINDING
from python_qt_binding.QtCore import Qt
from python_qt_binding.QtWidgets import QGraphicsLineItem, QVBoxLayout, QWidget

os.environ.setdefault("PYQTGRAPH_QT_LIB", "PyQt5" if QT_BINDING == "pyqt" else "PySide2")
import pyqtgraph as pg  # noqa: E402

from raptor_viz.clearance import thresholds as thresholds_module  # noqa: E402
from raptor_viz.console import history  # noqa: E402
from raptor_viz.console.link_banner import clearance_text  # noqa: E402
from raptor_viz.console.palette import BACKGROUND, CURVE, DIM_TEXT, TEXT  # noqa: E402
from raptor_viz.console.plots import (  # noqa: E402
    FAR, GAP_S, LABEL_OFFSET, LABEL_POINT_SIZE, fit_label, label_html, label_room, set_curve)
from raptor_viz.link import severity  # noqa: E402

#: The y range, in warning distances: from half of one below contact (an overlap that
#: deep or deeper widens it) to five above, so that the warning line sits in the plot's
#: lower fifth and the approach to it is seen well before it is crossed.
BELOW_WARN = 0.5
ABOVE_WARN = 5.0
HEIGHT_PX = 140


class ClearancePlot(QWidget):
    """Clearance.min_distance over the joint plots' time window, with the thresholds."""

    def __init__(self, thresholds=None, rate_hz=None, parent=None):
        """thresholds: a clearance.thresholds.Thresholds (default: the package's
        clearance.yaml). The history holds history.HISTORY_SECONDS of figures at its
        rate_hz, as long as the joints' history."""
        super(ClearancePlot, self).__init__(parent)
        self.thresholds = thresholds if thresholds is not None else thresholds_module.load()
        capacity = int(history.HISTORY_SECONDS * (rate_hz or self.thresholds.rate_hz))
        self.buffer = history.RingBuffer(capacity)
        self.latest = None            # the newest ClearanceSample
        self.health = None            # the newest HealthReport: why a figure is old
        self.silences = ()            # the liveness's (Batch.silences): raptor_clearance silent?
        self.watched = ()             # the parts the liveness watches (Batch.watched)
        pg.setConfigOptions(antialias=False, foreground=DIM_TEXT, background=BACKGROUND)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        self.graphics = pg.GraphicsLayoutWidget()
        self.graphics.ci.setContentsMargins(2, 2, 6, 2)
        layout.addWidget(self.graphics)
        self.setFixedHeight(HEIGHT_PX)
        self.plot = self.graphics.addPlot(row=0, col=0)
        self.plot.setMouseEnabled(x=False, y=False)
        self.plot.hideButtons()
        self.plot.hideAxis("bottom")
        self.plot.showGrid(x=False, y=True, alpha=0.15)
        self.plot.getAxis("left").setWidth(54)      # as the joint plots: x lines up
        self.plot.setLabel("left", "m")
        self.plot.vb.disableAutoRange()
        self.lines = {}
        warn_colour, error_colour = severity.TEXT_HEX[severity.WARN], severity.TEXT_HEX[
            severity.ERROR]
        for key, colour, style in (("warn_distance_m", warn_colour, Qt.DashLine),
                                   ("self_warn_distance_m", warn_colour, Qt.DotLine),
                                   ("contact_distance_m", error_colour, Qt.SolidLine)):
            level = getattr(self.thresholds, key)
            line = QGraphicsLineItem(-FAR, level, FAR, level)
            line.setPen(pg.mkPen(colour, width=1, style=style))     # cosmetic
            self.plot.addItem(line, ignoreBounds=True)
            self.lines[key] = line
        # 1 px, as the joints' curves (console/plots.py: a wider pen is stroked, slowly)
        self.curve = pg.PlotCurveItem(pen=pg.mkPen(CURVE, width=1), connect="finite")
        self.plot.addItem(self.curve)
        self.label = pg.LabelItem("", justify="left")
        self.label.setParentItem(self.plot.vb)
        self.label.anchor(itemPos=(0, 0), parentPos=(0, 0), offset=(LABEL_OFFSET, 0))
        self.label_text = None        # the label's rich text, as shown
        self.label_key = None         # what it was made from: its variants and room
        warn = self.thresholds.warn_distance_m
        self.base_range = (self.thresholds.contact_distance_m - BELOW_WARN * warn,
                           ABOVE_WARN * warn)
        self.y_range = None
        self.key = None
        self.points = 0
        self.hide()

    def add(self, samples):
        """ClearanceSamples (console.ros_bridge) since the last call; the first shows
        the plot."""
        if not samples:
            return
        distances = [s.min_distance if math.isfinite(s.min_distance) else float("nan")
                     for s in samples]
        self.buffer.extend([s.stamp for s in samples], distances)
        self.latest = samples[-1]
        if self.isHidden():
            self.show()

    def refresh(self, x_range, origin, bins, now):
        """Redraws over the joint plots' window: x_range (their plotted x, s) and origin
        (plotted x = stamp - origin); now: the console's clock (the label's age). Returns
        whether the curve was drawn anew."""
        if self.latest is None or origin is None:
            return False
        self.set_label(now)
        self.plot.setXRange(x_range[0], x_range[1], padding=0)
        t0, t1 = x_range[0] + origin, x_range[1] + origin
        key = (t0, t1, bins, origin, self.buffer.total, self.buffer.restarts)
        if key == self.key:
            return False
        self.key = key
        times, values = self.buffer.view(t0, t1, bins, gap=GAP_S)
        set_curve(self.curve, times - origin, values)
        self.points = int(times.size)
        low, high = self.base_range
        finite = values[np.isfinite(values)]
        if finite.size and float(finite.min()) < low:
            low = float(finite.min()) - 0.1 * (high - low)
        if (low, high) != self.y_range:
            self.y_range = (low, high)
            self.plot.setYRange(low, high, padding=0)
        self.plot.vb.prepareForPaint()
        return True

    def set_label(self, now):
        """What the banner's badge says, in its level's colour, and the thresholds'
        legend; shortened to the plot's width (plots.fit_label)."""
        title, detail, level = clearance_text(self.latest, now, self.health, self.silences,
                                              self.watched)
        t = self.thresholds
        colour = severity.TEXT_HEX.get(level, TEXT)
        said = [(colour, title, True, LABEL_POINT_SIZE),
                (colour, "&nbsp;&nbsp;" + detail, False, LABEL_POINT_SIZE)]
        legend = (DIM_TEXT, "&nbsp;&nbsp;&nbsp;warn %g m (- -), self %g m (...), contact %g m"
                  % (t.warn_distance_m, t.self_warn_distance_m, t.contact_distance_m),
                  False, LABEL_POINT_SIZE - 1)
        variants = [said + [legend], said]
        key = (tuple(map(tuple, variants)), label_room(self.plot))
        if key == self.label_key:
            return
        self.label_key = key
        self.label_text = label_html(fit_label(variants, key[1]))
        self.label.setText(self.label_text)
        self.setToolTip("%s  %s" % (title, detail))
