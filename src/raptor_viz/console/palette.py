"""The console's colours and Qt style: the dark palette, the style sheet, the screen.

Qt (python_qt_binding). The levels' colours come from the severity table
(link.severity, through table_model's LEVEL_*), as on /diagnostics and in the 3D view.
"""
from python_qt_binding.QtCore import QRect
from python_qt_binding.QtGui import QColor, QPalette

from raptor_viz.console import table_model
from raptor_viz.link import severity

BACKGROUND = "#161b21"
PANEL = "#1f262d"
TEXT = "#dde3e8"
DIM_TEXT = "#8b98a5"
CURVE = "#63b3ed"
#: The master arm's command, drawn thin and dashed under the measured CURVE: a muted
#: lavender grey, neither the measured blue nor a level's amber or red.
COMMAND_CURVE = "#a99fc9"
LIMIT_LINE = (229, 62, 62, 200)
OUTSIDE_BRUSH = (197, 48, 48, 60)
BANNER_COLOURS = {table_model.LEVEL_OK: "#276749",
                  table_model.LEVEL_WARN: severity.HEX[severity.WARN],
                  table_model.LEVEL_ERROR: severity.HEX[severity.ERROR],
                  table_model.LEVEL_NO_DATA: "#4a5562"}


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
