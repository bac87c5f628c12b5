"""The joint table: one row per joint (value, margin to its limit, tracking error, age,
flags), and, while raptor_preview has a preview, that preview's value and the delta to
set beside the measured value.

Qt (python_qt_binding). What each cell says and each row's level come from table_model
(joint_rows); a flagged row takes its level's colours, table_model.LEVEL_COLOURS (the
severity table's). The two preview columns come from preview_model (preview_status) and
take the preview's levels, never the measured row's: a joint can be healthy and its
preview at a limit. They are hidden while there is no preview.
"""
from python_qt_binding.QtCore import Qt
from python_qt_binding.QtGui import QColor, QFont
from python_qt_binding.QtWidgets import (
    QAbstractItemView, QHeaderView, QSizePolicy, QTableWidget, QTableWidgetItem)

from raptor_viz.console import preview_model, table_model

#: The preview's own colour for its values on the table's background: the preview arm's
#: cyan in the 3D view, so that nothing of it reads as the measured arm.
PREVIEW_TEXT = "#76e4f7"
#: The preview's columns (preview_model.COLUMNS' names), after the measured Value.
PREVIEW_COLUMNS = ("PREVIEW", "\u0394 to set")
HEADERS = {"Joint": "Joint", "Value": "Value", "Margin": "Margin to limit",
           "Tracking": "Tracking", "Age": "Age", "Flags": "Flags",
           "PREVIEW": "PREVIEW", "\u0394 to set": "\u0394 to set"}
#: The widget's columns, left to right: the model's, with the preview's after Value.
SHOWN = (table_model.COLUMNS[:2] + PREVIEW_COLUMNS + table_model.COLUMNS[2:])
WIDGET_COLUMN = {name: index for index, name in enumerate(SHOWN)}


class JointTable(QTableWidget):

    def __init__(self, names, parent=None):
        super(JointTable, self).__init__(len(names), len(SHOWN), parent)
        self.setHorizontalHeaderLabels([HEADERS[name] for name in SHOWN])
        self.horizontalHeaderItem(WIDGET_COLUMN["Tracking"]).setToolTip(
            "Tracking error: the master arm's command minus the measured value "
            "(raptor/health); \u2014 without commands")
        self.horizontalHeaderItem(WIDGET_COLUMN["PREVIEW"]).setToolTip(
            "The joint's value in raptor_preview's solution for the clicked or dragged "
            "target (preview:=true). A preview never moves the arm.")
        self.horizontalHeaderItem(WIDGET_COLUMN["\u0394 to set"]).setToolTip(
            "PREVIEW minus the measured Value, now: how far to move the joint")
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
        for column in range(len(SHOWN) - 1):
            header.setSectionResizeMode(column, QHeaderView.ResizeToContents)
        header.setSectionResizeMode(len(SHOWN) - 1, QHeaderView.Stretch)
        header.setHighlightSections(False)
        self.verticalHeader().setSectionResizeMode(QHeaderView.Fixed)
        self.verticalHeader().setDefaultSectionSize(26)
        self.names = list(names)
        self._shown = {}
        self._levels = {}
        for row, name in enumerate(names):
            for column, kind in enumerate(SHOWN):
                item = QTableWidgetItem(name if kind == "Joint" else "")
                alignment = Qt.AlignVCenter | (Qt.AlignLeft if kind in ("Joint", "Flags")
                                               else Qt.AlignRight)
                item.setTextAlignment(int(alignment))
                self.setItem(row, column, item)
        self.preview_shown = None
        self.set_preview(preview_model.PreviewStatus(False, "", table_model.LEVEL_NO_DATA, []))
        self.setSizePolicy(QSizePolicy.Expanding, QSizePolicy.Preferred)

    def table_height(self):
        return (self.horizontalHeader().height() + self.rowCount()
                * self.verticalHeader().defaultSectionSize() + 2 * self.frameWidth() + 2)

    @staticmethod
    def _colour(item, background, foreground):
        item.setData(Qt.BackgroundRole, None if background is None else QColor(background))
        item.setData(Qt.ForegroundRole, None if foreground is None else QColor(foreground))

    def set_rows(self, rows):
        for index, row in enumerate(rows):
            for name, text in zip(table_model.COLUMNS, row.texts):
                column = WIDGET_COLUMN[name]
                if self._shown.get((index, column)) != text:
                    self._shown[(index, column)] = text
                    self.item(index, column).setText(text)
            if self._levels.get(index) != row.level:
                self._levels[index] = row.level
                background, foreground = table_model.LEVEL_COLOURS[row.level]
                for name in table_model.COLUMNS:      # not the preview's cells
                    item = self.item(index, WIDGET_COLUMN[name])
                    self._colour(item, background, foreground)
                    font = item.font()
                    font.setBold(row.level == table_model.LEVEL_ERROR)
                    item.setFont(font)

    def set_preview(self, status):
        """A preview_model.PreviewStatus: its values in the preview's columns (shown only
        while status.shown), each cell in the preview row's level's colours, an OK one in
        the preview's cyan. A joint the preview does not name gets empty cells."""
        for name in PREVIEW_COLUMNS:
            self.setColumnHidden(WIDGET_COLUMN[name], not status.shown)
        by_name = {row.name: row for row in status.rows}
        for index, joint in enumerate(self.names):
            row = by_name.get(joint)
            for name in PREVIEW_COLUMNS:
                cell = (("", table_model.LEVEL_NO_DATA, "") if row is None else
                        (row.texts[preview_model.COLUMN[name]], row.level,
                         row.texts[preview_model.COLUMN["Flag"]]))
                key = (index, WIDGET_COLUMN[name])
                if self._shown.get(key) == cell:
                    continue
                self._shown[key] = cell
                text, level, flag = cell
                item = self.item(index, WIDGET_COLUMN[name])
                item.setText(text)
                item.setToolTip(flag)
                background, foreground = table_model.LEVEL_COLOURS[level]
                if background is None and level != table_model.LEVEL_NO_DATA:
                    foreground = PREVIEW_TEXT
                if level == table_model.LEVEL_NO_DATA:
                    background = None      # no value: nothing to colour, not grey
                self._colour(item, background, foreground)
        self.preview_shown = status
