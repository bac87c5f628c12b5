"""What the console shows of the preview (console.preview_model): the PREVIEW values beside the
measured ones, the deltas to set from the live pose (the short way for a continuous
wrist), the levels of the severity table, and hidden while there is no preview."""
import math
import types

import pytest

from raptor_viz.console import preview_model, table_model
from raptor_viz.console.preview_model import COLUMN, PreviewReport
from raptor_viz.link import severity
from raptor_viz.model import joints
from continuous_limits import continuous_registry

ARM = ["shoulder_azimuth", "shoulder_elevation", "elbow_pivot", "wrist_pitch", "wrist_yaw",
       "wrist_rotate"]
NOW = 50.0


def deg(*values):
    return [math.radians(v) for v in values]


def report(preview=deg(10, -60, 100, 30, 0, 0), measured=deg(0, -70, 90, 20, 0, 0),
           levels=(0, 0, 0, 0, 0, 0), text="PREVIEW reachable", flags=("",) * 6,
           clearance_level=severity.OK):
    delta = [p - m for p, m in zip(preview, measured)] if preview else []
    return PreviewReport(received=NOW, verdict_text=text, names=list(ARM), measured=measured,
                         preview=list(preview), delta=delta, levels=list(levels),
                         flags=list(flags), clearance_level=clearance_level)


def live(values):
    return {name: (NOW, value) for name, value in zip(ARM, values)}


def cell(row, column):
    return row.texts[COLUMN[column]]


def test_hidden_until_a_preview_exists():
    status = preview_model.preview_status(None, joints.load(), live(deg(0, 0, 0, 0, 0, 0)))
    assert not status.shown and status.rows == []


def test_the_preview_beside_the_measured_value_and_the_delta_from_the_live_pose():
    # the arm moved since the preview was computed: the delta is from where it is now
    status = preview_model.preview_status(report(), joints.load(),
                                          live(deg(5, -70, 90, 20, 0, 0)))
    assert status.shown and status.verdict == "PREVIEW reachable"
    assert status.level == severity.OK
    azimuth = status.rows[0]
    assert azimuth.texts == ("shoulder_azimuth", "5.0\u00b0", "10.0\u00b0", "+5.0\u00b0", "ok")
    assert azimuth.delta == pytest.approx(math.radians(5))
    assert cell(status.rows[2], "\u0394 to set") == "+10.0\u00b0"
    assert cell(status.rows[4], "\u0394 to set") == "0.0\u00b0"   # nothing to move, no sign
    assert [r.name for r in status.rows] == ARM


def test_without_a_live_sample_the_previews_own_delta_and_measured_value():
    status = preview_model.preview_status(report(), joints.load(), {})
    assert cell(status.rows[0], "Measured") == "0.0\u00b0"
    assert cell(status.rows[0], "\u0394 to set") == "+10.0\u00b0"


def test_a_continuous_wrist_is_turned_the_short_way():
    registry = continuous_registry()
    # measured +170 deg, preview -170 deg: 20 deg forward, not 340 back
    status = preview_model.preview_status(
        report(preview=deg(0, -60, 100, 30, 0, -170), measured=deg(0, -60, 100, 30, 0, 170)),
        registry, live(deg(0, -60, 100, 30, 0, 170)))
    assert cell(status.rows[5], "\u0394 to set") == "+20.0\u00b0"
    # a limited joint is not wrapped: the way round is through its range
    assert preview_model.delta_to_set(math.radians(-170), math.radians(170),
                                      joints.load()["shoulder_azimuth"]) == pytest.approx(
        math.radians(-340))


@pytest.mark.parametrize("delta, expected", [(3 * math.pi, math.pi), (-math.pi, math.pi),
                                             (1.5 * math.pi, -0.5 * math.pi), (0.2, 0.2)])
def test_short_way_is_within_half_a_turn(delta, expected):
    assert preview_model.short_way(delta) == pytest.approx(expected)


def test_levels_colour_each_joint_and_the_worst_colours_the_verdict():
    status = preview_model.preview_status(
        report(levels=(0, severity.WARN, 0, 0, 0, 0), text="PREVIEW reachable, near a limit"),
        joints.load(), live(deg(0, -70, 90, 20, 0, 0)))
    assert status.rows[1].level == severity.WARN and status.rows[0].level == severity.OK
    assert status.level == severity.WARN
    assert table_model.LEVEL_COLOURS[status.rows[1].level][0] == severity.HEX[severity.WARN]
    status = preview_model.preview_status(report(levels=(0, severity.WARN, severity.ERROR, 0,
                                                         0, 0)), joints.load(), {})
    assert status.level == severity.ERROR


def test_a_solution_in_contact_is_red_as_a_whole():
    status = preview_model.preview_status(report(clearance_level=severity.ERROR),
                                          joints.load(), {})
    assert status.level == severity.ERROR
    assert all(r.level == severity.OK for r in status.rows)


def test_blocked_by_a_limit_names_the_joint_in_red_without_values_to_set():
    status = preview_model.preview_status(
        report(preview=[], levels=(0, 0, severity.ERROR, 0, 0, 0),
               flags=("", "", "blocked", "", "", ""), text="blocked by elbow_pivot's limit"),
        joints.load(), {})
    assert status.verdict == "PREVIEW: blocked by elbow_pivot's limit"
    assert status.rows[2].level == severity.ERROR and cell(status.rows[2], "Flag") == "blocked"
    assert cell(status.rows[2], "\u0394 to set") == "\u2014"
    assert status.rows[0].level == table_model.LEVEL_NO_DATA


def test_a_level_the_table_does_not_know_is_red():
    status = preview_model.preview_status(report(levels=(7, 0, 0, 0, 0, 0)), joints.load(), {})
    assert status.rows[0].level == severity.ERROR


def test_out_of_reach_shows_the_verdict_and_no_values_to_set():
    status = preview_model.preview_status(
        report(preview=[], text="PREVIEW out of reach by 0.210 m"), joints.load(),
        live(deg(0, -70, 90, 20, 0, 0)))
    assert status.shown and status.level == severity.ERROR
    assert status.verdict == "PREVIEW out of reach by 0.210 m"
    assert cell(status.rows[0], "PREVIEW") == "\u2014"
    assert cell(status.rows[0], "\u0394 to set") == "\u2014"
    assert cell(status.rows[0], "Measured") == "0.0\u00b0"
    assert all(r.level == table_model.LEVEL_NO_DATA and r.delta is None for r in status.rows)


def test_a_nan_measurement_gives_no_delta():
    status = preview_model.preview_status(report(), joints.load(),
                                          live([math.nan] + deg(-70, 90, 20, 0, 0)))
    assert cell(status.rows[0], "Measured") == "NaN"
    assert cell(status.rows[0], "\u0394 to set") == "\u2014"


def test_report_from_message_copies_the_fields_and_drops_short_arrays():
    message = types.SimpleNamespace(
        name=ARM, text="reachable", measured=deg(0, 0, 0, 0, 0, 0), has_solution=True,
        preview=deg(1, 2, 3, 4, 5, 6), delta=deg(1, 2, 3, 4, 5, 6), level=bytes([0, 1, 2, 0, 0]),
        flag=["", "near limit", "at limit", "", "", ""], clearance_checked=True,
        clearance_level=1)
    copied = preview_model.report_from_message(message, 12.0)
    assert copied.received == 12.0 and copied.names == ARM
    assert copied.preview == pytest.approx(deg(1, 2, 3, 4, 5, 6))
    assert copied.levels == []      # one short: not matched to names by guessing
    assert copied.flags[1] == "near limit" and copied.clearance_level == 1
    status = preview_model.preview_status(copied, joints.load(), {})
    assert status.verdict == "PREVIEW: reachable" and status.level == severity.WARN
    # without a solution the preview arm does not move: no values to set either
    message.has_solution, message.level = False, bytes([0, 0, 2, 0, 0, 0])
    copied = preview_model.report_from_message(message, 12.0)
    assert copied.preview == [] and copied.delta == [] and copied.levels[2] == 2
    assert copied.clearance_level == severity.OK
