"""The joint table: one row per joint (value, margin to its limit, tracking error, age,
flags).

Qt (python_qt_binding). What each cell says and each row's level come from table_model
(joint_rows); a flagged row takes its level's colours, table_model.LEVEL_COLOURS (the
severity table's).
"""
from python_qt_binding.QtCore import Qt
from python_qt_binding.QtGui import QColor, QFont
from python_qt_binding.QtWidgets import (
    QAbstractItemView, QHeaderView, QSizePolicy, QTableWidget, QTableWidgetItem)

from raptor_viz.console import table_model


class JointTable(QTableWidget):

    def __init__(self, names, parent=None):
        super(JointTable, self).__init__(len(names), len(table_model.COLUMNS), parent)
        self.setHorizontalHeaderLabels(["Joint", "Value", "Margin to limit", "Tracking",
                                        "Age", "Flags"])
        self.horizontalHeaderItem(table_model.COLUMN["Tracking"]).setToolTip(
            "Tracking error: the master arm's command minus the measured value "
            "(raptor/health); \u2014 without commands")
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
                left = (table_model.COLUMN["Joint"], table_model.COLUMN["Flags"])
                alignment = Qt.AlignVCenter | (Qt.AlignLeft if column in left
                                               else Qt.AlignRight)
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
