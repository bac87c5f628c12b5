"""The console's Qt widgets: link banner, embedded rviz, joint plots, joint table, camera.

Everything here runs in the GUI thread. ConsoleWindow.tick() (a QTimer, 25 Hz by
default) drains the RosBridge, feeds the history and updates the link banner; the plots
and the joint table are redrawn at plot_rate (10 Hz by default). rviz renders in the same
thread: every plot repaint is time the 3D view does not get (docs/performance.md).
"""
import json
import math
import os
import time

import numpy as np
from python_qt_binding import QT_BINDING
from python_qt_binding.QtCore import QEvent, QObject, QRect, Qt, QTimer, Signal
from python_qt_binding.QtGui import QColor, QFont, QImage, QKeySequence, QPalette, QPixmap
from python_qt_binding.QtWidgets import (
    QAbstractItemView, QAction, QComboBox, QDockWidget, QFrame, QGraphicsLineItem,
    QGraphicsRectItem, QHBoxLayout,
    QHeaderView, QLabel, QMainWindow, QShortcut, QSizePolicy, QSplitter, QTableWidget,
    QTableWidgetItem, QToolBar, QVBoxLayout, QWidget)

# pyqtgraph must use the binding python_qt_binding chose (rviz's), not PyQt6 if present.
os.environ.setdefault("PYQTGRAPH_QT_LIB", "PyQt5" if QT_BINDING == "pyqt" else "PySide2")
import pyqtgraph as pg  # noqa: E402

from raptor_viz.console import history as history_module  # noqa: E402
from raptor_viz.console import table_model  # noqa: E402
from raptor_viz.link import severity  # noqa: E402
from raptor_viz.link.health import FLAG_OUT_OF_LIMITS  # noqa: E402

UPDATE_RATE_HZ = 25.0
#: Redraws per second of the plots and the table. At the default 30 s span one pixel
#: of a plot is ~45 ms; 10 Hz keeps the curves moving smoothly and leaves rviz the time.
PLOT_RATE_HZ = 10.0
#: Time spans of the plots' live view, s (the "window" box; + and - step through them).
SPANS_S = (10.0, 30.0, 60.0, 120.0, 300.0, 600.0)
DEFAULT_SPAN_S = 30.0
#: A pause in the data longer than this (s) breaks the plotted line.
GAP_S = 0.5
#: Extent of the limit lines and bands (plot units: s in x, the joint's unit in y).
FAR = 1e7

BACKGROUND = "#161b21"
PANEL = "#1f262d"
TEXT = "#dde3e8"
DIM_TEXT = "#8b98a5"
CURVE = "#63b3ed"
LIMIT_LINE = (229, 62, 62, 200)
OUTSIDE_BRUSH = (197, 48, 48, 60)
BANNER_COLOURS = {table_model.LEVEL_OK: "#276749",
                  table_model.LEVEL_WARN: severity.HEX[severity.WARN],
                  table_model.LEVEL_ERROR: severity.HEX[severity.ERROR],
                  table_model.LEVEL_NO_DATA: "#4a5562"}

KEYS_HELP = ("L: follow live on/off   End: back to live   Home: whole history   "
             "+/-: time span   Ctrl+P: rviz panels   F11: full screen   Ctrl+Q: quit   "
             "plots: drag = scroll back, wheel = zoom time")


def dark_palette():
    palette = QPalette()
    colours = {QPalette.Window: PANEL, QPalette.WindowText: TEXT, QPalette.Base: BACKGROUND,
               QPalette.AlternateBase: "#252d35", QPalette.Text: TEXT, QPalette.Button: "#2b343d",
               QPalette.ButtonText: TEXT, QPalette.ToolTipBase: "#2b343d",
               QPalette.ToolTipText: TEXT, QPalette.Highlight: "#3182ce",
               QPalette.HighlightedText: "#ffffff", QPalette.BrightText: "#ffffff",
               QPalette.Link: CURVE}
    for role, colour in colours.items():
        palette.setColor(role, QColor(colour))
    for role in (QPalette.WindowText, QPalette.Text, QPalette.ButtonText):
        palette.setColor(QPalette.Disabled, role, QColor(DIM_TEXT))
    return palette


def geometry_of(widget):
    """[x, y, width, height] of a widget on the screen, or None if it is not shown."""
    if widget is None or not widget.isVisible():
        return None
    origin = widget.mapToGlobal(widget.rect().topLeft())
    return [origin.x(), origin.y(), widget.width(), widget.height()]


def finite_or_none(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


# -- the link banner ------------------------------------------------------------------

class LinkBanner(QFrame):
    """The serial link's state and frame rate, large, in the level's colour."""

    def __init__(self, parent=None):
        super(LinkBanner, self).__init__(parent)
        self.setObjectName("banner")
        layout = QHBoxLayout(self)
        layout.setContentsMargins(14, 6, 14, 6)
        layout.setSpacing(18)
        big = QFont()
        big.setPointSize(20)
        big.setBold(True)
        self.title = QLabel("NO HEALTH DATA")
        self.title.setFont(big)
        self.rate = QLabel("")
        self.rate.setFont(big)
        self.detail = QLabel("")
        self.detail.setWordWrap(True)
        self.detail.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Preferred)
        self.display_rate = QLabel("")
        self.display_rate.setAlignment(Qt.AlignRight | Qt.AlignVCenter)
        layout.addWidget(self.title)
        layout.addWidget(self.rate)
        layout.addWidget(self.detail, 1)
        layout.addWidget(self.display_rate)
        self.status = None
        self.set_status(table_model.LinkStatus("NO HEALTH DATA", "", "waiting for data",
                                               table_model.LEVEL_WARN))

    def set_status(self, status):
        if status == self.status:
            return
        if self.status is None or status.level != self.status.level:
            self.setStyleSheet("#banner { background: %s; border-radius: 4px; } "
                               "#banner QLabel { color: #ffffff; }"
                               % BANNER_COLOURS[status.level])
        self.status = status
        self.title.setText(status.title)
        self.rate.setText(status.rate_text)
        self.detail.setText(status.detail)


# -- rviz -----------------------------------------------------------------------------

class RvizPanel(QWidget):
    """rviz's VisualizationFrame with raptor.rviz: no splash, no menu bar, its docks
    (Displays, Views) hidden until asked for (Ctrl+P), its status bar (fps) kept."""

    def __init__(self, config_path, enabled=True, parent=None):
        super(RvizPanel, self).__init__(parent)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        self.frame = None
        self.error = None
        if enabled and not os.path.isfile(config_path):
            self.error = "rviz configuration not found: %s" % config_path
        elif enabled:
            try:
                self.frame = self._make_frame(config_path)
            except Exception as problem:  # no GL, no rviz: the rest still works
                self.error = "rviz could not start: %s" % problem
        else:
            self.error = "rviz disabled (--no-rviz)"
        if self.frame is not None:
            layout.addWidget(self.frame)
            self.show_panels(False)
        else:
            label = QLabel(self.error)
            label.setAlignment(Qt.AlignCenter)
            label.setStyleSheet("color: %s; background: %s;" % (DIM_TEXT, BACKGROUND))
            layout.addWidget(label)

    @staticmethod
    def _make_frame(config_path):
        import rviz
        bindings = rviz.bindings
        frame = bindings.VisualizationFrame()
        frame.setSplashPath("")
        frame.initialize()
        reader = bindings.YamlConfigReader()
        config = bindings.Config()
        reader.readFile(config, config_path)
        frame.load(config)
        frame.setMenuBar(None)
        frame.setHideButtonVisibility(False)
        frame.setWindowFlags(Qt.Widget)
        return frame

    def docks(self):
        return [] if self.frame is None else self.frame.findChildren(QDockWidget)

    def show_panels(self, visible):
        for dock in self.docks():
            dock.setVisible(visible)

    def panels_visible(self):
        return any(dock.isVisible() for dock in self.docks())

    def render_widget(self):
        """The 3D view itself (for the self-report's geometry)."""
        if self.frame is None:
            return self
        central = self.frame.centralWidget()
        return central if central is not None else self.frame


# -- plots ----------------------------------------------------------------------------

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


class JointPlot(object):
    """One joint's plot: the decimated curve, its limits as lines and tinted bands."""

    def __init__(self, plot, name, joint):
        """joint: the registry's entry (model.joints.Joint): limits and display name."""
        self.plot = plot
        self.name = name
        self.display_name = joint.display_name
        limit = joint
        lower = table_model.to_display(name, limit.lower)
        upper = table_model.to_display(name, limit.upper)
        self.limits = (lower, upper)
        span = upper - lower
        self.base_range = (lower - 0.12 * span, upper + 0.12 * span)
        # Plain Qt items of a fixed, very wide extent rather than pyqtgraph's InfiniteLine
        # and LinearRegionItem, which recompute their bounds on every view change (a
        # few ms a redraw, taken from rviz). x is stamp - origin in seconds: FAR covers
        # any history; the bands reach FAR beyond the limit in y.
        for y0, y1 in ((upper, upper + FAR), (lower - FAR, lower)):
            band = QGraphicsRectItem(-FAR, y0, 2 * FAR, y1 - y0)
            band.setPen(pg.mkPen(None))
            band.setBrush(pg.mkBrush(*OUTSIDE_BRUSH))
            band.setZValue(-20)
            plot.addItem(band, ignoreBounds=True)
        for level in (lower, upper):
            line = QGraphicsLineItem(-FAR, level, FAR, level)
            line.setPen(pg.mkPen(LIMIT_LINE, width=1, style=Qt.DashLine))   # cosmetic
            plot.addItem(line, ignoreBounds=True)
        self.curve = pg.PlotCurveItem(pen=pg.mkPen(CURVE, width=1.5), connect="finite")
        plot.addItem(self.curve)
        self.label = pg.LabelItem("", justify="left")
        self.label.setParentItem(plot.vb)
        self.label.anchor(itemPos=(0, 0), parentPos=(0, 0), offset=(6, 0))
        self.points = 0
        self.drawn = None              # (first, last) time drawn
        self.key = None
        self.y_range = None
        self.label_text = None
        self.set_y_range(self.base_range)

    def set_y_range(self, y_range):
        if y_range != self.y_range:
            self.y_range = y_range
            self.plot.setYRange(y_range[0], y_range[1], padding=0)

    def redraw(self, buffer, t0, t1, bins, origin):
        key = (t0, t1, bins, buffer.total, buffer.restarts, origin)
        if key == self.key:
            return False
        self.key = key
        times, values = buffer.view(t0, t1, bins, gap=GAP_S)
        shown = table_model.to_display(self.name, values)
        self.curve.setData(times - origin, shown, connect="finite")
        self.points = int(times.size)
        self.drawn = (float(times[0]), float(times[-1])) if times.size else None
        low, high = self.base_range
        finite = shown[np.isfinite(shown)]
        if finite.size:
            data_low, data_high = float(finite.min()), float(finite.max())
            margin = 0.05 * (high - low)
            if data_low < low:
                low = data_low - margin
            if data_high > high:
                high = data_high + margin
        self.set_y_range((low, high))
        return True

    def set_label(self, row):
        colour = severity.TEXT_HEX.get(row.level, TEXT)
        text = ("<span style='color:%s; font-size:9pt'>%s&nbsp;&nbsp;<b>%s</b></span>"
                % (colour, self.display_name, row.texts[1]))
        if text != self.label_text:
            self.label_text = text
            self.label.setText(text)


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
        self.origin = None             # plotted x = stamp - origin (s)
        self.restarts = 0              # history restarts seen (the origin follows them)
        self.follow = True
        self.span = DEFAULT_SPAN_S
        self.plots = []
        names = list(limits)
        for row, name in enumerate(names):
            last = row == len(names) - 1
            axis = {"bottom": TimeAxis(self)}
            plot = self.graphics.addPlot(row=row, col=0, axisItems=axis)
            plot.setMouseEnabled(x=True, y=False)
            plot.hideButtons()
            # Horizontal grid lines only, and the time axis under the last plot only:
            # each time axis is regenerated on every redraw while following live.
            plot.showGrid(x=False, y=True, alpha=0.15)
            plot.getAxis("left").setWidth(54)
            plot.setLabel("left", table_model.unit(name))
            if not last:
                plot.hideAxis("bottom")
            plot.vb.disableAutoRange()
            plot.vb.sigRangeChangedManually.connect(self._user_moved)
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

    def refresh(self, history, rows):
        """Redraws from the history; returns how many plots changed."""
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
            changed += joint_plot.redraw(buffer, x0 + self.origin, x1 + self.origin, bins,
                                         self.origin)
            joint_plot.set_label(row)
        # pyqtgraph applies a new view range to its items when the scene is about to be
        # painted, which asks for a second paint right after the first. Applied now,
        # one paint shows it all.
        for joint_plot in self.plots:
            joint_plot.plot.vb.prepareForPaint()
        return changed

    def plot_area(self):
        return self.graphics


# -- the joint table ------------------------------------------------------------------

class JointTable(QTableWidget):

    def __init__(self, names, parent=None):
        super(JointTable, self).__init__(len(names), len(table_model.COLUMNS), parent)
        self.setHorizontalHeaderLabels(["Joint", "Value", "Margin to limit", "Age",
                                        "Flags"])
        self.verticalHeader().setVisible(False)
        self.setEditTriggers(QAbstractItemView.NoEditTriggers)
        self.setSelectionMode(QAbstractItemView.NoSelection)
        self.setFocusPolicy(Qt.NoFocus)
        self.setShowGrid(False)
        self.setAlternatingRowColors(True)
        font = QFont()
        font.setPointSize(11)
        self.setFont(font)
        header = self.horizontalHeader()
        for column in range(len(table_model.COLUMNS) - 1):
            header.setSectionResizeMode(column, QHeaderView.ResizeToContents)
        header.setSectionResizeMode(len(table_model.COLUMNS) - 1, QHeaderView.Stretch)
        header.setHighlightSections(False)
        self.verticalHeader().setSectionResizeMode(QHeaderView.Fixed)
        self.verticalHeader().setDefaultSectionSize(26)
        self._shown = {}
        self._levels = {}
        for row, name in enumerate(names):
            for column in range(len(table_model.COLUMNS)):
                item = QTableWidgetItem(name if column == 0 else "")
                alignment = Qt.AlignVCenter | (Qt.AlignRight if column in (1, 2, 3)
                                               else Qt.AlignLeft)
                item.setTextAlignment(int(alignment))
                self.setItem(row, column, item)
        self.setSizePolicy(QSizePolicy.Expanding, QSizePolicy.Preferred)

    def table_height(self):
        return (self.horizontalHeader().height() + self.rowCount()
                * self.verticalHeader().defaultSectionSize() + 2 * self.frameWidth() + 2)

    def set_rows(self, rows):
        for index, row in enumerate(rows):
            for column, text in enumerate(row.texts):
                if self._shown.get((index, column)) != text:
                    self._shown[(index, column)] = text
                    self.item(index, column).setText(text)
            if self._levels.get(index) != row.level:
                self._levels[index] = row.level
                background, foreground = table_model.LEVEL_COLOURS[row.level]
                for column in range(self.columnCount()):
                    item = self.item(index, column)
                    item.setData(Qt.BackgroundRole,
                                 None if background is None else QColor(background))
                    item.setData(Qt.ForegroundRole,
                                 None if foreground is None else QColor(foreground))
                    font = item.font()
                    font.setBold(row.level == table_model.LEVEL_ERROR)
                    item.setFont(font)


# -- the camera -----------------------------------------------------------------------

class CameraPanel(QLabel):
    """The newest camera image, scaled to fit; a one-line note while there is none."""

    PLACEHOLDER_HEIGHT = 26

    def __init__(self, topic, parent=None):
        super(CameraPanel, self).__init__(parent)
        self.topic = topic
        self.setAlignment(Qt.AlignCenter)
        self.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Ignored)
        self.setMinimumSize(1, 1)
        self.setStyleSheet("background: %s; color: %s;" % (BACKGROUND, DIM_TEXT))
        self.image = None
        self.frame = None
        self.error = None
        self._placeholder("no camera image on %s" % topic if topic else "no camera topic")

    def _placeholder(self, text):
        self.image = None
        self.setPixmap(QPixmap())
        self.setText(text)
        self.setFixedHeight(self.PLACEHOLDER_HEIGHT)

    def has_image(self):
        return self.image is not None

    def set_frame(self, frame):
        """Returns True when the panel went from placeholder to image."""
        if frame is None or frame is self.frame:
            return False
        self.frame = frame
        if frame.pixels is None:
            self.error = frame.error
            self._placeholder("camera %s: %s" % (self.topic, frame.error))
            return False
        self.error = None
        pixels = frame.pixels
        height, width = pixels.shape[:2]
        if pixels.ndim == 2:
            image = QImage(pixels.tobytes(), width, height, width, QImage.Format_Grayscale8)
        else:
            image = QImage(pixels.tobytes(), width, height, 3 * width, QImage.Format_RGB888)
        was_placeholder = self.image is None
        self.image = image.copy()
        if was_placeholder:
            self.setText("")
            self.setMinimumHeight(120)
            self.setMaximumHeight(16777215)
        self._rescale()
        return was_placeholder

    def _rescale(self):
        if self.image is not None:
            self.setPixmap(QPixmap.fromImage(self.image).scaled(
                self.size(), Qt.KeepAspectRatio, Qt.SmoothTransformation))

    def resizeEvent(self, event):
        super(CameraPanel, self).resizeEvent(event)
        self._rescale()


# -- counting repaints ----------------------------------------------------------------

class PaintCounter(QObject):
    """Counts paint events of a widget (the plots' viewport): the console's frame rate."""

    def __init__(self, widget):
        super(PaintCounter, self).__init__(widget)
        self.count = 0
        widget.installEventFilter(self)

    def eventFilter(self, watched, event):
        if event.type() == QEvent.Paint:
            self.count += 1
        return False


class RateMeter(object):
    """Events per second over the last `window` seconds of a growing counter."""

    def __init__(self, window=3.0):
        self.window = window
        self.samples = []

    def update(self, count, now):
        self.samples.append((now, count))
        while len(self.samples) > 2 and self.samples[0][0] < now - self.window:
            self.samples.pop(0)

    def rate(self):
        if len(self.samples) < 2:
            return 0.0
        (t0, c0), (t1, c1) = self.samples[0], self.samples[-1]
        return (c1 - c0) / (t1 - t0) if t1 > t0 else 0.0


# -- the window -----------------------------------------------------------------------

class ConsoleWindow(QMainWindow):

    def __init__(self, bridge, limits, rviz_config, clock, self_report=None, rviz=True,
                 update_rate=UPDATE_RATE_HZ, capacity=history_module.DEFAULT_CAPACITY,
                 image_topic="", plot_rate=PLOT_RATE_HZ):
        """bridge: a RosBridge (or anything with drain()); limits: name -> JointLimit;
        clock: () -> now (s, the clock of the bridge's receive times)."""
        super(ConsoleWindow, self).__init__()
        self.setWindowTitle("Raptor console")
        self.bridge = bridge
        self.limits = limits
        self.clock = clock
        self.names = list(limits)
        self.history = history_module.JointHistory(self.names, capacity)
        self.samples = {}            # name -> (receive time, SI value) of the last sample
        self.batch = None
        self.rows = []
        self.status = None
        self.ticks = 0
        self.tick_seconds = 0.0
        self.plot_period = 1.0 / plot_rate
        self.plots_due_at = -math.inf
        self.plot_refreshes = 0
        self.started = time.monotonic()
        self.self_report = self_report

        central = QWidget()
        outer = QVBoxLayout(central)
        outer.setContentsMargins(6, 6, 6, 6)
        outer.setSpacing(6)
        self.banner = LinkBanner()
        outer.addWidget(self.banner)

        self.rviz = RvizPanel(rviz_config, enabled=rviz)
        self.table = JointTable(self.names)
        self.plots = PlotPanel(limits)
        self.camera = CameraPanel(image_topic)
        self.paints = PaintCounter(self.plots.graphics.viewport())

        self.left = QSplitter(Qt.Vertical)
        self.left.addWidget(self.rviz)
        self.left.addWidget(self.table)
        self.left.setStretchFactor(0, 1)
        self.left.setStretchFactor(1, 0)
        self.left.setCollapsible(0, False)
        self.right = QSplitter(Qt.Vertical)
        self.right.addWidget(self.plots)
        self.right.addWidget(self.camera)
        self.right.setStretchFactor(0, 1)
        self.right.setStretchFactor(1, 0)
        self.main = QSplitter(Qt.Horizontal)
        self.main.addWidget(self.left)
        self.main.addWidget(self.right)
        self.main.setStretchFactor(0, 11)
        self.main.setStretchFactor(1, 9)
        outer.addWidget(self.main, 1)
        self.help = QLabel(KEYS_HELP)
        self.help.setStyleSheet("color: %s;" % DIM_TEXT)
        self.help.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Preferred)
        outer.addWidget(self.help)
        self.setCentralWidget(central)
        self._make_toolbar()
        self.plots.followChanged.connect(self._follow_changed)

        self.paint_rate = RateMeter()
        self.tick_rate = RateMeter()
        self.plot_refresh_rate = RateMeter()
        self.timer = QTimer(self)
        self.timer.timeout.connect(self.tick)
        self.timer.start(int(round(1000.0 / update_rate)))
        self.report_timer = QTimer(self)
        self.report_timer.timeout.connect(self.write_self_report)
        if self_report:
            self.report_timer.start(1000)

    # -- layout -----------------------------------------------------------------------

    def _make_toolbar(self):
        bar = QToolBar("View")
        bar.setMovable(False)
        bar.setFloatable(False)
        self.addToolBar(Qt.TopToolBarArea, bar)
        self.follow_action = QAction("Follow live", self)
        self.follow_action.setCheckable(True)
        self.follow_action.setChecked(True)
        self.follow_action.setShortcut(QKeySequence("L"))
        self.follow_action.setToolTip("Follow live data (L); End: back to live")
        self.follow_action.toggled.connect(self.plots.set_follow)
        bar.addAction(self.follow_action)
        live = QAction("Live", self)
        live.setShortcut(QKeySequence(Qt.Key_End))
        live.triggered.connect(lambda: self.follow_action.setChecked(True))
        self.addAction(live)
        whole = QAction("Whole history", self)
        whole.setShortcut(QKeySequence(Qt.Key_Home))
        whole.setToolTip("Show all the history kept (Home)")
        whole.triggered.connect(lambda: self.plots.show_all(self.history))
        bar.addAction(whole)
        bar.addSeparator()
        bar.addWidget(QLabel(" Time span "))
        self.span_box = QComboBox()
        for span in SPANS_S:
            self.span_box.addItem("%d s" % span if span < 60 else "%d min" % (span // 60), span)
        self.span_box.setCurrentIndex(SPANS_S.index(DEFAULT_SPAN_S))
        self.span_box.currentIndexChanged.connect(
            lambda index: self.plots.set_span(SPANS_S[index]))
        self.span_box.setFocusPolicy(Qt.NoFocus)
        bar.addWidget(self.span_box)
        for keys, step in (("+", -1), ("=", -1), ("-", 1)):
            QShortcut(QKeySequence(keys), self, lambda step=step: self._step_span(step))
        bar.addSeparator()
        self.panels_action = QAction("rviz panels", self)
        self.panels_action.setCheckable(True)
        self.panels_action.setShortcut(QKeySequence("Ctrl+P"))
        self.panels_action.setToolTip("Show rviz's Displays and Views panels (Ctrl+P)")
        self.panels_action.toggled.connect(self.rviz.show_panels)
        self.panels_action.setEnabled(self.rviz.frame is not None)
        bar.addAction(self.panels_action)
        full = QAction("Full screen", self)
        full.setShortcut(QKeySequence(Qt.Key_F11))
        full.triggered.connect(lambda: self.showNormal() if self.isFullScreen()
                               else self.showFullScreen())
        bar.addAction(full)
        close = QAction("Quit", self)
        close.setShortcut(QKeySequence("Ctrl+Q"))
        close.triggered.connect(self.close)
        self.addAction(close)

    def _step_span(self, step):
        index = min(max(self.span_box.currentIndex() + step, 0), len(SPANS_S) - 1)
        self.span_box.setCurrentIndex(index)

    def _follow_changed(self, follow):
        if self.follow_action.isChecked() != follow:
            self.follow_action.setChecked(follow)

    def arrange(self):
        """Splitter sizes for the current window size (call once it is shown)."""
        table_height = self.table.table_height()
        self.left.setSizes([max(self.left.height() - table_height, 100), table_height])
        self.main.setSizes([int(self.main.width() * 0.55), int(self.main.width() * 0.45)])

    # -- updates ----------------------------------------------------------------------

    def tick(self):
        started = time.monotonic()
        batch = self.bridge.drain()
        self.batch = batch
        if batch.joints:
            self.history.add([s.stamp for s in batch.joints], [s.names for s in batch.joints],
                             [s.positions for s in batch.joints])
            for sample in batch.joints:
                # The older of stamp and arrival: a value that was late getting here is
                # shown as old as it is, never as fresh (a clock ahead of ours counts
                # from its arrival).
                taken = min(sample.received, sample.stamp)
                for name, value in zip(sample.names, sample.positions):
                    self.samples[name] = (taken, value)
        now = self.clock()
        self.rows = table_model.joint_rows(self.limits, self.samples, batch.health, now)
        self.status = table_model.link_status(batch.health, now, batch.joint_rate)
        self.banner.set_status(self.status)
        # Due on a fixed schedule, so that 25 updates/s give the 10 redraws/s asked for
        # (2 or 3 updates apart), not one every third update.
        if started >= self.plots_due_at:
            self.plots_due_at = max(self.plots_due_at + self.plot_period, started)
            self.plot_refreshes += 1
            self.table.set_rows(self.rows)
            self.plots.refresh(self.history, self.rows)
        if self.camera.set_frame(batch.camera):
            sizes = self.right.sizes()
            total = sum(sizes)
            self.right.setSizes([int(total * 0.68), total - int(total * 0.68)])
        self.ticks += 1
        elapsed = time.monotonic()
        self.tick_seconds += elapsed - started
        self.paint_rate.update(self.paints.count, elapsed)
        self.tick_rate.update(self.ticks, elapsed)
        self.plot_refresh_rate.update(self.plot_refreshes, elapsed)
        if self.ticks % 10 == 0:
            self.banner.display_rate.setText(
                "plots %.0f Hz\n%s" % (self.paint_rate.rate(),
                                         "live" if self.plots.follow else "scrolled back"))

    # -- the self-report --------------------------------------------------------------

    def report(self):
        """What the console shows, as plain data (for tests and for monitoring)."""
        rows = [{"name": r.name, "texts": list(r.texts), "level": table_model.level_name(r.level),
                 "value": finite_or_none(r.value), "unit": r.unit,
                 "margin": finite_or_none(r.margin), "age": finite_or_none(r.age),
                 "flags": r.flags, "flags_text": r.flags_text,
                 "out_of_limits": bool((r.flags or 0) & FLAG_OUT_OF_LIMITS)} for r in self.rows]
        plots = {p.name: {"samples": len(self.history.buffers[p.name]),
                          "total": self.history.buffers[p.name].total,
                          "span": self.history.buffers[p.name].span(),
                          "drawn_points": p.points, "drawn_span": p.drawn,
                          "y_range": list(p.y_range), "limits": list(p.limits)}
                 for p in self.plots.plots}
        camera = self.camera
        batch = self.batch
        return {
            "time": self.clock(),
            "uptime_s": time.monotonic() - self.started,
            "ticks": self.ticks,
            "tick_rate_hz": self.tick_rate.rate(),
            "mean_tick_ms": 1000.0 * self.tick_seconds / self.ticks if self.ticks else None,
            "plot_paints": self.paints.count,
            "plot_paint_rate_hz": self.paint_rate.rate(),
            "plot_refresh_rate_hz": self.plot_refresh_rate.rate(),
            "link": None if self.status is None else dict(self.status._asdict()),
            "health_messages": 0 if batch is None else batch.health_received,
            "joint_rate": None if batch is None else batch.joint_rate,
            "rows": rows,
            "plots": plots,
            "follow_live": self.plots.follow,
            "x_range": list(self.plots.x_range()),
            "origin": self.plots.origin,
            "history": {"capacity": self.history.buffers[self.names[0]].capacity,
                        "nbytes": self.history.nbytes},
            "camera": {"shown": camera.has_image(), "error": camera.error,
                       "width": None if camera.image is None else camera.image.width(),
                       "height": None if camera.image is None else camera.image.height()},
            "rviz": {"embedded": self.rviz.frame is not None, "error": self.rviz.error,
                     "panels_visible": self.rviz.panels_visible()},
            "geometry": {"window": geometry_of(self), "banner": geometry_of(self.banner),
                         "rviz": geometry_of(self.rviz.render_widget()),
                         "plots": geometry_of(self.plots.plot_area()),
                         "table": geometry_of(self.table), "camera": geometry_of(self.camera)},
        }

    def write_self_report(self):
        if not self.self_report:
            return
        temporary = self.self_report + ".tmp"
        with open(temporary, "w", encoding="utf-8") as stream:
            json.dump(self.report(), stream, indent=1, allow_nan=False, default=str)
        os.replace(temporary, self.self_report)

    def closeEvent(self, event):
        self.timer.stop()
        self.report_timer.stop()
        super(ConsoleWindow, self).closeEvent(event)


def apply_style(app):
    app.setStyle("Fusion")
    app.setPalette(dark_palette())
    app.setStyleSheet(
        "QToolBar { border: none; spacing: 6px; padding: 2px; } "
        "QTableWidget { gridline-color: #2b343d; border: 1px solid #2b343d; } "
        "QHeaderView::section { background: #2b343d; color: %s; padding: 3px 6px; "
        "border: none; } QSplitter::handle { background: %s; }" % (TEXT, PANEL))


def screen_geometry(app):
    screen = app.primaryScreen()
    return screen.availableGeometry() if screen is not None else QRect(0, 0, 1280, 800)
