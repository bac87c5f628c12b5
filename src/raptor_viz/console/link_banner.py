"""The link banner: the serial link's state and frame rate across the top of the window.

Qt (python_qt_binding). Its colour per level is palette.BANNER_COLOURS (the severity
table's); what it says comes from table_model.link_status.
"""
from python_qt_binding.QtCore import Qt
from python_qt_binding.QtGui import QFont
from python_qt_binding.QtWidgets import QFrame, QHBoxLayout, QLabel, QSizePolicy

from raptor_viz.console import table_model
from raptor_viz.console.palette import BANNER_COLOURS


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
