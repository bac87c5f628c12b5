"""The joint table: one row per joint (value, margin to its limit, tracking error, age,
flags), and, while raptor_preview has a preview, that preview's value and the delta to
set beside the measured value.

Qt (python_qt_binding). What each cell says and each row's level come from table_model
(joint_rows); a flagged row takes its level's colours, table_model.LEVEL_COLOURS (the
severity table's). The two preview columns come from preview_model (preview_status) and
take the preview's levels, never the measured row's: a joint can be healthy and its
preview at a limit. They are hidden while there is no preview.

Its size follows the window, never its texts: the columns are fitted to the width
(fit_columns: each as wide as its texts while they all fit, else all but Flags narrowed
in proportion, so that Flags keeps FLAGS_SHARE of it and no horizontal scroll bar takes
a row's place), the rows to the height it is given (fit_rows, down to MIN_ROW_HEIGHT). A
cell's text that is cut is whole in its tooltip.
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
#: Row heights (px): the usual one, and the least an 11 pt text stays readable in.
ROW_HEIGHT = 26
MIN_ROW_HEIGHT = 20
#: The share of the table's width the Flags column (the reasons) keeps at least.
FLAGS_SHARE = 0.3
#: The least a narrowed column keeps (px): a few characters, the rest in the tooltip.
MIN_COLUMN_WIDTH = 36


#: The header's horizontal padding (px), as palette.apply_style's style sheet gives it.
HEADER_PADDING = 6


def column_widths(texts, wanted, room):
    """Widths (px) for columns wanting `wanted` (header and text) and needing `texts`
    (their texts alone) in `room` px: all they want if it fits; else the texts' and a
    share of what is left in proportion to what the headers want more; else the widest
    texts cut to one width, so that the short ones (the numbers) stay whole."""
    if sum(wanted) <= room:
        return [int(w) for w in wanted]
    if sum(texts) <= room:
        more = [w - t for w, t in zip(wanted, texts)]
        spare = room - sum(texts)
        return [int(t + spare * m / max(sum(more), 1)) for t, m in zip(texts, more)]
    return [max(int(min(t, widest_allowed(texts, room))), MIN_COLUMN_WIDTH) for t in texts]


def widest_allowed(texts, room):
    """The width w such that the texts, none wider than w, just fill room."""
    ordered = sorted(texts)
    for index, width in enumerate(ordered):
        rest = len(ordered) - index
        if sum(ordered[:index]) + rest * width >= room:
            return (room - sum(ordered[:index])) / float(rest)
    return ordered[-1]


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
        # Widths set by fit_columns (ResizeToContents would let the texts widen the
        # table past its viewport: a scroll bar over the last row).
        for column in range(len(SHOWN) - 1):
            header.setSectionResizeMode(column, QHeaderView.Fixed)
        header.setSectionResizeMode(len(SHOWN) - 1, QHeaderView.Stretch)
        header.setHighlightSections(False)
        header.setMinimumSectionSize(MIN_COLUMN_WIDTH)
        self.setHorizontalScrollBarPolicy(Qt.ScrollBarAlwaysOff)
        self.setTextElideMode(Qt.ElideRight)
        self.verticalHeader().setSectionResizeMode(QHeaderView.Fixed)
        self.verticalHeader().setDefaultSectionSize(ROW_HEIGHT)
        self.names = list(names)
        self._shown = {}
        self._levels = {}
        for row, name in enumerate(names):
            for column, kind in enumerate(SHOWN):
                item = QTableWidgetItem(name if kind == "Joint" else "")
                item.setToolTip(name if kind == "Joint" else "")
                alignment = Qt.AlignVCenter | (Qt.AlignLeft if kind in ("Joint", "Flags")
                                               else Qt.AlignRight)
                item.setTextAlignment(int(alignment))
                self.setItem(row, column, item)
        self.preview_shown = None
        self.set_preview(preview_model.PreviewStatus(False, "", table_model.LEVEL_NO_DATA, []))
        self.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Preferred)
        self.fit_columns()

    def table_height(self, row_height=ROW_HEIGHT):
        """The height that shows every row at row_height px."""
        return (self.horizontalHeader().height() + self.rowCount() * row_height
                + 2 * self.frameWidth() + 2)

    def fit_rows(self, height):
        """Row heights for a table `height` px high: ROW_HEIGHT when all rows fit so,
        else as many px as they can have, not under MIN_ROW_HEIGHT. Returns the height
        the table then needs."""
        spare = height - self.table_height(0)
        row_height = min(max(spare // max(self.rowCount(), 1), MIN_ROW_HEIGHT), ROW_HEIGHT)
        if row_height != self.verticalHeader().defaultSectionSize():
            self.verticalHeader().setDefaultSectionSize(row_height)
        return self.table_height(row_height)

    def fit_columns(self):
        """Each column but Flags as wide as its header and texts while Flags keeps
        FLAGS_SHARE of the width; else the headers give way first (cut, whole in their
        tooltips), then the texts, all in proportion. Flags stretches over the rest."""
        shown = [c for c in range(len(SHOWN) - 1) if not self.isColumnHidden(c)]
        texts = [max(self.sizeHintForColumn(c), MIN_COLUMN_WIDTH) for c in shown]
        # From the whole titles: the header's own hint is of what it shows, maybe cut.
        metrics = self.horizontalHeader().fontMetrics()
        wanted = [max(t, metrics.horizontalAdvance(HEADERS[SHOWN[c]]) + 2 * HEADER_PADDING + 4)
                  for t, c in zip(texts, shown)]
        # Flags keeps what its texts need, up to FLAGS_SHARE: short flags leave the
        # others their whole headers.
        flags = len(SHOWN) - 1
        flags_need = max(self.sizeHintForColumn(flags),
                         metrics.horizontalAdvance(HEADERS["Flags"]) + 2 * HEADER_PADDING + 4)
        width = self.viewport().width()
        widths = column_widths(texts, wanted, width - min(flags_need, FLAGS_SHARE * width))
        header = self.horizontalHeader()
        for column, width in zip(shown, widths):
            if header.sectionSize(column) != width:
                header.resizeSection(column, width)
            self._fit_header(column, width)

    def _fit_header(self, column, width):
        item = self.horizontalHeaderItem(column)
        title = HEADERS[SHOWN[column]]
        metrics = self.horizontalHeader().fontMetrics()
        text = metrics.elidedText(title, Qt.ElideRight, max(width - 2 * HEADER_PADDING, 0))
        if item.text() != text:
            item.setText(text)
        if not item.toolTip():
            item.setToolTip(title)

    def resizeEvent(self, event):
        super(JointTable, self).resizeEvent(event)
        self.fit_columns()

    @staticmethod
    def _colour(item, background, foreground):
        item.setData(Qt.BackgroundRole, None if background is None else QColor(background))
        item.setData(Qt.ForegroundRole, None if foreground is None else QColor(foreground))

    def set_rows(self, rows):
        changed = False
        for index, row in enumerate(rows):
            for name, text in zip(table_model.COLUMNS, row.texts):
                column = WIDGET_COLUMN[name]
                if self._shown.get((index, column)) != text:
                    self._shown[(index, column)] = text
                    self.item(index, column).setText(text)
                    self.item(index, column).setToolTip(text)     # whole, when cut
                    changed = True
            if self._levels.get(index) != row.level:
                self._levels[index] = row.level
                background, foreground = table_model.LEVEL_COLOURS[row.level]
                for name in table_model.COLUMNS:      # not the preview's cells
                    item = self.item(index, WIDGET_COLUMN[name])
                    self._colour(item, background, foreground)
                    font = item.font()
                    font.setBold(row.level == table_model.LEVEL_ERROR)
                    item.setFont(font)
                changed = True
        if changed:
            self.fit_columns()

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
        if status.shown != getattr(self.preview_shown, "shown", None):
            self.fit_columns()
        self.preview_shown = status
