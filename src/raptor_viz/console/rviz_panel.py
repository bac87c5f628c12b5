"""The embedded rviz: a VisualizationFrame with raptor.rviz, or a note why there is none.

Qt (python_qt_binding) and rviz's Python bindings; rviz is imported only when the panel
makes its frame, so that the rest of the console works without it (no GL, --no-rviz).
"""
import os

from python_qt_binding.QtCore import Qt
from python_qt_binding.QtWidgets import QDockWidget, QLabel, QVBoxLayout, QWidget

from raptor_viz.console.palette import BACKGROUND, DIM_TEXT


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
            # rviz's own tool bar and status bar (whose message can be any length) must
            # not set the console's minimum width: the window would outgrow the screen.
            self.frame.setMinimumSize(1, 1)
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
        # load() leaves its last step, "Creating views", in the status bar for good
        # (initialize(path) would end with "RViz is ready."): nothing is being created.
        if hasattr(frame, "setStatus"):
            frame.setStatus("")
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
