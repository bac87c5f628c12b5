"""The preview's verdict line over the joint table: raptor_preview's one-line answer for
the clicked or dragged target, "PREVIEW: ...". (The preview's joint values are in the
joint table's PREVIEW and delta columns, beside the measured values: joint_table.)

Qt (python_qt_binding). What it says comes from preview_model (preview_status): in the
preview's cyan when the solution is clear, else in its level's text colour (the severity
table's). Hidden while no preview exists (preview:=false, or no target yet), so that
nothing of it can be taken for the measured arm.
"""
from python_qt_binding.QtGui import QFont
from python_qt_binding.QtWidgets import QLabel, QSizePolicy

from raptor_viz.console.joint_table import PREVIEW_TEXT
from raptor_viz.console.palette import TEXT
from raptor_viz.link import severity


ABOUT = ("raptor_preview's answer for the target clicked with rviz's Publish Point tool or "
         "dragged with the marker at the jaws. A preview never moves the arm.")


def verdict_colour(level):
    """The verdict's text colour: cyan (the preview's) for OK, amber or red otherwise."""
    return PREVIEW_TEXT if level == severity.OK else severity.TEXT_HEX.get(level, TEXT)


class PreviewVerdict(QLabel):

    def __init__(self, parent=None):
        super(PreviewVerdict, self).__init__("", parent)
        font = QFont()
        font.setPointSize(11)
        font.setBold(True)
        self.setFont(font)
        self.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Fixed)
        self.setToolTip(ABOUT)
        self.shown = None
        self.setVisible(False)

    def set_status(self, status):
        """Shows a preview_model.PreviewStatus's verdict; hidden when status.shown is False."""
        shown = (status.shown, status.verdict, status.level)
        if shown == self.shown:
            return
        self.shown = shown
        self.setVisible(status.shown)
        if status.shown:
            self.setText(status.verdict)
            # Cut at the table's width (its size policy: no verdict widens the window);
            # whole here.
            self.setToolTip("%s\n\n%s" % (status.verdict, ABOUT))
            self.setStyleSheet("color: %s;" % verdict_colour(status.level))
