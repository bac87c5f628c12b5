"""The console's main window: the widgets arranged, the toolbar and keys, the updates.

Qt (python_qt_binding). Everything here runs in the GUI thread. ConsoleWindow.tick() (a
QTimer, 25 Hz by default) drains the RosBridge, feeds the history (and the commands'
history, the plots' dashed curve) and updates the link banner (its silent-parts badge,
from the bridge's liveness, and its clearance badge);
the plots, the clearance plot (under them, shown once raptor_clearance is heard) and the
joint table (with the preview's columns and its verdict line over it, shown while
raptor_preview has a preview) are redrawn at plot_rate (10 Hz by default). rviz renders
in the same thread:
every plot repaint is time the 3D view does not get (docs/performance.md). The widgets
are in their own modules (link_banner, rviz_panel, plots, joint_table, preview_panel,
camera_panel),
the colours in palette, the JSON it writes in self_report.

The layout never moves with what is shown (docs/console.md, "Layout"): the banner has a
fixed height and cuts its texts; the 3D view keeps at least RVIZ_SHARE of the window's
height (arrange_left, on every resize and when the preview's verdict comes or goes: the
table's rows get shorter first); no widget's minimum size depends on a text, so the
window is never made larger than the screen it was given.

The toolbar's "Acknowledge jumps" asks the bridge to call raptor/acknowledge (in the
bridge's worker thread: the GUI never waits); what came of it (console.acknowledge) is
shown in the help line at the bottom for a while, in amber if nothing was cleared.
"""
import math
import time

from python_qt_binding.QtCore import Qt, QTimer
from python_qt_binding.QtGui import QKeySequence
from python_qt_binding.QtWidgets import (
    QAction, QComboBox, QLabel, QMainWindow, QShortcut, QSizePolicy, QSplitter,
    QToolBar, QVBoxLayout, QWidget)

from raptor_viz.console import acknowledge as ack
from raptor_viz.console import history as history_module
from raptor_viz.console import preview_model
from raptor_viz.console import self_report as self_report_module
from raptor_viz.console import table_model
from raptor_viz.console.camera_panel import CameraPanel
from raptor_viz.console.clearance_plot import ClearancePlot
from raptor_viz.console.joint_table import JointTable
from raptor_viz.console.link_banner import LinkBanner, for_the_parts_badge
from raptor_viz.console.meters import PaintCounter, PartTimes, RateMeter
from raptor_viz.console.palette import DIM_TEXT, TEXT
from raptor_viz.console.plots import DEFAULT_SPAN_S, SPANS_S, PlotPanel
from raptor_viz.console.preview_panel import PreviewVerdict
from raptor_viz.console.rviz_panel import RvizPanel
from raptor_viz.link import severity

UPDATE_RATE_HZ = 25.0
#: Redraws per second of the plots and the table. At the default 30 s span one pixel
#: of a plot is ~45 ms; 10 Hz keeps the curves moving smoothly and leaves rviz the time.
PLOT_RATE_HZ = 10.0

#: The least share of the window's height the 3D view keeps, at any size and any text.
RVIZ_SHARE = 0.5

KEYS_HELP = ("L: follow live on/off   End: back to live   Home: whole history   "
             "+/-: time span   Ctrl+P: rviz panels   F11: full screen   Ctrl+Q: quit   "
             "plots: drag = scroll back, wheel = zoom time")


#: How often the self-report is written (ms): four times a second, so that a test can
#: tell when the console first showed something to within a quarter of a second (the
#: watchers' 2 s promise, docs/reliability.md).
SELF_REPORT_PERIOD_MS = 250


class ConsoleWindow(QMainWindow):

    def __init__(self, bridge, limits, rviz_config, clock, self_report=None, rviz=True,
                 update_rate=UPDATE_RATE_HZ, capacity=history_module.DEFAULT_CAPACITY,
                 image_topic="", plot_rate=PLOT_RATE_HZ, clearance_thresholds=None,
                 camera_source=None):
        """bridge: a RosBridge (or anything with drain()); limits: the joint registry
        (name -> model.joints.Joint: limits, unit, display name); clock: () -> now (s,
        the clock of the bridge's receive times); clearance_thresholds: the clearance
        plot's (raptor_viz.clearance.thresholds.Thresholds; default: clearance.yaml's)."""
        super(ConsoleWindow, self).__init__()
        self.setWindowTitle("Raptor console")
        self.bridge = bridge
        self.limits = limits
        self.clock = clock
        self.names = list(limits)
        self.history = history_module.JointHistory(self.names, capacity)
        # The master arm's commands, thinned by the bridge to COMMAND_RATE_HZ: as many
        # seconds as the joints' history (no more than its capacity).
        self.commands = history_module.JointHistory(
            self.names, min(capacity, history_module.COMMAND_CAPACITY))
        self.samples = {}            # name -> (older of stamp and arrival, SI value), last sample
        self.batch = None
        self.rows = []
        self.status = None
        self.silences = ()           # display.liveness.Silences of the last batch
        self.watched = ()            # the parts the bridge's liveness watches
        self.preview_status = preview_model.preview_status(None, limits, {})
        self.ticks = 0
        self.ticked_at = None        # clock() of the last tick: when the widgets were set
        self.tick_seconds = 0.0
        self.part_times = PartTimes()
        self.plot_period = 1.0 / plot_rate
        self.plots_due_at = -math.inf
        self.plot_refreshes = 0
        self.started = time.monotonic()
        self.self_report = self_report
        self.acknowledged = None     # the acknowledge outcome shown (or last shown)
        self.calling = False         # the button was pressed, no outcome yet
        self.help_text = KEYS_HELP

        central = QWidget()
        outer = QVBoxLayout(central)
        outer.setContentsMargins(6, 6, 6, 6)
        outer.setSpacing(6)
        self.banner = LinkBanner()
        outer.addWidget(self.banner)

        self.rviz = RvizPanel(rviz_config, enabled=rviz)
        self.rviz_chrome = 0       # px of the rviz panel that are its bars (arrange_left)
        self.table = JointTable(self.names)
        # The preview's verdict over the table, its values in the table beside the
        # measured ones: hidden until raptor_preview has a preview, so that until then
        # the table is the measured arm only.
        self.preview = PreviewVerdict()
        self.plots = PlotPanel(limits)
        self.clearance_plot = ClearancePlot(clearance_thresholds)
        self.camera_source = camera_source
        self.camera = CameraPanel(image_topic)
        self.paints = PaintCounter(self.plots.graphics.viewport())

        self.left = QSplitter(Qt.Vertical)
        self.left.addWidget(self.rviz)
        tables = QWidget()
        stacked = QVBoxLayout(tables)
        stacked.setContentsMargins(0, 0, 0, 0)
        stacked.setSpacing(2)
        stacked.addWidget(self.preview)
        stacked.addWidget(self.table, 1)
        self.left.addWidget(tables)
        self.left.setStretchFactor(0, 1)
        self.left.setStretchFactor(1, 0)
        self.left.setCollapsible(0, False)
        self.left.setCollapsible(1, False)
        self.right = QSplitter(Qt.Vertical)
        # The clearance under the joint plots, on their time window: one column, so
        # that the camera stays the splitter's second part.
        plots_column = QWidget()
        column = QVBoxLayout(plots_column)
        column.setContentsMargins(0, 0, 0, 0)
        column.setSpacing(2)
        column.addWidget(self.plots, 1)
        column.addWidget(self.clearance_plot)
        self.right.addWidget(plots_column)
        self.right.addWidget(self.camera)
        self.right.setStretchFactor(0, 1)
        self.right.setStretchFactor(1, 0)
        # Never collapsed: the plots keep their minimum height (PlotPanel), the camera
        # takes what is left.
        self.right.setCollapsible(0, False)
        self.right.setCollapsible(1, False)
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
            self.report_timer.start(SELF_REPORT_PERIOD_MS)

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
        self.acknowledge_action = QAction("Acknowledge jumps", self)
        self.acknowledge_action.setToolTip(
            "Clear the jump flags raptor_serial_node holds until acknowledged (service %s)"
            % ack.SERVICE)
        self.acknowledge_action.triggered.connect(self.acknowledge)
        self.acknowledge_action.setEnabled(hasattr(self.bridge, "acknowledge"))
        bar.addAction(self.acknowledge_action)
        bar.addSeparator()
        full = QAction("Full screen", self)
        full.setShortcut(QKeySequence(Qt.Key_F11))
        full.triggered.connect(lambda: self.showNormal() if self.isFullScreen()
                               else self.showFullScreen())
        bar.addAction(full)
        close = QAction("Quit", self)
        close.setShortcut(QKeySequence("Ctrl+Q"))
        close.triggered.connect(self.close)
        self.addAction(close)

    def acknowledge(self):
        """The button: the bridge calls the service in its own thread."""
        self.calling = True
        self.bridge.acknowledge()
        self.show_help("Acknowledge jumps: calling %s ..." % ack.SERVICE, TEXT)

    def show_help(self, text, colour=DIM_TEXT):
        if text != self.help_text:
            self.help_text = text
            self.help.setText(text)
            self.help.setStyleSheet("color: %s;" % colour)

    def update_help(self, outcome, now):
        """The help line: the acknowledge outcome while it is recent, else the keys."""
        if outcome is not None and outcome is not self.acknowledged:
            self.acknowledged, self.calling = outcome, False
        if self.calling:
            return
        if ack.still_shown(self.acknowledged, now):
            self.show_help(ack.describe(self.acknowledged),
                           severity.TEXT_HEX[severity.WARN] if ack.is_alarm(self.acknowledged)
                           else TEXT)
        else:
            self.show_help(KEYS_HELP)

    def _step_span(self, step):
        index = min(max(self.span_box.currentIndex() + step, 0), len(SPANS_S) - 1)
        self.span_box.setCurrentIndex(index)

    def _follow_changed(self, follow):
        if self.follow_action.isChecked() != follow:
            self.follow_action.setChecked(follow)

    def arrange(self):
        """Splitter sizes for the current window size (call once it is shown)."""
        self.arrange_left()
        self.main.setSizes([int(self.main.width() * 0.55), int(self.main.width() * 0.45)])

    def arrange_left(self):
        """The table's height: all its rows, and the preview's verdict line when shown,
        in what the 3D view leaves of the left column: it keeps RVIZ_SHARE of the
        window's height, and the table's rows get shorter (JointTable.fit_rows)."""
        verdict = self.preview.sizeHint().height() + 2 if self.preview.isVisibleTo(self) else 0
        # RVIZ_SHARE is of the 3D view itself: rviz's tool and status bars come on top
        self.rviz_chrome = self.rviz_chrome_height()
        rviz_least = int(math.ceil(RVIZ_SHARE * self.height())) + self.rviz_chrome
        room = self.left.height() - self.left.handleWidth() - rviz_least - verdict
        table_height = min(self.table.fit_rows(room), max(room, 0)) + verdict
        self.left.setSizes([max(self.left.height() - table_height, 100), table_height])

    def rviz_chrome_height(self):
        """How much of the rviz panel's height is not the 3D view (its bars), px."""
        return max(self.rviz.height() - self.rviz.render_widget().height(), 0)

    def resizeEvent(self, event):
        super(ConsoleWindow, self).resizeEvent(event)
        # The splitters keep the table's height on a resize: its rule, for the new size.
        self.arrange_left()

    # -- updates ----------------------------------------------------------------------

    def tick(self):
        started = time.monotonic()
        part = self.part_times.part
        if self.rviz_chrome_height() != self.rviz_chrome:
            self.arrange_left()   # rviz laid out its bars after the window was arranged
        with part("messages"):
            batch = self.take_batch()
        now = self.clock()
        with part("table and banner"):
            self.rows = table_model.joint_rows(self.limits, self.samples, batch.health, now)
            self.status = table_model.link_status(batch.health, now, batch.joint_rate)
            self.banner.set_status(self.status)
            self.banner.set_recording(getattr(batch, "recording", None), now)
            # The parts silent on /diagnostics (the bridge's liveness, on its own clock).
            self.silences = tuple(getattr(batch, "silences", ()))
            self.watched = tuple(getattr(batch, "watched", ()))
            clearance = getattr(batch, "clearance", None)
            self.banner.set_silences(for_the_parts_badge(self.silences, clearance), now)
            self.banner.set_clearance(clearance, now, batch.health,
                                      self.silences, self.watched)
            self.update_help(getattr(batch, "acknowledged", None), now)
        with part("clearance plot"):
            self.clearance_plot.add(getattr(batch, "clearances", ()))
            self.clearance_plot.health = batch.health
            self.clearance_plot.silences = self.silences
            self.clearance_plot.watched = self.watched
        # Due on a fixed schedule, so that 25 updates/s give the 10 redraws/s asked for
        # (2 or 3 updates apart), not one every third update.
        if started >= self.plots_due_at:
            self.plots_due_at = max(self.plots_due_at + self.plot_period, started)
            self.plot_refreshes += 1
            with part("table and banner"):
                self.table.set_rows(self.rows)
            with part("preview"):
                self.preview_status = preview_model.preview_status(
                    getattr(batch, "preview", None), self.limits, self.samples)
                was_shown = self.preview.isVisibleTo(self)
                self.table.set_preview(self.preview_status)
                self.preview.set_status(self.preview_status)
                if self.preview.isVisibleTo(self) != was_shown:
                    self.arrange_left()
            with part("joint plots"):
                self.plots.refresh(self.history, self.rows, self.commands)
            with part("clearance plot"):
                self.clearance_plot.refresh(
                    self.plots.x_range(), self.plots.origin,
                    max(int(self.plots.plots[0].plot.vb.width()), 100), now)
        with part("camera"):
            # camera_bridge.CameraBridge: the picture with its stamp and the arm drawn
            # over it; without one, the ros_bridge's plain picture, aged from its arrival.
            frame = (self.camera_source.drain() if self.camera_source is not None
                     else batch.camera)
            if self.camera.set_frame(frame, now):
                sizes = self.right.sizes()
                total = sum(sizes)
                self.right.setSizes([int(total * 0.68), total - int(total * 0.68)])
        self.ticks += 1
        self.ticked_at = now
        elapsed = time.monotonic()
        self.tick_seconds += elapsed - started
        self.paint_rate.update(self.paints.count, elapsed)
        self.tick_rate.update(self.ticks, elapsed)
        self.plot_refresh_rate.update(self.plot_refreshes, elapsed)
        if self.ticks % 10 == 0:
            self.banner.display_rate.setText(
                "plots %.0f Hz\n%s" % (self.paint_rate.rate(),
                                         "live" if self.plots.follow else "scrolled back"))

    def take_batch(self):
        """The bridge's messages since the last update, into the history and the newest
        value of each joint; returns the batch."""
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
                    if name in self.limits:   # unknown names would pile up unread
                        self.samples[name] = (taken, value)
        commands = getattr(batch, "commands", ())
        if commands:
            self.commands.add([s.stamp for s in commands], [s.names for s in commands],
                              [s.positions for s in commands])
        return batch

    # -- the self-report --------------------------------------------------------------

    def report(self):
        """What the console shows, as plain data (for tests and for monitoring)."""
        return self_report_module.report(self)

    def write_self_report(self):
        if not self.self_report:
            return
        self_report_module.write(self.self_report, self.report())

    def closeEvent(self, event):
        self.timer.stop()
        self.report_timer.stop()
        super(ConsoleWindow, self).closeEvent(event)
