"""The console's joint table and link banner: texts, units and colours from plain data;
its camera image conversion (the rqt perspective: test/package/test_perspective.py)."""
import math

import numpy as np
import pytest

from raptor_viz.link import health, severity
from raptor_viz.model import joints
from raptor_viz.console import image, table_model
from raptor_viz.console.table_model import HealthReport
from continuous_limits import continuous_registry

NOW = 1000.0


@pytest.fixture(scope="module")
def joint_limits():
    return joints.load()


def report(flags=None, link_state=health.LINK_OK, received_at=NOW - 0.05, frame_rate=100.0,
           message="ok on /dev/ttyUSB0: 100 frames/s", tracking=None):
    """tracking: name -> tracking error (SI); None: a report without tracking errors."""
    flags = flags or {}
    names = list(joints.load())
    return HealthReport(received_at=received_at, link_state=link_state, link_message=message,
                        frame_rate=frame_rate, last_frame_age=0.01, frames=1234, dropped=2,
                        rejected=3,
                        joints={name: (flags.get(name, 0), 0.1, 0.0) for name in names},
                        tracking_error=tracking)


def cell(r, column):
    """The text of a row's cell in the named column (table_model.COLUMNS)."""
    return r.texts[table_model.COLUMN[column]]


def row(joint_limits, name, value, age=0.01, health_report=None):
    sample = None if value is None else (NOW - age, value)
    return table_model.joint_row(name, joint_limits[name], sample, health_report, NOW)


def test_values_inside_limits_in_degrees_with_margin_to_the_nearest(joint_limits):
    r = row(joint_limits, "elbow_pivot", math.radians(100.0), health_report=report())
    assert r.value == pytest.approx(100.0)
    assert r.margin == pytest.approx(20.0)        # the upper limit is 120 deg
    assert r.texts == ("elbow_pivot", "100.0\u00b0", "+20.0\u00b0", "\u2014", "0.01 s", "ok")
    assert r.level == table_model.LEVEL_OK and r.flags == 0 and r.unit == "deg"
    r = row(joint_limits, "shoulder_azimuth", math.radians(-130.0), health_report=report())
    assert r.margin == pytest.approx(5.0)         # the lower limit is -135 deg


def test_a_value_outside_its_limits_flagged_by_health_is_red_and_says_so(joint_limits):
    flagged = report(flags={"elbow_pivot": health.FLAG_OUT_OF_LIMITS | health.FLAG_FROZEN})
    r = row(joint_limits, "elbow_pivot", math.radians(130.0), health_report=flagged)
    assert r.value == pytest.approx(130.0)        # as measured, not clamped
    assert r.margin == pytest.approx(-10.0)
    assert cell(r, "Margin") == "-10.0\u00b0 outside"
    assert r.flags_text == "out of limits, frozen"
    assert r.level == table_model.LEVEL_ERROR
    assert table_model.LEVEL_COLOURS[r.level][0] is not None


def test_warning_flags_are_amber_and_error_flags_red(joint_limits):
    # A frozen joint is red, as on /diagnostics and in the 3D view (it was amber here).
    for bit, level in ((health.FLAG_JUMP, table_model.LEVEL_WARN),
                       (health.FLAG_FROZEN, table_model.LEVEL_ERROR),
                       (health.FLAG_SENSOR_FAULT, table_model.LEVEL_ERROR),
                       (health.FLAG_STALE, table_model.LEVEL_ERROR)):
        r = row(joint_limits, "wrist_yaw", 0.1, health_report=report(flags={"wrist_yaw": bit}))
        assert r.level == level, health.describe_flags(bit)
        assert r.flags_text == health.describe_flags(bit)
    assert (table_model.LEVEL_COLOURS[table_model.LEVEL_WARN]
            != table_model.LEVEL_COLOURS[table_model.LEVEL_ERROR])


def test_the_jaw_is_in_millimetres(joint_limits):
    r = row(joint_limits, "jaw", 0.0425, health_report=report())
    assert r.unit == "mm"
    assert cell(r, "Value") == "42.5 mm" and cell(r, "Margin") == "+42.5 mm"
    r = row(joint_limits, "jaw", 0.105, health_report=report())
    assert cell(r, "Margin") == "-5.0 mm outside"
    assert table_model.to_display("jaw", 0.1) == pytest.approx(100.0)
    assert table_model.to_display("wrist_pitch", math.pi) == pytest.approx(180.0)
    np.testing.assert_allclose(table_model.to_display("wrist_pitch", np.array([math.pi / 2])),
                               [90.0])


def test_no_negative_zero_and_no_sign_at_a_limit(joint_limits):
    assert cell(row(joint_limits, "wrist_pitch", -1e-9, health_report=report()),
                "Value") == "0.0\u00b0"
    at_limit = row(joint_limits, "elbow_pivot", -1e-5, health_report=report())  # noise
    assert cell(at_limit, "Margin") == "0.0\u00b0"
    assert at_limit.level == table_model.LEVEL_OK


def test_a_stale_sample_is_shown_with_its_age(joint_limits):
    r = row(joint_limits, "wrist_pitch", 0.2, age=3.25, health_report=report())
    assert r.age == pytest.approx(3.25)
    assert cell(r, "Age") == "3.25 s"
    assert "no sample for 3.25 s" in r.flags_text
    assert r.level == table_model.LEVEL_ERROR
    r = row(joint_limits, "wrist_pitch", 0.2, age=42.0, health_report=report())
    assert cell(r, "Age") == "42 s"
    fresh = row(joint_limits, "wrist_pitch", 0.2, age=0.2, health_report=report())
    assert fresh.level == table_model.LEVEL_OK


def test_no_sample_at_all(joint_limits):
    r = row(joint_limits, "wrist_pitch", None, health_report=report())
    assert r.texts[1:5] == ("\u2014", "\u2014", "\u2014", "never")
    assert r.flags_text.startswith("no data")
    assert r.level == table_model.LEVEL_NO_DATA


def test_without_health_data_the_table_says_so_but_still_checks_limits(joint_limits):
    r = row(joint_limits, "elbow_pivot", math.radians(60.0))
    assert r.flags is None and r.flags_text == "no health data"
    assert r.level == table_model.LEVEL_NO_DATA      # not "ok": nobody checked it
    r = row(joint_limits, "elbow_pivot", math.radians(125.0))
    assert r.flags_text == "out of limits; no health data"
    assert r.level == table_model.LEVEL_ERROR


def test_a_non_finite_value(joint_limits):
    r = row(joint_limits, "wrist_yaw", float("nan"),
            health_report=report(flags={"wrist_yaw": health.FLAG_NOT_FINITE}))
    assert cell(r, "Value") == "NaN" and r.flags_text == "not a number"
    assert r.level == table_model.LEVEL_ERROR


# -- a joint without position limits (continuous wrist rotate) -----------------------------

@pytest.mark.parametrize("limits", [continuous_registry(), continuous_registry().limits()],
                         ids=["registry", "JointLimits"])
def test_a_joint_without_limits_has_no_margin_and_is_never_out_of_them(limits):
    # 400 deg: beyond any limit a slaved wrist rotate has; the console checks it itself
    r = row(limits, "wrist_rotate", math.radians(400.0))
    assert r.margin is None and cell(r, "Margin") == table_model.NO_LIMIT_TEXT == "no limit"
    assert cell(r, "Value") == "400.0\u00b0"                  # as measured
    assert r.flags_text == "no health data" and r.level == table_model.LEVEL_NO_DATA
    r = row(limits, "wrist_rotate", math.radians(-30.0), health_report=report())
    assert cell(r, "Margin") == "no limit" and r.level == table_model.LEVEL_OK
    r = row(limits, "wrist_rotate", None)
    assert cell(r, "Margin") == "no limit" and r.level == table_model.LEVEL_NO_DATA
    # the other joints keep theirs
    r = row(limits, "wrist_yaw", math.radians(110.0))
    assert r.margin == pytest.approx(-10.0) and r.level == table_model.LEVEL_ERROR
    assert table_model.margin(1.0, limits["wrist_rotate"]) is None


# -- the tracking error (command - measured, from raptor/health) -------------------------

def test_the_tracking_column_comes_after_the_margin():
    assert table_model.COLUMNS == ("Joint", "Value", "Margin", "Tracking", "Age", "Flags")
    assert table_model.COLUMN["Tracking"] == 3


def test_a_tracking_error_is_shown_signed_in_degrees(joint_limits):
    errors = {"elbow_pivot": math.radians(1.2), "wrist_yaw": math.radians(-0.54),
              "wrist_pitch": 1e-9}
    health_report = report(tracking=errors)
    r = row(joint_limits, "elbow_pivot", math.radians(100.0), health_report=health_report)
    assert cell(r, "Tracking") == "+1.2\u00b0" and r.tracking_text == "+1.2\u00b0"
    assert r.tracking == pytest.approx(1.2)                 # in the display unit
    assert r.texts == ("elbow_pivot", "100.0\u00b0", "+20.0\u00b0", "+1.2\u00b0", "0.01 s",
                       "ok")
    r = row(joint_limits, "wrist_yaw", 0.1, health_report=health_report)
    assert cell(r, "Tracking") == "-0.5\u00b0" and r.tracking == pytest.approx(-0.54)
    r = row(joint_limits, "wrist_pitch", 0.1, health_report=health_report)
    assert cell(r, "Tracking") == "0.0\u00b0"             # no sign, no "-0.0"


def test_the_jaws_tracking_error_is_in_millimetres(joint_limits):
    health_report = report(tracking={"jaw": -0.0031})
    r = row(joint_limits, "jaw", 0.0425, health_report=health_report)
    assert cell(r, "Tracking") == "-3.1 mm"
    assert r.tracking == pytest.approx(-3.1)
    assert table_model.format_tracking("jaw", 0.002) == "+2.0 mm"


def test_no_tracking_error_is_a_dash(joint_limits):
    nan = float("nan")
    dash = "\u2014"
    cases = {
        "no commands (NaN)": report(tracking={"elbow_pivot": nan}),
        "not in the report": report(tracking={"jaw": 0.001}),
        "a report without tracking errors": report(),
        "no health report": None,
        "a lost report": report(tracking={"elbow_pivot": 0.1}, received_at=NOW - 3.0),
    }
    for case, health_report in cases.items():
        r = row(joint_limits, "elbow_pivot", math.radians(60.0), health_report=health_report)
        assert cell(r, "Tracking") == dash and r.tracking is None, case
    assert table_model.format_tracking("elbow_pivot", None) == dash


def test_a_tracking_error_is_information_not_a_flag(joint_limits):
    # However large: the serial node turns a commanded move not followed into "frozen".
    far = report(tracking={name: 1.0 for name in joint_limits})
    r = row(joint_limits, "elbow_pivot", math.radians(60.0), health_report=far)
    assert r.level == table_model.LEVEL_OK and r.flags_text == "ok"
    assert cell(r, "Tracking") == "+57.3\u00b0"
    r = row(joint_limits, "elbow_pivot", math.radians(60.0))          # no health data
    assert r.level == table_model.LEVEL_NO_DATA
    flagged = report(flags={"wrist_yaw": health.FLAG_FROZEN}, tracking={"wrist_yaw": 0.2})
    r = row(joint_limits, "wrist_yaw", 0.1, health_report=flagged)
    assert r.level == table_model.LEVEL_ERROR and r.flags_text == "frozen"
    assert cell(r, "Tracking") == "+11.5\u00b0"


def test_rows_cover_every_joint_in_order(joint_limits):
    rows = table_model.joint_rows(joint_limits, {"jaw": (NOW, 0.05)}, report(), NOW)
    assert [r.name for r in rows] == list(joint_limits)
    assert len(rows) == 7
    assert cell(rows[-1], "Value") == "50.0 mm"
    assert all(r.level == table_model.LEVEL_NO_DATA for r in rows[:-1])


def test_link_banner():
    status = table_model.link_status(report(), NOW, 99.6)
    assert status.title == "LINK OK" and status.level == table_model.LEVEL_OK
    assert status.rate_text == "100 frames/s"
    assert "1234 frames, 2 dropped, 3 rejected" in status.detail
    for state, title in ((health.LINK_STALE, "STALE"), (health.LINK_NO_PORT, "NO PORT")):
        status = table_model.link_status(report(link_state=state, frame_rate=0.0), NOW)
        assert status.title == title and status.level == table_model.LEVEL_ERROR
    status = table_model.link_status(report(link_state=health.LINK_NO_DATA), NOW)
    assert status.title == "NO DATA" and status.level == table_model.LEVEL_WARN


def test_no_health_data_is_not_ok_and_lost_health_is_an_alarm():
    status = table_model.link_status(None, NOW, 100.0)
    assert status.title == "NO HEALTH DATA" and status.level != table_model.LEVEL_OK
    assert "100" in status.rate_text
    status = table_model.link_status(report(received_at=NOW - 5.0), NOW)
    assert status.title == "HEALTH LOST" and status.level == table_model.LEVEL_ERROR


def test_health_silent_for_more_than_a_second_is_lost_at_the_stale_level():
    assert table_model.HEALTH_TIMEOUT_S == 1.0
    lost_level = severity.of_link(health.LINK_STALE)
    assert table_model.link_status(report(received_at=NOW - 0.95), NOW).title == "LINK OK"
    status = table_model.link_status(report(received_at=NOW - 1.2), NOW)
    assert status.title == "HEALTH LOST" and status.level == lost_level
    assert "raptor_serial_node silent" in status.detail and "1.20 s" in status.detail


def test_rows_are_not_shown_healthy_when_health_is_lost(joint_limits):
    lost = report(received_at=NOW - 3.0)
    lost_level = severity.of_link(health.LINK_STALE)
    ok = row(joint_limits, "elbow_pivot", math.radians(60.0), health_report=lost)
    assert ok.level == lost_level
    assert ok.flags_text == "no health report for 3.00 s"
    assert ok.flags is None                        # the old report's flags are not shown
    jumped = report(flags={"wrist_yaw": health.FLAG_JUMP}, received_at=NOW - 3.0)
    r = row(joint_limits, "wrist_yaw", 0.1, health_report=jumped)
    assert r.level == lost_level and "jump" not in r.flags_text
    beyond = row(joint_limits, "elbow_pivot", math.radians(125.0), health_report=lost)
    assert beyond.flags_text == "out of limits; no health report for 3.00 s"   # its own check
    nothing = row(joint_limits, "elbow_pivot", None, health_report=lost)
    assert nothing.level == lost_level and "no health report" in nothing.flags_text
    rows = table_model.joint_rows(joint_limits, {n: (NOW, 0.0) for n in joint_limits}, lost, NOW)
    assert {r.level for r in rows} == {lost_level}


def test_lost_health_follows_the_severity_table(joint_limits, monkeypatch):
    monkeypatch.setitem(severity.LINK_LEVELS, health.LINK_STALE, severity.WARN)
    assert table_model.link_status(report(received_at=NOW - 2.0), NOW).level == severity.WARN
    assert row(joint_limits, "wrist_yaw", 0.1,
               health_report=report(received_at=NOW - 2.0)).level == severity.WARN


def test_a_health_message_becomes_a_report():
    class Message(object):
        link_state, link_message, frame_rate, last_frame_age = health.LINK_OK, "ok", 99.0, 0.01
        frames, dropped, rejected = 10, 1, 2
        name = ["elbow_pivot", "jaw"]
        flags = [health.FLAG_JUMP]                 # short arrays: NaN and 0 for the rest
        limit_margin = [0.2]
        unchanged_for = []
    converted = table_model.report_from_message(Message(), 12.5)
    assert converted.received_at == 12.5 and converted.frames == 10
    assert converted.joints["elbow_pivot"][0] == health.FLAG_JUMP
    assert converted.joints["elbow_pivot"][1] == 0.2
    assert converted.joints["jaw"][0] == 0 and math.isnan(converted.joints["jaw"][1])
    # an ArmHealth of before tracking_error: NaN for every joint
    assert all(math.isnan(e) for e in converted.tracking_error.values())
    assert set(converted.tracking_error) == {"elbow_pivot", "jaw"}


def test_a_health_messages_tracking_error_per_joint():
    class Message(object):
        link_state, link_message, frame_rate, last_frame_age = health.LINK_OK, "ok", 99.0, 0.01
        frames, dropped, rejected = 10, 1, 2
        name = ["elbow_pivot", "wrist_yaw", "jaw"]
        flags, limit_margin, unchanged_for = [0, 0, 0], [0.2, 0.2, 0.01], [0.0, 0.0, 0.0]
        tracking_error = [0.01, float("nan")]       # short: NaN for the jaw
    converted = table_model.report_from_message(Message(), 12.5)
    assert converted.tracking_error["elbow_pivot"] == 0.01
    assert math.isnan(converted.tracking_error["wrist_yaw"])
    assert math.isnan(converted.tracking_error["jaw"])
    assert table_model.tracking_error("elbow_pivot", converted) == 0.01
    assert table_model.tracking_error("wrist_yaw", converted) is None


# -- camera images, without cv_bridge -------------------------------------------------

def test_image_encodings_to_rgb_and_grey():
    rgb = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    out = image.to_array("rgb8", 3, 2, 9, rgb.tobytes())
    np.testing.assert_array_equal(out, rgb)
    out = image.to_array("bgr8", 3, 2, 9, rgb[:, :, ::-1].tobytes())
    np.testing.assert_array_equal(out, rgb)
    rgba = np.concatenate([rgb, np.full((2, 3, 1), 255, np.uint8)], axis=2)
    np.testing.assert_array_equal(image.to_array("rgba8", 3, 2, 12, rgba.tobytes()), rgb)
    grey = np.arange(6, dtype=np.uint8).reshape(2, 3)
    padded = np.zeros((2, 4), np.uint8)
    padded[:, :3] = grey
    out = image.to_array("mono8", 3, 2, 4, padded.tobytes())   # row padding dropped
    np.testing.assert_array_equal(out, grey)
    assert out.flags["C_CONTIGUOUS"]


def test_unsupported_or_short_images_raise():
    with pytest.raises(image.UnsupportedEncoding):
        image.to_array("16UC1", 2, 2, 4, bytes(8))
    with pytest.raises(ValueError):
        image.to_array("rgb8", 4, 4, 12, bytes(10))


def test_a_joint_not_measured_says_so_with_its_cause_not_no_sample(joint_limits):
    """Per-joint validity: the serial node leaves a NaN joint out of raptor, so the
    console's samples of it stop. The row names the sensor fault and how long, not
    "no sample" (the link is fine), and shows no value as if it were measured."""
    flags = health.FLAG_NOT_MEASURED | health.FLAG_NOT_FINITE
    flagged = report(flags={"wrist_yaw": flags})
    flagged.joints["wrist_yaw"] = (flags, math.nan, math.nan, 12.3)
    r = row(joint_limits, "wrist_yaw", 0.2, age=12.3, health_report=flagged)
    assert r.flags_text == "not measured for 12 s: not a number"
    assert cell(r, "Value") == "not measured" and cell(r, "Margin") == "\u2014"
    assert r.level == severity.ERROR
    healthy = row(joint_limits, "elbow_pivot", 0.2, health_report=flagged)
    assert healthy.level == table_model.LEVEL_OK
