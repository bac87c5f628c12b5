"""The link banner: the serial link's state and frame rate across the top of the window,
the parts of the display that have stopped reporting, the raw recording's state when one
was asked for (~record_raw), and the arm's clearance when raptor_clearance runs.

Qt (python_qt_binding). Its colour per level is palette.BANNER_COLOURS (the severity
table's); what it says comes from table_model.link_status, for the silent parts from
silent_parts_text (display.liveness.Silences, console.ros_bridge's Batch.silences), for
the recording from recording_text (a console.ros_bridge.RecordingStatus from
/diagnostics) and for the clearance from clearance_text (a
console.ros_bridge.ClearanceSample, and the silences: raptor_clearance silent is said as
the liveness says it, in ERROR).

Its layout never moves (docs/console.md, "Layout"): the banner's height is fixed from its
fonts, whatever it is told; every text is an ElidedLabel of at most two lines, cut with
"…" where it does not fit and whole in its tooltip, so that no text can make the
banner taller or the window wider.
"""
import math

from python_qt_binding.QtCore import QSize, Qt
from python_qt_binding.QtGui import QFont, QFontMetrics, QPainter
from python_qt_binding.QtWidgets import QFrame, QHBoxLayout, QLabel, QSizePolicy

from raptor_viz.console import table_model
from raptor_viz.console.palette import BANNER_COLOURS
from raptor_viz.display import health_markers, liveness
from raptor_viz.link import causes, severity

#: raptor_serial_node reports the recording once a second (its diagnostics period): none
#: for this long and its last word ("recording ...") proves nothing any more.
RECORDING_TIMEOUT_S = 3.0
#: raptor_clearance publishes every pose it evaluates (100 a second with the thesis's
#: joint states): none for this long and its last figure may no longer be the arm's. The
#: second the health markers and raptor_clearance's own diagnostics wait.
CLEARANCE_TIMEOUT_S = health_markers.HEALTH_TIMEOUT_S
#: The banner's margins and the space between its parts (px).
MARGIN_H, MARGIN_V, SPACING = 12, 6, 12
#: A badge's frame: border and vertical padding (px), in its style sheet and its height.
BADGE_BORDER, BADGE_PADDING_V, BADGE_PADDING_H = 2, 2, 8
BADGE_STYLE = ("background: %%s; color: #ffffff; border: %dpx solid #ffffff; "
               "border-radius: 4px; padding: %dpx %dpx;"
               % (BADGE_BORDER, BADGE_PADDING_V, BADGE_PADDING_H))
#: The most of the banner's width one badge takes, and the least the link's detail keeps:
#: with both badges at their widest the node's message still shows its first words.
BADGE_SHARE = 0.2
DETAIL_SHARE = 0.12
#: The node that computes the clearance (display.liveness.PARTS).
CLEARANCE_NODE = "raptor_clearance"


def after_title(silence):
    """A Silence's text without its part's title: "raptor_clearance silent for 3.2 s"
    of "CLEARANCE NOT CHECKED: raptor_clearance silent for 3.2 s"."""
    head = liveness.title_of(silence) + ": "
    return silence.text[len(head):] if silence.text.startswith(head) else silence.text


def silent_parts_text(silences):
    """(title, detail, level) of the silent-parts badge; None: no badge (every part
    reports). title: the part's ("CLEARANCE NOT CHECKED") when one is silent, "N PARTS
    SILENT" when several ("N PARTS STARTING" while none is more than starting); detail:
    their texts joined by "; "; level: theirs (ERROR; WARN while only starting)."""
    if not silences:
        return None
    if len(silences) == 1:
        title = liveness.title_of(silences[0])
    elif any(s.title for s in silences):
        title = "%d DISPLAY FAULTS" % len(silences)
    else:
        title = "%d PARTS %s" % (len(silences), "SILENT" if any(
            s.level >= severity.ERROR for s in silences) else "STARTING")
    return (title, "; ".join(s.text for s in silences), max(s.level for s in silences))


def for_the_parts_badge(silences, clearance_sample):
    """The silences the silent-parts badge names: all but raptor_clearance's while the
    clearance badge is shown (a sample was heard), which then says it in its own words
    (clearance_text), so that "CLEARANCE NOT CHECKED" is not painted twice."""
    if clearance_sample is None:
        return tuple(silences)
    return tuple(s for s in silences if s.node != CLEARANCE_NODE)


def silent_parts_lines(silences):
    """The silent-parts badge's whole list, one part a line with what is lost (its
    tooltip)."""
    lines = []
    for silence in silences:
        lines.append(liveness.described(silence))
    return lines


def recording_text(status, now):
    """(title, detail, level) of the recording's badge; None: no badge (nothing asked
    for a recording, or nothing heard of one)."""
    if status is None:
        return None
    age = now - status.received
    if age > RECORDING_TIMEOUT_S:
        return ("REC ?", "no word of the raw recording for %.0f s; its last: %s"
                % (age, status.message), severity.WARN)
    if status.level == severity.OK:
        return "REC", status.message, severity.OK
    title = "NOT RECORDING" if status.message.startswith("recording not started") \
        else "RECORDING STOPPED"
    return title, status.message, max(status.level, severity.WARN)


def pair_text(sample):
    """"forearm ↔ vehicle/hull"; "no pair checked" when there is none."""
    if not sample.link_a:
        return "no pair checked"
    return "%s ↔ %s" % (sample.link_a, sample.link_b)


def distance_text(distance):
    """Metres, signed, to the millimetre; "—" for no distance (+inf: nothing checked)."""
    if math.isinf(distance) or distance != distance:
        return "—"
    return "%+.3f m" % distance


def clearance_text(sample, now, report=None, silences=(), watched=()):
    """(title, detail, level) of the clearance's badge; None: no badge (no raptor_clearance
    heard).

    raptor_clearance silent or stopped by the liveness (silences: display.liveness
    Silences, Batch.silences) is said as the liveness says it, at its level (ERROR):
    "CLEARANCE NOT CHECKED", "raptor_clearance silent for 3.2 s; its last: ...".

    Otherwise a figure older than CLEARANCE_TIMEOUT_S is amber "CLEARANCE ?", never its
    old level: an old OK proves nothing about the arm now. Why it is old is said by the one
    rule (link.causes.no_answer) from the health report (table_model.HealthReport, or
    None): a silent serial node or a stale link is named, not raptor_clearance, which
    is running and simply gets no poses. When poses arrive, raptor_clearance is called
    silent (the figure's age) only if the liveness does not watch it (watched: the parts
    it watches, Batch.watched): a raptor_clearance that reports is not silent, only its
    figure is late ("no figure for 1.2 s"), until the liveness says otherwise."""
    if sample is None:
        return None
    last = "its last: %s, %s" % (distance_text(sample.min_distance), pair_text(sample))
    silence = next((s for s in silences if s.node == CLEARANCE_NODE), None)
    if silence is not None:
        return (liveness.part_of(CLEARANCE_NODE).title,
                "%s; %s" % (after_title(silence), last), max(silence.level, severity.ERROR))
    age = now - sample.received
    if age > CLEARANCE_TIMEOUT_S:
        reporting = CLEARANCE_NODE in watched
        why = causes.no_answer("clearance", CLEARANCE_NODE, **_pose_cause(report, now),
                               node_silent_for=None if reporting else age)
        if why is None:
            why = "clearance unknown: no figure for %s (%s reports)" % (
                causes.format_age(age), CLEARANCE_NODE)
        return "CLEARANCE ?", "%s; %s" % (why, last), severity.WARN
    detail = pair_text(sample)
    if sample.level == severity.ERROR:
        detail += " (overlap)" if sample.min_distance < 0 else " (contact)"
    if sample.not_checked_joints:
        detail += "; %s" % causes.no_answer("clearance",
                                            unmeasured=list(sample.not_checked_joints))
    return "CLEARANCE %s" % distance_text(sample.min_distance), detail, sample.level


def _pose_cause(report, now):
    """What the health report says of the poses, as link.causes.no_answer's arguments."""
    if report is None:
        return {}
    if table_model.health_lost(report, now):
        return {"health_silent_for": now - report.received_at}
    return {"link_state": report.link_state,
            "pose_age": report.last_frame_age + (now - report.received_at)}


def paint_badge(label, text, level):
    """A badge shown with text in level's colours; the style set only when it changes
    (the texts change ten times a second, with their seconds; a new style sheet costs a
    repolish each time)."""
    label.setText(text)
    style = BADGE_STYLE % BANNER_COLOURS[level]
    if label.styleSheet() != style:
        label.setStyleSheet(style)
    label.show()


def wrap_words(metrics, text, width):
    """text's first line of words that fits width (at least one word) and the rest."""
    words = text.split(" ")
    taken = 1
    while taken < len(words) and metrics.horizontalAdvance(
            " ".join(words[:taken + 1])) <= width:
        taken += 1
    return " ".join(words[:taken]), " ".join(words[taken:])


def fit_lines(metrics, text, width, lines):
    """text as at most `lines` lines of at most width px (QFontMetrics metrics): its own
    lines, each cut with an ellipsis, those beyond the last joined onto it with "; ";
    when it has fewer lines than that, a long one's words wrap onto the next. What does
    not fit is left off (it is in the tooltip)."""
    wanted = text.split("\n")
    if len(wanted) > lines:
        wanted = wanted[:lines - 1] + ["; ".join(wanted[lines - 1:])]
    shown = []
    while wanted:
        line = wanted.pop(0)
        room_to_wrap = len(shown) + 1 + len(wanted) < lines
        if room_to_wrap and metrics.horizontalAdvance(line) > width:
            line, rest = wrap_words(metrics, line, width)
            if rest:
                wanted.insert(0, rest)
        shown.append(metrics.elidedText(line, Qt.ElideRight, max(width, 0)))
    return shown


class ElidedLabel(QLabel):
    """A plain-text label of a fixed number of lines whose text never sizes the layout:
    its height is `lines` lines (and its frame), its minimum width a few characters, and
    what does not fit is cut with an ellipsis when painted. text() is the whole text; so
    is the tooltip (when the text does not fit, that is where to read it). whole=True
    keeps the text's whole width as the minimum (a short word that must never be cut)."""

    def __init__(self, text="", lines=1, whole=False, parent=None):
        super(ElidedLabel, self).__init__(text, parent)
        self.lines = lines
        self.whole = whole
        self.setSizePolicy(QSizePolicy.Preferred, QSizePolicy.Fixed)
        self.setToolTip(text)

    def setText(self, text):
        super(ElidedLabel, self).setText(text)
        self.setToolTip(text)
        self.updateGeometry()

    def _frame(self):
        margins = self.contentsMargins()
        return margins.left() + margins.right(), margins.top() + margins.bottom()

    def text_height(self):
        return self.lines * QFontMetrics(self.font()).lineSpacing()

    def sizeHint(self):
        metrics = QFontMetrics(self.font())
        width = max([metrics.horizontalAdvance(line) for line in self.text().split("\n")]
                    + [0])
        frame_w, frame_h = self._frame()
        return QSize(width + frame_w + 2, self.text_height() + frame_h)

    def minimumSizeHint(self):
        if self.whole:
            return self.sizeHint()
        frame_w, frame_h = self._frame()
        few = QFontMetrics(self.font()).horizontalAdvance("CLEAR\u2026")
        return QSize(min(few, self.sizeHint().width() - frame_w) + frame_w,
                     self.text_height() + frame_h)

    def shown_lines(self):
        """The lines as painted now, ellipses included."""
        return fit_lines(QFontMetrics(self.font()), self.text(), self.contentsRect().width(),
                         self.lines)

    def paintEvent(self, event):
        painter = QPainter(self)
        self.drawFrame(painter)
        painter.setPen(self.palette().color(self.foregroundRole()))
        painter.setFont(self.font())
        area = self.contentsRect()
        shown = self.shown_lines()
        spacing = QFontMetrics(self.font()).lineSpacing()
        top = area.top() + max(area.height() - spacing * len(shown), 0) // 2
        horizontal = self.alignment() & Qt.AlignHorizontal_Mask
        for index, line in enumerate(shown):
            painter.drawText(area.left(), top + index * spacing, area.width(), spacing,
                             int(horizontal | Qt.AlignVCenter), line)
        painter.end()


class LinkBanner(QFrame):
    """The serial link's state and frame rate, large, in the level's colour. Its height is
    fixed (fixed_height()); its texts are cut to its width, never the other way round."""

    def __init__(self, parent=None):
        super(LinkBanner, self).__init__(parent)
        self.setObjectName("banner")
        layout = QHBoxLayout(self)
        layout.setContentsMargins(MARGIN_H, MARGIN_V, MARGIN_H, MARGIN_V)
        layout.setSpacing(SPACING)
        big = QFont()
        big.setPointSize(20)
        big.setBold(True)
        # The state's word is never cut: it is what the banner is for.
        self.title = ElidedLabel("NO HEALTH DATA", whole=True)
        self.title.setFont(big)
        self.rate = ElidedLabel("")
        self.rate.setFont(big)
        self.detail = ElidedLabel("", lines=2)
        # The rest of the width once the others have theirs (they shrink first to
        # DETAIL_SHARE of it: resizeEvent).
        self.detail.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Fixed)
        self.display_rate = ElidedLabel("", lines=2, whole=True)
        self.display_rate.setAlignment(Qt.AlignRight | Qt.AlignVCenter)
        bold = QFont()
        bold.setPointSize(12)
        bold.setBold(True)
        # The recording's badge: its own colour, framed, so that it stands out on a
        # banner of any level; hidden when no recording was asked for.
        self.recording = self._badge("recording", bold)
        # The clearance's badge, framed the same way; hidden without raptor_clearance.
        self.clearance = self._badge("clearance", bold)
        # The parts silent on /diagnostics (display.liveness), framed the same way, in
        # ERROR; hidden while every part reports.
        self.silent = self._badge("silent_parts", bold)
        layout.addWidget(self.title)
        layout.addWidget(self.rate)
        layout.addWidget(self.detail, 1)
        layout.addWidget(self.silent)
        layout.addWidget(self.clearance)
        layout.addWidget(self.recording)
        layout.addWidget(self.display_rate)
        self.setFixedHeight(self.fixed_height())
        self.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Fixed)
        self.status = None
        self.recording_shown = None       # (title, detail, level) or None
        self.clearance_shown = None       # (title, detail, level) or None
        self.silent_shown = None          # (title, detail, level) or None
        self.silences = ()                # the Silences it shows
        self.silent_since = {}            # node -> when the badge first named it
        self.set_status(table_model.LinkStatus("NO HEALTH DATA", "", "waiting for data",
                                               table_model.LEVEL_WARN))

    @staticmethod
    def _badge(name, font):
        badge = ElidedLabel("", lines=2)
        badge.setObjectName(name)
        badge.setFont(font)
        badge.hide()
        return badge

    def fixed_height(self):
        """The tallest of its parts, each at its most lines, and the margins: the same
        for any text. A badge's frame is counted from BADGE_STYLE, which it gets only
        once shown."""
        badge = self.clearance.text_height() + 2 * (BADGE_BORDER + BADGE_PADDING_V)
        tallest = max(self.title.text_height(), self.rate.text_height(),
                      self.detail.text_height(), self.display_rate.text_height(), badge)
        return tallest + 2 * MARGIN_V

    def resizeEvent(self, event):
        # Badges at most BADGE_SHARE of the width each, so that the link's detail keeps
        # DETAIL_SHARE of it; their texts are cut to what they get.
        width = event.size().width()
        for badge in (self.silent, self.clearance, self.recording):
            badge.setMaximumWidth(max(int(BADGE_SHARE * width), 1))
        self.detail.setMinimumWidth(int(DETAIL_SHARE * width))
        super(LinkBanner, self).resizeEvent(event)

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

    def set_recording(self, status, now):
        """status: the newest RecordingStatus (console.ros_bridge) or None; now: the
        console's clock, as status.received."""
        shown = recording_text(status, now)
        if shown == self.recording_shown:
            return
        self.recording_shown = shown
        if shown is None:
            self.recording.hide()
            return
        title, detail, level = shown
        paint_badge(self.recording,
                    title if level == severity.OK else "%s\n%s" % (title, detail), level)

    def set_silences(self, silences, now=None):
        """silences: the display.liveness.Silences now (Batch.silences); () hides the
        badge. One part: its title over what stopped and for how long; several: "N PARTS
        SILENT" over their texts. The whole list, with what each loses, in the tooltip.
        now: this update's time, kept per part from the first that named it
        (silent_since: when the operator was first told)."""
        silences = tuple(silences or ())
        shown = silent_parts_text(silences)
        self.silences = silences
        self.silent_since = {s.node: self.silent_since.get(s.node, now) for s in silences}
        if shown == self.silent_shown:
            return
        self.silent_shown = shown
        if shown is None:
            self.silent.hide()
            return
        title, detail, level = shown
        # One part: its title is the badge's, so the line under it says who and how long.
        painted = after_title(silences[0]) if len(silences) == 1 else detail
        paint_badge(self.silent, "%s\n%s" % (title, painted), level)
        # after the text: an ElidedLabel's setText sets its own tooltip
        self.silent.setToolTip("\n".join([title] + silent_parts_lines(silences)))

    def set_clearance(self, sample, now, report=None, silences=(), watched=()):
        """sample: the newest ClearanceSample (console.ros_bridge) or None; now: the
        console's clock, as sample.received; report: the newest HealthReport or None;
        silences, watched: the liveness's (Batch.silences, Batch.watched)."""
        shown = clearance_text(sample, now, report, silences, watched)
        if shown == self.clearance_shown:
            return
        self.clearance_shown = shown
        if shown is None:
            self.clearance.hide()
            return
        title, detail, level = shown
        # The pair always: which two bodies are closest matters at every level.
        paint_badge(self.clearance, "%s\n%s" % (title, detail), level)
