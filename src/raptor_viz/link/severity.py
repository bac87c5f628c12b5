"""How serious each health flag and link state is: the one table every view uses.

/diagnostics (raptor_serial_node), the 3D view (raptor_health_markers), the console's
table, plots and banner all take their level and colour from here, so an operator sees
one meaning everywhere. What each level means for the operator is MEANINGS below;
docs/health.md's table is generated from it (`make docs`).

The levels are diagnostic_msgs/DiagnosticStatus's numbers (OK 0, WARN 1, ERROR 2).
Pure: no ROS, no Qt.
"""
import collections

from raptor_viz.link import health

OK, WARN, ERROR = 0, 1, 2
LEVEL_NAMES = {OK: "OK", WARN: "WARN", ERROR: "ERROR"}

#: What each level means for the operator, with its colour's name: the words of
#: docs/health.md's table (generated from these, `make docs`), one meaning per level.
MEANINGS = collections.OrderedDict([
    (ERROR, ("red",
             "Do not trust what is drawn. The joint's value is impossible or missing, or the "
             "whole pose is old. The arm may be elsewhere. Or: something the operator relies "
             "on has stopped: the raw recording (the dive is no longer being recorded), or a "
             "part of the display that fell silent or stays down (docs/reliability.md).")),
    (WARN, ("amber",
            "Doubtful. Either a short anomaly (a jump) or nothing received yet (also: a part "
            "of the display that has not reported yet, within its start-up grace, "
            "liveness.yaml's start_grace_s). The pose is probably right, but look before "
            "acting on it.")),
    (OK, ("the model's own colours", "Nothing to report.")),
])

#: Each flag's level (raptor_viz.link.health.FLAG_*).
FLAG_LEVELS = collections.OrderedDict([
    (health.FLAG_OUT_OF_LIMITS, ERROR),
    (health.FLAG_FROZEN, ERROR),
    (health.FLAG_JUMP, WARN),
    (health.FLAG_SENSOR_FAULT, ERROR),
    (health.FLAG_NOT_FINITE, ERROR),
    (health.FLAG_STALE, ERROR),
    (health.FLAG_OFFSET, ERROR),
    (health.FLAG_NOT_MEASURED, ERROR),
])
#: Each link state's level (raptor_viz.link.health.LINK_*).
LINK_LEVELS = {
    health.LINK_OK: OK,
    health.LINK_NO_DATA: WARN,
    health.LINK_STALE: ERROR,
    health.LINK_NO_PORT: ERROR,
}

#: The raw recording's states (raptor_serial_node ~record_raw) and their levels. A
#: recording that cannot be written stops, the display goes on: ERROR, because the
#: operator believes the dive is recorded and it is not.
RECORDING_ON = "recording"
RECORDING_STOPPED = "recording stopped"
RECORDING_LEVELS = collections.OrderedDict([
    (RECORDING_ON, OK),
    (RECORDING_STOPPED, ERROR),
])

#: Colours as (red, green, blue), 0..1; OK has none (the view's own colours). A dark
#: red and a light amber: their luminances lie either side of the neutral arm's greys
#: (urdf/raptor_macro.xacro), so that a flagged link stands out by lightness too, which
#: a red-green colour-blind operator still sees (docs/health.md, "Colours and colour
#: vision"; dev/raptor_viz_dev/colour_vision.py, test/dev/test_colour_vision.py).
RGB = {WARN: (1.00, 0.85, 0.00), ERROR: (0.80, 0.00, 0.00)}
#: The same as #rrggbb for Qt style sheets: backgrounds (white text on them).
HEX = {WARN: "#b7791f", ERROR: "#c53030"}
#: Lighter shades for text on the console's dark background.
TEXT_HEX = {WARN: "#f6ad55", ERROR: "#fc8181"}


def of_flags(flags):
    """The level of a joint's flags: the most serious of its bits. A bit this table
    does not know is ERROR: an unknown condition is not a healthy one."""
    level = OK
    remaining = int(flags)
    for bit, bit_level in FLAG_LEVELS.items():
        if remaining & bit:
            level = max(level, bit_level)
            remaining &= ~bit
    return ERROR if remaining else level


def of_link(state):
    """The level of a link state; an unknown state is ERROR."""
    return LINK_LEVELS.get(state, ERROR)


def of_recording(state):
    """The level of a recording state; an unknown state is ERROR."""
    return RECORDING_LEVELS.get(state, ERROR)


def text_rgba(level):
    """The colour of a warning's text in the 3D view: TEXT_HEX's light shade, which reads
    on rviz's dark background (the marker colours are for surfaces)."""
    code = TEXT_HEX[level].lstrip("#")
    return tuple(int(code[i:i + 2], 16) / 255.0 for i in (0, 2, 4)) + (1.0,)


def rgba(level, alpha=0.85):
    """A marker colour for a level above OK."""
    return RGB[level] + (alpha,)
