"""What the console shows of the preview (the joint table's PREVIEW and delta columns,
the verdict line over it), from plain data (no Qt, no ROS).

raptor_preview (docs/reach.md) answers "can I reach it?" for a clicked or dragged target
on raptor/preview (raptor_viz/Preview): a verdict, and the joint values of its best
solution with a level per joint (amber near a limit, red at or beyond one or in
collision: the severity table's, as everywhere). The console shows, for each joint of
the preview, the PREVIEW value and the "delta to set" (preview minus measured, signed)
beside the measured value: what the operator has to move the master arm by.

The delta is counted from the measured value the console has now, not from the one the
preview was computed from: as the operator moves the arm, the deltas shrink to zero.
For a joint without position limits (a continuous wrist rotate) it is the short way round,
within half a turn. Without a sample of the joint, the preview's own delta is shown.

Nothing here changes a value: a preview is information, it never moves the arm.
"""
import collections
import math

from raptor_viz.console import table_model
from raptor_viz.link import severity

COLUMNS = ("Joint", "Measured", "PREVIEW", "\u0394 to set", "Flag")
#: The cell of each column in PreviewRow.texts.
COLUMN = {name: index for index, name in enumerate(COLUMNS)}

#: What every verdict line starts with, as in the 3D view: nothing of the preview can be
#: read as the measured arm.
PREFIX = "PREVIEW"

PreviewReport = collections.namedtuple(
    "PreviewReport", "received verdict_text names measured preview delta levels flags "
                     "clearance_level", defaults=((), severity.OK))
"""Plain copy of a raptor_viz/Preview: received (the console's clock, s); verdict_text (the
node's one line); names (joint names); measured, preview, delta (SI, per name; preview
empty when there is no solution: the preview arm is then not moved, and the console shows
no values to set either); levels (severity level per name); flags (the node's word per
name: "near limit", "blocked" ...); clearance_level (the solution's closest pair's level,
OK when not checked)."""
PreviewRow = collections.namedtuple("PreviewRow", "name texts level delta")
"""delta: preview - measured (SI) as shown, or None."""
PreviewStatus = collections.namedtuple("PreviewStatus", "shown verdict level rows")
"""shown: whether the preview is shown (one exists); verdict: its one line; level:
the severity level of the whole (the worst joint's; ERROR without a solution)."""


def report_from_message(message, received):
    """A PreviewReport from a raptor_viz/Preview (or anything with its fields)."""
    names = list(message.name)

    def per_name(values):
        """An array with one value per name, or [] (never matched to names by guessing)."""
        values = list(values)
        return values if len(values) == len(names) else []
    solved = bool(message.has_solution)
    levels = message.level
    if isinstance(levels, (bytes, bytearray)):    # rospy gives uint8[] as bytes
        levels = list(levels)
    return PreviewReport(received=received, verdict_text=message.text, names=names,
                         measured=per_name(message.measured),
                         preview=per_name(message.preview) if solved else [],
                         delta=per_name(message.delta) if solved else [],
                         levels=[int(level) for level in per_name(levels)],
                         flags=per_name(message.flag),
                         clearance_level=(int(message.clearance_level)
                                          if message.clearance_checked and solved
                                          else severity.OK))


def verdict_line(text):
    """The node's line, starting with PREFIX as the 3D view's does."""
    text = (text or "").strip()
    return text if text.startswith(PREFIX) else ("%s: %s" % (PREFIX, text) if text else PREFIX)


def joint_level(level):
    """A level from the message: the severity table's; one it does not know is ERROR (an
    unknown condition is not a good one), as severity.of_flags does with unknown bits."""
    return level if level in severity.LEVEL_NAMES else severity.ERROR


def short_way(delta):
    """A turn's difference within (-pi, pi]: a continuous joint gets there the short way."""
    wrapped = math.remainder(delta, 2.0 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped


def delta_to_set(preview, measured, limit):
    """preview - measured (SI), the short way for a joint without position limits; None if
    either is missing or not finite."""
    if preview is None or measured is None or not (math.isfinite(preview)
                                                   and math.isfinite(measured)):
        return None
    delta = preview - measured
    return delta if table_model.has_position_limits(limit) else short_way(delta)


def preview_status(report, limits, samples):
    """What is shown, from the last PreviewReport (or None: no preview, nothing shown);
    limits: the joint registry (name -> Joint); samples: name -> (time, SI value), the
    console's last sample of each joint."""
    if report is None:
        return PreviewStatus(False, "", table_model.LEVEL_NO_DATA, [])
    rows = []
    for index, name in enumerate(report.names):
        if name not in limits:      # not a joint of ours: nothing to compare it with
            continue
        joint = limits[name]
        sample = samples.get(name)
        live = None if sample is None else sample[1]
        target = report.preview[index] if report.preview else None
        delta = delta_to_set(target, live, joint)
        if delta is None and live is None and report.delta and target is not None:
            delta = report.delta[index]       # no sample here: the preview's own delta
        measured = live if live is not None else (
            report.measured[index] if report.measured else None)
        level = joint_level(report.levels[index]) if report.levels else severity.OK
        flag = report.flags[index] if report.flags else ""
        texts = (name, joint.format(measured), joint.format(target),
                 joint.format(delta, signed=True), flag or ("ok" if target is not None else ""))
        if target is None and level == severity.OK:
            level = table_model.LEVEL_NO_DATA     # no value here to judge
        rows.append(PreviewRow(name, texts, level, delta))
    if report.preview:
        level = max([r.level for r in rows if r.level != table_model.LEVEL_NO_DATA]
                    + [joint_level(report.clearance_level)])
    else:
        level = severity.ERROR      # nothing reaches the target
    return PreviewStatus(True, verdict_line(report.verdict_text), level, rows)
