"""The calibration's maths and refusals (raptor_viz.link.calibration), from synthetic
readings of an arm with a known miscalibration: raw = (q - offset) / (sign * scale),
the inverse of what serial.yaml's calibration does."""
import collections
import math
import random

import pytest
import yaml

from raptor_viz.link import calibration as calib
from raptor_viz.link import protocol, settings
from raptor_viz.model import data_files, joints

REGISTRY = joints.load()
NAMES = REGISTRY.names
IDENTITY = [settings.Calibration(1, 1.0, 0.0)] * len(NAMES)
Frame = collections.namedtuple("Frame", "positions status")
NOISE = {"revolute": 2e-5, "prismatic": 2e-6}     # the emulator's sensor noise


def joint_of_kind(kind, index=0):
    return REGISTRY[REGISTRY.of_kind(kind)[index]]


ELBOW = REGISTRY["elbow_pivot"]
AZIMUTH = REGISTRY["shoulder_azimuth"]
ELEVATION = REGISTRY["shoulder_elevation"]
JAW = joint_of_kind("prismatic")


def miscalibration():
    """The arm's true calibration, which the file does not know yet: azimuth offset
    +7.3 deg, elevation sign -1, elbow scale 1.02 and offset -3 deg, jaw offset +4 mm,
    wrist pitch sign -1 and offset -1.5 deg."""
    truth = list(IDENTITY)
    truth[AZIMUTH.index] = settings.Calibration(1, 1.0, math.radians(7.3))
    truth[ELEVATION.index] = settings.Calibration(-1, 1.0, 0.0)
    truth[ELBOW.index] = settings.Calibration(1, 1.02, math.radians(-3.0))
    truth[REGISTRY.index("wrist_pitch")] = settings.Calibration(-1, 1.0, math.radians(-1.5))
    truth[JAW.index] = settings.Calibration(1, 1.0, 0.004)
    return truth


def raw_of(q, truth):
    return [(v - c.offset) / (c.sign * c.scale) for v, c in zip(q, truth)]


def frames(q, truth, count=100, seed=0, noise=NOISE, drift=None, status=None):
    """`count` frames of the arm held at q (SI); drift: {index: per-frame step in SI}."""
    rng = random.Random(seed)
    result = []
    for k in range(count):
        held = list(q)
        for index, step in (drift or {}).items():
            held[index] += step * k
        noisy = [v + rng.gauss(0.0, noise[j.kind]) for v, j in zip(held, REGISTRY.values())]
        result.append(Frame(tuple(raw_of(noisy, truth)), tuple(status or (0,) * len(NAMES))))
    return result


def zero_q():
    return [0.0] * len(NAMES)


def moved(joint, amount):
    q = zero_q()
    q[joint.index] = amount
    return q


def direction_of(joint):
    """Independently of the code: into the range from zero."""
    return 1 if joint.upper > 0 else -1


def amount_for(joint, factor=1.0):
    return direction_of(joint) * factor * (math.radians(10.0) if joint.kind == "revolute"
                                           else 0.015)


def measure(label, q, truth, old=IDENTITY, **kwargs):
    return calib.measure(label, frames(q, truth, **kwargs), REGISTRY, old)


def all_trials(truth, factors=(1.0, 1.4), old=IDENTITY):
    return {j.name: [measure("trial", moved(j, amount_for(j, f)), truth, old, seed=n + 1)
                     for n, f in enumerate(factors)] for j in REGISTRY.values()}


def max_error(found, truth, joint):
    """The largest |q_found - q| over the joint's range: what a node calibrated with
    `found` would show wrong."""
    worst = 0.0
    for k in range(101):
        q = joint.lower + (joint.upper - joint.lower) * k / 100.0
        raw = raw_of([q], [truth[joint.index]])[0]
        worst = max(worst, abs(settings.apply([found[joint.index]], [raw])[0] - q))
    return worst


def tolerance(joint):
    return math.radians(0.1) if joint.kind == "revolute" else 0.0001


def test_offsets_signs_and_the_known_scale_are_recovered():
    truth = miscalibration()
    zero = measure("zero", zero_q(), truth)
    known = {ELBOW.name: (math.radians(90.0), measure("known", moved(ELBOW, math.radians(90)),
                                                     truth, seed=9))}
    result = calib.solve(REGISTRY, IDENTITY, zero, all_trials(truth), known)
    for joint in REGISTRY.values():
        found, true = result.calibration[joint.index], truth[joint.index]
        assert found.sign == true.sign, joint.name
        assert abs(found.offset - true.offset) < tolerance(joint) / 10, joint.name
        assert abs(found.scale - true.scale) < 1e-4, joint.name
        assert max_error(result.calibration, truth, joint) < tolerance(joint), joint.name
    assert result.warnings == []


def test_without_a_known_pose_the_files_scale_is_kept():
    truth = miscalibration()
    old = list(IDENTITY)
    old[ELBOW.index] = settings.Calibration(1, 1.02, 0.0)
    zero = measure("zero", zero_q(), truth, old)
    result = calib.solve(REGISTRY, old, zero, all_trials(truth, old=old))
    assert result.calibration[ELBOW.index].scale == 1.02
    assert abs(result.calibration[ELBOW.index].offset - math.radians(-3.0)) < 1e-5


def test_the_offset_uses_the_new_sign_and_scale():
    """offset = 0 - sign * scale * raw_zero, with the sign found and the scale measured
    (a formula with the old sign or scale misses by 2 * offset, or by scale error)."""
    truth = list(IDENTITY)
    truth[ELEVATION.index] = settings.Calibration(-1, 1.0, math.radians(5.0))
    truth[ELBOW.index] = settings.Calibration(1, 1.2, math.radians(20.0))
    zero = measure("zero", zero_q(), truth)
    known = {ELBOW.name: (math.radians(90.0), measure("known", moved(ELBOW, math.radians(90)),
                                                     truth))}
    result = calib.solve(REGISTRY, IDENTITY, zero, all_trials(truth), known)
    assert result.calibration[ELEVATION.index].sign == -1
    assert abs(result.calibration[ELEVATION.index].offset - math.radians(5.0)) < 1e-5
    assert abs(result.calibration[ELBOW.index].scale - 1.2) < 1e-5
    assert abs(result.calibration[ELBOW.index].offset - math.radians(20.0)) < 1e-5


def test_a_known_pose_on_the_negative_side_gives_the_same_scale():
    truth = list(IDENTITY)
    truth[ELEVATION.index] = settings.Calibration(-1, 0.95, 0.0)
    zero = measure("zero", zero_q(), truth)
    pose = measure("known", moved(ELEVATION, math.radians(-60.0)), truth)
    scale = calib.scale_from_known(ELEVATION, IDENTITY[0], zero, pose, math.radians(-60.0), -1)
    assert abs(scale - 0.95) < 1e-5


def test_changes_show_old_and_new_in_display_units():
    truth = miscalibration()
    zero = measure("zero", zero_q(), truth)
    result = calib.solve(REGISTRY, IDENTITY, zero, all_trials(truth))
    lines = calib.summary_lines(result, REGISTRY)
    row = {line.split()[0]: line for line in lines[1:]}
    assert "0.00 deg -> +7.30 deg" in row[AZIMUTH.name]      # offset
    assert "-7.30 deg -> 0.00 deg" in row[AZIMUTH.name]       # what the zero pose read
    assert "+1 -> -1" in row[ELEVATION.name]
    assert "0.00 mm -> +4.00 mm" in row[JAW.name]
    assert "-4.00 mm -> 0.00 mm" in row[JAW.name]
    assert row["wrist_yaw"].split()[1:] == ["+1", "1.0000", "0.00", "deg", "0.00", "deg"]
    assert calib.changed(result)
    exact = {"revolute": 0.0, "prismatic": 0.0}
    same = calib.solve(REGISTRY, IDENTITY, measure("zero", zero_q(), IDENTITY, noise=exact),
                       all_trials(IDENTITY))
    assert not calib.changed(same)


# --- refusals ------------------------------------------------------------------------

def test_a_joint_that_did_not_move_is_refused():
    truth = miscalibration()
    zero = measure("zero", zero_q(), truth)
    small = measure("trial", moved(ELBOW, math.radians(1.5)), truth)
    with pytest.raises(calib.Refused, match=r"joint elbow_pivot did not move in trial 1 "
                                            r"\(raw changed by 1\.47 deg"):
        calib.sign_from_trials(ELBOW, IDENTITY[0], zero, [small])
    enough = measure("trial", moved(ELBOW, math.radians(2.5)), truth)
    assert calib.sign_from_trials(ELBOW, IDENTITY[0], zero, [enough]) == 1


def test_a_jaw_that_did_not_open_is_refused_in_its_own_unit():
    zero = measure("zero", zero_q(), IDENTITY)
    small = measure("trial", moved(JAW, 0.001), IDENTITY)
    with pytest.raises(calib.Refused, match=r"jaw did not move .*1\.00 mm.*2\.00 mm"):
        calib.sign_from_trials(JAW, IDENTITY[0], zero, [small])


def test_a_move_within_twenty_times_the_noise_is_refused():
    """Noisy readings (accepted as steady with a wider limit) need a larger move."""
    wide = {"revolute": math.radians(10.0), "prismatic": 0.01}
    noisy = {"revolute": math.radians(0.2), "prismatic": 2e-6}

    def pose(q, seed):
        return calib.measure("p", frames(q, IDENTITY, 400, seed, noise=noisy), REGISTRY,
                             IDENTITY, max_spread=wide)
    zero = pose(zero_q(), 1)
    with pytest.raises(calib.Refused, match="did not move"):
        calib.sign_from_trials(ELBOW, IDENTITY[0], zero, [pose(moved(ELBOW, math.radians(3)), 2)])
    assert calib.sign_from_trials(ELBOW, IDENTITY[0], zero,
                                  [pose(moved(ELBOW, math.radians(6)), 3)]) == 1


def test_a_sign_that_flips_between_trials_is_refused():
    truth = miscalibration()
    zero = measure("zero", zero_q(), truth)
    joint = REGISTRY["wrist_pitch"]
    trials = [measure("trial", moved(joint, amount_for(joint)), truth),
              measure("trial", moved(joint, -amount_for(joint)), truth)]
    with pytest.raises(calib.Refused, match="sign of wrist_pitch flips between trials"):
        calib.sign_from_trials(joint, IDENTITY[0], zero, trials)
    with pytest.raises(calib.Refused, match="flips"):
        calib.solve(REGISTRY, IDENTITY, zero, dict(all_trials(truth), wrist_pitch=trials))


def test_a_pose_that_was_not_held_still_is_refused():
    step = math.radians(0.3) / 100       # 0.3 deg over the sample
    with pytest.raises(calib.Refused, match=r"zero pose: the readings are not steady.*"
                                            r"wrist_yaw by 0\.30 deg"):
        calib.measure("zero pose", frames(zero_q(), IDENTITY,
                                          drift={REGISTRY.index("wrist_yaw"): step}),
                      REGISTRY, IDENTITY)
    slow = math.radians(0.05) / 100
    calib.measure("zero pose", frames(zero_q(), IDENTITY,
                                      drift={REGISTRY.index("wrist_yaw"): slow}),
                  REGISTRY, IDENTITY)


def test_a_jaw_that_creeps_is_refused():
    with pytest.raises(calib.Refused, match=r"jaw by 0\.50 mm"):
        calib.measure("zero pose", frames(zero_q(), IDENTITY, drift={JAW.index: 5e-6}),
                      REGISTRY, IDENTITY)


def test_sensor_faults_nan_and_too_few_frames_are_refused():
    faulty = [0] * len(NAMES)
    faulty[ELBOW.index] = protocol.STATUS_SENSOR_FAULT
    with pytest.raises(calib.Refused, match="elbow_pivot reported a sensor fault in 100"):
        calib.measure("zero", frames(zero_q(), IDENTITY, status=faulty), REGISTRY, IDENTITY)
    nan = frames(zero_q(), IDENTITY)
    nan[5] = Frame(tuple(float("nan") if i == JAW.index else v
                         for i, v in enumerate(nan[5].positions)), nan[5].status)
    with pytest.raises(calib.Refused, match="jaw sent NaN"):
        calib.measure("zero", nan, REGISTRY, IDENTITY)
    with pytest.raises(calib.Refused, match="only 5 frames"):
        calib.measure("zero", frames(zero_q(), IDENTITY, count=5), REGISTRY, IDENTITY)


def test_a_known_pose_that_makes_no_sense_is_refused():
    truth = miscalibration()
    zero = measure("zero", zero_q(), truth)
    at_90 = measure("known", moved(ELBOW, math.radians(90.0)), truth)
    entry = IDENTITY[0]
    with pytest.raises(calib.Refused, match="too close to its zero"):
        calib.scale_from_known(ELBOW, entry, zero, at_90, math.radians(5.0), 1)
    with pytest.raises(calib.Refused, match="moved the other way"):
        calib.scale_from_known(ELBOW, entry, zero, at_90, math.radians(-90.0), 1)
    with pytest.raises(calib.Refused, match="scale of 2.0400"):
        calib.scale_from_known(ELBOW, entry, zero, at_90, math.radians(180.0), 1)
    with pytest.raises(calib.Refused, match="did not move to its known pose"):
        calib.scale_from_known(ELBOW, entry, zero, zero, math.radians(90.0), 1)
    assert abs(calib.scale_from_known(ELBOW, entry, zero, at_90, math.radians(90), 1)
               - 1.02) < 1e-5


def test_another_joint_away_from_zero_during_a_trial_is_a_warning():
    truth = IDENTITY
    zero = measure("zero", zero_q(), truth)
    trials = all_trials(truth)
    q = moved(ELBOW, math.radians(10.0))
    q[AZIMUTH.index] = math.radians(5.0)
    trials[ELBOW.name] = [measure("trial", q, truth)]
    result = calib.solve(REGISTRY, IDENTITY, zero, trials)
    assert result.warnings == ["during the trials of elbow_pivot, shoulder_azimuth was "
                               "5.00 deg away from its zero pose: was the right joint "
                               "moved, and shoulder_azimuth put back?"]


def test_each_joint_is_moved_into_its_range():
    for joint in REGISTRY.values():
        direction = calib.trial_direction(joint)
        assert joint.lower <= direction * math.radians(10.0) * (
            joint.kind == "revolute" or 0.01) <= joint.upper, joint.name
    assert calib.trial_direction(ELEVATION) == -1      # its range is -120 .. 0 deg
    assert calib.trial_direction(ELBOW) == 1


def test_directions_are_told_by_the_axis_at_the_zero_pose():
    assert calib.direction_text(AZIMUTH, 1) == (
        "its positive direction, counter-clockwise seen from above (+z)")
    # docs/kinematics.md: elevation turns about -y; negative tilts the arm forward
    assert calib.direction_text(ELEVATION, -1) == (
        "its negative direction, clockwise seen from the right (-y)")
    assert calib.direction_text(JAW, 1) == "its positive direction, %s larger" % (
        JAW.display_name)


# --- serial.yaml's text ---------------------------------------------------------------

def serial_yaml():
    return open(data_files.config_path("serial.yaml"), encoding="utf-8").read()


def test_rewriting_changes_only_the_calibration_lines():
    text = serial_yaml()
    new = miscalibration()
    rewritten = calib.rewrite_calibration(text, NAMES, new)
    before, after = text.splitlines(), rewritten.splitlines()
    assert len(before) == len(after)
    changed_lines = [(a, b) for a, b in zip(before, after) if a != b]
    moved_joints = [n for n, c in zip(NAMES, new) if c != IDENTITY[0]]
    assert sorted(a.split(":")[0].strip() for a, _ in changed_lines) == sorted(moved_joints)
    for old_line, new_line in changed_lines:
        assert new_line[:new_line.index("{")] == old_line[:old_line.index("{")]
    parsed, original = yaml.safe_load(rewritten), yaml.safe_load(text)
    assert settings.calibrations(parsed["serial"], NAMES) == [
        calib.written_values(c) for c in new]
    del parsed["serial"]["calibration"], original["serial"]["calibration"]
    assert parsed == original
    assert abs(calib.written_values(new[AZIMUTH.index]).offset - math.radians(7.3)) < 1e-9


def test_rewriting_keeps_trailing_comments_and_identical_entries():
    text = ("serial:\n  calibration:  # measured\n"
            + "".join("    %s: {sign: 1, scale: 1.0, offset: 0.0}  # %s\n" % (n, n)
                      for n in NAMES) + "  baud: 9600\n")
    new = list(IDENTITY)
    new[JAW.index] = settings.Calibration(-1, 1.0, 0.0125)
    rewritten = calib.rewrite_calibration(text, NAMES, new)
    assert "    jaw: {sign: -1, scale: 1.0, offset: 0.0125}  # jaw\n" in rewritten
    assert rewritten.replace("{sign: -1, scale: 1.0, offset: 0.0125}",
                             "{sign: 1, scale: 1.0, offset: 0.0}") == text
    assert calib.rewrite_calibration(text, NAMES, IDENTITY) == text


@pytest.mark.parametrize("value", [0.0, -0.0, 1e-7, -3.063e-06, 4e-10, 1.02, 0.127410328,
                                   -2.5, 123.456789012])
def test_written_numbers_read_back_as_the_same_floats(value):
    text = calib.entry_text(settings.Calibration(-1, 1.0, value))
    assert "e" not in text.replace("offset", "").replace("scale", "")
    entry = yaml.safe_load("x: " + text)["x"]
    assert isinstance(entry["offset"], float)
    assert entry["offset"] == calib.written_values(settings.Calibration(-1, 1.0, value)).offset
    assert abs(entry["offset"] - value) <= 5e-10


@pytest.mark.parametrize("change, message", [
    (lambda t: t.replace("    jaw:                {sign: 1, scale: 1.0, offset: 0.0}\n", ""),
     "no one-line entry .* for jaw"),
    (lambda t: t.replace("    jaw:                {sign: 1, scale: 1.0, offset: 0.0}\n",
                         "    jaw:\n      sign: 1\n      scale: 1.0\n      offset: 0.0\n"),
     "for jaw"),
    (lambda t: t.replace("{sign: 1, scale: 1.0, offset: 0.0}\n  # Reopening",
                         "{sign: 1, scale: 1.0, offset: 0.0, unit: m}\n  # Reopening"),
     "calibration of jaw has the keys offset, scale, sign, unit"),
    (lambda t: t + "other:\n  calibration:\n", "expected one `calibration:` line, found 2"),
])
def test_a_calibration_block_that_cannot_be_rewritten_is_refused(change, message):
    text = change(serial_yaml())
    assert text != serial_yaml()
    with pytest.raises(calib.ConfigError, match=message):
        calib.rewrite_calibration(text, NAMES, miscalibration())


def test_a_commented_out_calibration_line_is_not_a_second_block():
    text = serial_yaml().replace("serial:\n", "serial:\n  # calibration:\n", 1)
    assert calib.rewrite_calibration(text, NAMES, miscalibration()) != text
