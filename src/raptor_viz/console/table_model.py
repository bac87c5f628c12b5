"""What the console's joint table and link banner say, from plain data (no Qt, no ROS).

Units on screen: each joint's display unit from the joint registry (model.joints: the
arm joints in degrees, the jaw's opening in millimetres). Values are shown as measured,
never clamped; a value outside its limits has a negative margin. A joint without position
limits (a continuous wrist rotate) has no margin: its cell says "no limit", its
Row.margin is None, and the console never flags it out of limits. Levels and colours of
flagged rows come from the severity table (link.severity), as on /diagnostics and in the
3D view.

Flags come from raptor/health (ArmHealth, raptor_viz.link.health): the console does not
second-guess the serial node while its reports arrive. Without any (source:=sim, or no
raptor_serial_node) the table says "no health data" and checks only the limits itself.
The age of each joint's last sample is the console's own measure of staleness, counted
from the older of its stamp and its arrival.

The Tracking column is the health report's tracking error (the master arm's command
minus the measured value, ArmHealth.tracking_error) in the joint's display unit, signed;
"\u2014" without one (no commands, NaN, no fresh report). It is information, not a flag:
it never changes a row's level (a commanded move that the reading does not follow is
the serial node's "frozen").

The reports themselves must keep coming: raptor_serial_node sends one at least 10 times
a second, so none for HEALTH_TIMEOUT_S (1 s, the 3D view's watchdog's) means it died or
hung, and its last report (latched: "ok") proves nothing. The banner then says HEALTH
LOST, and every row "no health report", at the level of a stale link (ERROR): nothing is
shown as healthy. received_at counts as display.health_markers.first_arrival says (a
first report that was already old when it came is not a fresh one).
"""
import collections
import math

from raptor_viz.display import health_markers
from raptor_viz.link import causes, health, severity
from raptor_viz.model import joints

#: A joint whose last sample is older than this (s) is shown stale by the console itself.
STALE_AGE_S = 0.5
#: raptor/health comes at 10 Hz and on every change: older than this (s) means lost.
#: The same as the 3D view's watchdog.
HEALTH_TIMEOUT_S = health_markers.HEALTH_TIMEOUT_S

#: A row's level: the severity table's, or LEVEL_NO_DATA (grey) where there is nothing
#: to judge yet (no sample, or no health report to judge it by).
LEVEL_OK, LEVEL_WARN, LEVEL_ERROR = severity.OK, severity.WARN, severity.ERROR
LEVEL_NO_DATA = "no data"
#: (background, text) per level, as #rrggbb; None: the table's own colours.
LEVEL_COLOURS = collections.OrderedDict([
    (LEVEL_OK, (None, None)),
    (LEVEL_WARN, (severity.HEX[severity.WARN], "#ffffff")),      # amber
    (LEVEL_ERROR, (severity.HEX[severity.ERROR], "#ffffff")),    # red
    (LEVEL_NO_DATA, ("#4a5562", "#d0d6dc")),                     # grey
])


def level_name(level):
    """'OK', 'WARN', 'ERROR' or 'NO DATA', as the docs and /diagnostics say."""
    return "NO DATA" if level == LEVEL_NO_DATA else severity.LEVEL_NAMES[level]


COLUMNS = ("Joint", "Value", "Margin", "Tracking", "Age", "Flags")
#: The cell of each column in Row.texts.
COLUMN = {name: index for index, name in enumerate(COLUMNS)}
#: What a cell says when there is no value for it (no tracking error, no sample).
NONE_TEXT = "\u2014"
#: The value cell of a joint whose last sample is not a measurement of now.
NOT_MEASURED_TEXT = "not measured"
#: The margin cell of a joint without position limits (a continuous wrist rotate).
NO_LIMIT_TEXT = "no limit"

Row = collections.namedtuple(
    "Row", "name texts level value margin age flags flags_text unit tracking tracking_text")
"""tracking: command - measured in the display unit, or None if unknown."""
LinkStatus = collections.namedtuple("LinkStatus", "title rate_text detail level")
HealthReport = collections.namedtuple(
    "HealthReport", "received_at link_state link_message frame_rate last_frame_age frames "
                    "dropped rejected joints tracking_error", defaults=(None,))
"""Plain copy of an ArmHealth; joints: name -> (flags, margin SI, unchanged_for s,
measured_age s: since its last usable value, NaN without one or from an older sender);
tracking_error: name -> command - measured (SI, NaN without commands), or None (a
sender without tracking errors)."""


def report_from_message(message, received_at):
    """A HealthReport from an ArmHealth (or anything with its fields), received at
    received_at (s, the console's clock)."""
    joints_ = {}
    tracking = {}
    errors = getattr(message, "tracking_error", ())
    ages = getattr(message, "measured_age", ())
    for index, name in enumerate(message.name):
        def item(values, default=math.nan):
            return values[index] if index < len(values) else default
        joints_[name] = (int(item(message.flags, 0)), float(item(message.limit_margin)),
                         float(item(message.unchanged_for)), float(item(ages)))
        tracking[name] = float(item(errors))
    return HealthReport(
        received_at=received_at, link_state=message.link_state,
        link_message=message.link_message, frame_rate=message.frame_rate,
        last_frame_age=message.last_frame_age, frames=message.frames,
        dropped=message.dropped, rejected=message.rejected, joints=joints_,
        tracking_error=tracking)


def health_lost_level():
    """Lost health is shown as a stale link is (the pose may be old): the 3D view's."""
    return health_markers.silent_level()


def health_lost(report, now, timeout=HEALTH_TIMEOUT_S):
    """True if the last report is older than timeout: its sender is silent."""
    return report is not None and now - report.received_at > timeout


def unit(name):
    """The joint's display unit (deg, mm)."""
    return joints.load()[name].display_unit


def to_display(name, value):
    """SI (rad; the jaw: m) -> what is shown (deg; mm). Works on numpy arrays too."""
    return joints.load()[name].to_display(value)


def format_quantity(name, value, signed=False):
    """A value already in the display unit, with that unit: '12.5°', '-3.0 mm'."""
    if value is None or not math.isfinite(value):
        return "NaN" if value is not None else "\u2014"
    joint = joints.load()[name]
    return joint.format(value / joint.display_factor, signed=signed)


def tracking_error(name, report):
    """The joint's tracking error in the report (SI), or None: no report, none for the
    joint, or NaN (no recent command)."""
    errors = None if report is None else report.tracking_error
    value = None if not errors else errors.get(name)
    return value if value is not None and math.isfinite(value) else None


def format_tracking(name, error):
    """A tracking error (SI) as shown: signed, in the display unit ('+1.2°', '-3.0 mm');
    NONE_TEXT for None."""
    return NONE_TEXT if error is None else joints.load()[name].format(error, signed=True)


def format_age(age):
    if age is None:
        return "never"
    if age < 10.0:
        return "%.2f s" % age
    return "%.0f s" % age


def has_position_limits(limit):
    """Whether the joint has limits to be near or beyond: the registry gives one without
    (has_position_limits: false) lower -inf and upper +inf. limit: a Joint or JointLimit."""
    return math.isfinite(limit.lower) and math.isfinite(limit.upper)


def margin(value, limit):
    """Distance (SI) to the nearest limit, negative outside; NaN for a non-finite value;
    None for a joint without position limits (there is no distance to show)."""
    if not has_position_limits(limit):
        return None
    if value is None or not math.isfinite(value):
        return math.nan
    return min(value - limit.lower, limit.upper - value)


def joint_row(name, limit, sample, report, now, stale_after=STALE_AGE_S):
    """One table row. sample: (host time, SI value) of the joint's last value or None;
    report: the last HealthReport or None. A report older than HEALTH_TIMEOUT_S is not
    used (its flags are old): the row says "no health report" at health_lost_level()."""
    lost = health_lost(report, now)
    if lost:
        lost_for, report = now - report.received_at, None
    value = None if sample is None else sample[1]
    age = None if sample is None else max(now - sample[0], 0.0)
    finite = value is not None and math.isfinite(value)
    shown = None if value is None else to_display(name, value)
    limited = has_position_limits(limit)
    shown_margin = None if value is None or not limited else to_display(
        name, margin(value, limit))
    outside = finite and limited and shown_margin < 0
    stale = age is not None and age > stale_after

    flags = None
    texts = []
    unmeasured = False
    if report is not None and name in report.joints:
        flags = int(report.joints[name][0])
        unmeasured = causes.not_measured(flags)
        if unmeasured:
            # Per-joint validity: the serial node left the joint out of raptor, so its
            # samples stopped; the cause is the sensor, not the link ("no sample").
            entry = report.joints[name]
            texts.append(causes.not_measured_text(
                name, flags, entry[3] if len(entry) > 3 else math.nan)[len(name) + 1:])
            rest = flags & ~(health.FLAG_NOT_MEASURED | health.FLAG_NOT_FINITE
                             | health.FLAG_SENSOR_FAULT)
            if rest:
                texts.append(health.describe_flags(rest))
        elif flags:
            texts.append(health.describe_flags(flags))
    elif outside:   # nobody else checked: the console checks the limits itself
        texts.append(health.FLAG_NAMES[health.FLAG_OUT_OF_LIMITS])
    if value is not None and not finite and not (flags or 0) & health.FLAG_NOT_FINITE:
        texts.append(health.FLAG_NAMES[health.FLAG_NOT_FINITE])
    if stale and not unmeasured:
        texts.append("no sample for %s" % format_age(age))
    if value is None:
        texts.insert(0, "no data")
    if lost:
        texts.append("no health report for %s" % format_age(lost_for))
    elif value is not None and report is None:
        texts.append("no health data")
    elif value is not None and name not in report.joints:
        texts.append("not in health data")

    if value is None:
        level = LEVEL_NO_DATA
    elif stale or not finite or (flags is None and outside):
        # the console's own checks, with the levels of the flags they stand for:
        # no recent sample is stale, a value outside the limits is out of limits
        level = LEVEL_ERROR
    elif flags:
        level = severity.of_flags(flags)
    elif report is None:
        level = LEVEL_NO_DATA
    else:
        level = LEVEL_OK
    if lost and (level == LEVEL_NO_DATA or level < health_lost_level()):
        level = health_lost_level()     # nothing is shown as healthy, nor as "no data"
    flags_text = "; ".join(texts) if texts else "ok"
    margin_text = (format_quantity(name, shown_margin, signed=True) if limited
                   else NO_LIMIT_TEXT)
    if outside and margin_text.startswith("-"):   # not for a margin that shows as 0.0
        margin_text += " outside"
    error = tracking_error(name, report)          # None once the report is lost
    tracking_text = format_tracking(name, error)
    value_text = format_quantity(name, shown)
    if unmeasured:    # the last sample is not a measurement of now: not shown as one
        value_text, margin_text = NOT_MEASURED_TEXT, NONE_TEXT
    cells = (name, value_text, margin_text, tracking_text, format_age(age), flags_text)
    return Row(name=name, texts=cells, level=level, value=shown, margin=shown_margin, age=age,
               flags=flags, flags_text=flags_text, unit=unit(name),
               tracking=None if error is None else to_display(name, error),
               tracking_text=tracking_text)


def joint_rows(limits, samples, report, now, stale_after=STALE_AGE_S):
    """Rows for every joint of `limits` (name -> JointLimit, in order); samples: name ->
    (host time, SI value); report: HealthReport or None."""
    return [joint_row(name, limit, samples.get(name), report, now, stale_after)
            for name, limit in limits.items()]


def link_status(report, now, message_rate=None):
    """The banner: the serial link's state from the last HealthReport (or its absence);
    message_rate: JointStates/s the console itself receives."""
    received = ("" if message_rate is None
                else "console receives %.0f joint states/s" % message_rate)
    if report is None:
        detail = "no raptor/health received (a source without raptor_serial_node?)"
        return LinkStatus("NO HEALTH DATA",
                          "" if message_rate is None else "%.0f msg/s" % message_rate,
                          "; ".join(t for t in (detail, received) if t), LEVEL_WARN)
    if health_lost(report, now):
        age = now - report.received_at
        return LinkStatus("HEALTH LOST", "\u2014",
                          "no raptor/health for %s: raptor_serial_node silent (dead or hung?); "
                          "its last report: %s" % (format_age(age), report.link_message),
                          health_lost_level())
    state = report.link_state
    titles = {health.LINK_OK: "LINK OK", health.LINK_NO_DATA: "NO DATA",
              health.LINK_STALE: "STALE", health.LINK_NO_PORT: "NO PORT"}
    title = titles.get(state, "LINK %s?" % state)
    level = severity.of_link(state)
    counters = "%d frames, %d dropped, %d rejected" % (
        report.frames, report.dropped, report.rejected)
    detail = "; ".join(t for t in (report.link_message, counters, received) if t)
    return LinkStatus(title, "%.0f frames/s" % report.frame_rate, detail, level)
