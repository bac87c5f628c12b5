"""The console's joint table and link banner: texts, units and colours from plain data;
its camera image conversion; the rqt perspective shipped for ROS Noetic."""
import ast
import json
import math
import os

import numpy as np
import pytest

from raptor_viz.link import health
from raptor_viz.model import data_files, joints
from raptor_viz.console import image, table_model
from raptor_viz.console.table_model import HealthReport

NOW = 1000.0


@pytest.fixture(scope="module")
def joint_limits():
    return joints.load()


def report(flags=None, link_state=health.LINK_OK, received_at=NOW - 0.05, frame_rate=100.0,
           message="ok on /dev/ttyUSB0: 100 frames/s"):
    flags = flags or {}
    names = list(joints.load())
    return HealthReport(received_at=received_at, link_state=link_state, link_message=message,
                        frame_rate=frame_rate, last_frame_age=0.01, frames=1234, dropped=2,
                        rejected=3,
                        joints={name: (flags.get(name, 0), 0.1, 0.0) for name in names})


def row(joint_limits, name, value, age=0.01, health_report=None):
    sample = None if value is None else (NOW - age, value)
    return table_model.joint_row(name, joint_limits[name], sample, health_report, NOW)


def test_values_inside_limits_in_degrees_with_margin_to_the_nearest(joint_limits):
    r = row(joint_limits, "elbow_pivot", math.radians(100.0), health_report=report())
    assert r.value == pytest.approx(100.0)
    assert r.margin == pytest.approx(20.0)        # the upper limit is 120 deg
    assert r.texts == ("elbow_pivot", "100.0\u00b0", "+20.0\u00b0", "0.01 s", "ok")
    assert r.level == table_model.LEVEL_OK and r.flags == 0 and r.unit == "deg"
    r = row(joint_limits, "shoulder_azimuth", math.radians(-130.0), health_report=report())
    assert r.margin == pytest.approx(5.0)         # the lower limit is -135 deg


def test_a_value_outside_its_limits_flagged_by_health_is_red_and_says_so(joint_limits):
    flagged = report(flags={"elbow_pivot": health.FLAG_OUT_OF_LIMITS | health.FLAG_FROZEN})
    r = row(joint_limits, "elbow_pivot", math.radians(130.0), health_report=flagged)
    assert r.value == pytest.approx(130.0)        # as measured, not clamped
    assert r.margin == pytest.approx(-10.0)
    assert r.texts[2] == "-10.0\u00b0 outside"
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
    assert r.texts[1] == "42.5 mm" and r.texts[2] == "+42.5 mm"
    r = row(joint_limits, "jaw", 0.105, health_report=report())
    assert r.texts[2] == "-5.0 mm outside"
    assert table_model.to_display("jaw", 0.1) == pytest.approx(100.0)
    assert table_model.to_display("wrist_pitch", math.pi) == pytest.approx(180.0)
    np.testing.assert_allclose(table_model.to_display("wrist_pitch", np.array([math.pi / 2])),
                               [90.0])


def test_no_negative_zero_and_no_sign_at_a_limit(joint_limits):
    assert row(joint_limits, "wrist_pitch", -1e-9, health_report=report()).texts[1] == "0.0\u00b0"
    at_limit = row(joint_limits, "elbow_pivot", -1e-5, health_report=report())  # noise
    assert at_limit.texts[2] == "0.0\u00b0"
    assert at_limit.level == table_model.LEVEL_OK


def test_a_stale_sample_is_shown_with_its_age(joint_limits):
    r = row(joint_limits, "wrist_pitch", 0.2, age=3.25, health_report=report())
    assert r.age == pytest.approx(3.25)
    assert r.texts[3] == "3.25 s"
    assert "no sample for 3.25 s" in r.flags_text
    assert r.level == table_model.LEVEL_ERROR
    r = row(joint_limits, "wrist_pitch", 0.2, age=42.0, health_report=report())
    assert r.texts[3] == "42 s"
    fresh = row(joint_limits, "wrist_pitch", 0.2, age=0.2, health_report=report())
    assert fresh.level == table_model.LEVEL_OK


def test_no_sample_at_all(joint_limits):
    r = row(joint_limits, "wrist_pitch", None, health_report=report())
    assert r.texts[1:4] == ("\u2014", "\u2014", "never")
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
    assert r.texts[1] == "NaN" and r.flags_text == "not a number"
    assert r.level == table_model.LEVEL_ERROR


def test_rows_cover_every_joint_in_order(joint_limits):
    rows = table_model.joint_rows(joint_limits, {"jaw": (NOW, 0.05)}, report(), NOW)
    assert [r.name for r in rows] == list(joint_limits)
    assert len(rows) == 7
    assert rows[-1].texts[1] == "50.0 mm"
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


# -- the rqt perspective for ROS Noetic (config/raptor.perspective) --------------------

def test_the_rqt_perspective_is_valid_json_with_rviz_and_the_joint_plot():
    with open(os.path.join(data_files.package_dir(), "config", "raptor.perspective"),
              encoding="utf-8") as stream:
        perspective = json.load(stream)
    manager = perspective["groups"]["pluginmanager"]
    running = ast.literal_eval(manager["keys"]["running-plugins"]["repr"])
    assert running == {"rqt_rviz/RViz": [1], "rqt_plot/Plot": [1]}
    settings = {name: {key: ast.literal_eval(value["repr"])
                       for key, value in group["groups"]["plugin"]["keys"].items()}
                for name, group in manager["groups"].items()}
    assert settings["plugin__rqt_rviz__RViz__1"]["rviz_config_file"].endswith(
        "/raptor_viz/rviz/raptor.rviz")
    plot = settings["plugin__rqt_plot__Plot__1"]
    assert plot["topics"] == ["/joint_states/position[%d]" % i for i in range(7)]
    assert plot["autoscroll"] is True
