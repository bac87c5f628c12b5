"""`rosrun raptor_viz raptor_ik`: every solution as JSON, exit 1 with how far out of
reach, exit 2 with one line on bad input; --deg, --from, --batch; locale independent."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

from cli import in_process
from raptor_viz.cli import ik as ik_cli
from raptor_viz.model import kinematics, transforms

TABLE = kinematics.load_dh_table()


def raptor_ik_script(*args, stdin="", env=None):
    """The installed script, through rosrun."""
    return subprocess.run(["rosrun", "raptor_viz", "raptor_ik"] + list(args),
                          input=stdin.encode(), stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, check=False, env=env)


def raptor_ik(*args, stdin=""):
    """Its main() in this process (in_process.py says why)."""
    return in_process.run(ik_cli.main, args, stdin)


def joint_vector(joints):
    return np.array([joints[name] for name in kinematics.ARM_JOINTS])


def test_a_position_prints_solutions_that_reach_it():
    q = np.array([0.3, -0.9, 1.2, 0.4, -0.2, 0.1])
    target = kinematics.forward(q, TABLE)[:3, 3]
    result = raptor_ik_script(*[repr(float(v)) for v in target])
    assert result.returncode == 0, result.stderr
    answer = json.loads(result.stdout)
    assert answer["reachable"] and answer["mode"] == "position"
    for solution in answer["solutions"]:
        reached = kinematics.forward(joint_vector(solution["joints"]), TABLE)[:3, 3]
        assert np.linalg.norm(reached - target) < 1e-6


def reachable_pose():
    """tool0's pose at a joint vector within the limits: position and URDF rpy (rad)."""
    m = kinematics.forward(np.array([0.3, -0.9, 1.2, 0.4, -0.2, 0.1]), TABLE)
    rpy = (math.atan2(m[2, 1], m[2, 2]), -math.asin(m[2, 0]), math.atan2(m[1, 0], m[0, 0]))
    return m[:3, 3], np.array(rpy)


def test_a_full_pose_in_degrees_is_reached_with_its_orientation():
    position, rpy = reachable_pose()
    rpy_deg = np.degrees(rpy)
    result = raptor_ik("--deg", *[repr(float(v)) for v in position],
                       *[repr(float(v)) for v in rpy_deg])
    assert result.returncode == 0, result.stderr
    answer = json.loads(result.stdout)
    assert answer["mode"] == "pose"
    wanted = transforms.rpy_matrix(np.radians(rpy_deg))
    for solution in answer["solutions"]:
        reached = kinematics.forward(joint_vector(solution["joints"]), TABLE)
        assert np.linalg.norm(reached[:3, 3] - position) < 1e-6
        assert transforms.rotation_error(reached[:3, :3], wanted) < 1e-6


def test_from_sets_the_pose_the_solutions_are_ranked_from():
    q = np.array([0.3, -0.9, 1.2, 0.4, -0.2, 0.1])
    target = kinematics.forward(q, TABLE)[:3, 3]
    result = raptor_ik("--from", *[repr(float(v)) for v in q], *[repr(float(v)) for v in target])
    assert result.returncode == 0, result.stderr
    first = json.loads(result.stdout)["solutions"][0]
    assert np.allclose(joint_vector(first["joints"]), q, atol=1e-9)
    assert first["distance_from_current"] < 1e-9
    in_degrees = raptor_ik("--deg", "--from", *[repr(math.degrees(v)) for v in q],
                           *[repr(float(v)) for v in target])
    assert json.loads(in_degrees.stdout)["solutions"][0]["distance_from_current"] < 1e-9


def test_out_of_reach_exits_1_and_says_by_how_much():
    result = raptor_ik("3", "0", "0.3")
    assert result.returncode == 1
    answer = json.loads(result.stdout)
    assert answer["reachable"] is False
    assert answer["unreachable"]["reason"] == "out of reach"
    # 3 m out, 0.12 m above the full reach's height: about 3 - 1.64 m
    assert answer["unreachable"]["distance_m"] == pytest.approx(1.362, abs=0.002)
    assert "elbow_pivot" in answer["unreachable"]["blocking"]


def test_batch_answers_each_line_and_exits_1_if_one_is_unreachable():
    position, rpy = reachable_pose()
    pose = " ".join(repr(float(v)) for v in np.concatenate([position, rpy]))
    lines = "1.2 0 0.3\n\n%s\n3 0 0.3\n" % pose
    result = raptor_ik("--batch", stdin=lines)
    assert result.returncode == 1, result.stderr
    answers = [json.loads(line) for line in result.stdout.decode().splitlines()]
    assert [a["reachable"] for a in answers] == [True, True, False]
    assert [a["mode"] for a in answers] == ["position", "pose", "position"]
    assert raptor_ik("--batch", stdin="1.2 0 0.3\n").returncode == 0


def test_output_does_not_follow_the_locale():
    env = dict(os.environ, LC_ALL="de_DE.UTF-8", LANG="de_DE.UTF-8")
    result = raptor_ik_script("1.2", "0", "0.3", env=env)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["target"] == [1.2, 0.0, 0.3]


@pytest.mark.parametrize("args, stdin, message", [
    (("1", "2"), "", b"expected X Y Z or X Y Z ROLL PITCH YAW, got 2 numbers"),
    (("1", "2", "3", "4"), "", b"got 4 numbers"),
    (("1", "2", "x"), "", b"'x' is not a number"),
    (("1", "2", "nan"), "", b"finite"),
    (("1", "2", "0,5"), "", b"'0,5' is not a number"),
    (("1", "2", "\u0661"), "", b"is not a number"),
    (("--from", "0", "0", "0", "1", "2"), "", b"--from needs 6 joint angles"),
    (("--from", "0", "0", "0", "1", "2", "x", "1", "0", "0"), "", b"--from needs 6 joint"),
    (("--from", "3", "-1", "1", "0", "0", "0", "1", "0", "0"), "",
     b"--from: shoulder_azimuth outside its limits"),
    (("--frm", "1", "2", "3"), "", b"unknown option '--frm'"),
    (("--batch", "1", "2", "3"), "", b"--batch reads standard input"),
    (("--batch",), "1 0 0.3\n1 2\n", b"line 2: expected X Y Z"),
])
def test_bad_input_gives_one_line_error_and_exit_2(args, stdin, message):
    result = raptor_ik(*args, stdin=stdin)
    assert result.returncode == 2
    assert result.stdout == b""
    assert message in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def no_nan_json(text):
    """json.loads that refuses NaN and the infinities (Python's json takes them)."""
    def refuse(constant):
        raise AssertionError("%s in raptor_ik's JSON" % constant)
    return json.loads(text, parse_constant=refuse)


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "1e999", "-1e999", "1e300"])
@pytest.mark.parametrize("axis", range(3))
def test_a_coordinate_not_finite_or_beyond_any_reach_is_one_line_naming_it(axis, value):
    """nan, an infinity (typed, or 1e999 beyond float's range) or 1e300 m: exit 2 with one
    line naming the argument, never a traceback or JSON with NaN in it. -inf is a number
    that is not finite, not an unknown option."""
    args = ["1.2", "0", "0.3"]
    args[axis] = value
    result = raptor_ik(*args)
    assert result.returncode == 2, (result.stdout, result.stderr)
    assert result.stdout == b""
    (line,) = result.stderr.decode().splitlines()
    if value == "1e300":
        assert line.startswith("raptor_ik: arguments: target %s = 1e+300 m: beyond any reach"
                               % "xyz"[axis]), line
    else:
        assert line == "raptor_ik: arguments: %s %r is not a finite number" % (
            "XYZ"[axis], value), line


@pytest.mark.parametrize("args, message", [
    (("1.2", "0", "0.3", "1e999", "0", "0"), "arguments: ROLL '1e999' is not a finite number"),
    (("1.2", "0", "0.3", "0", "-inf", "0"), "arguments: PITCH '-inf' is not a finite number"),
    (("1.2", "0", "0.3", "0", "0", "nan"), "arguments: YAW 'nan' is not a finite number"),
    (("1500", "1500", "0"), "arguments: target 2121 m from base_link: beyond any reach"),
    (("--from", "0", "-1", "1", "0", "0", "-inf", "1.2", "0", "0.3"),
     "--from wrist_rotate '-inf' is not a finite number"),
    (("--from", "nan", "-1", "1", "0", "0", "0", "1.2", "0", "0.3"),
     "--from shoulder_azimuth 'nan' is not a finite number"),
])
def test_an_orientation_a_distance_or_a_from_not_finite_is_one_line(args, message):
    result = raptor_ik(*args)
    assert result.returncode == 2, (result.stdout, result.stderr)
    assert result.stdout == b""
    (line,) = result.stderr.decode().splitlines()
    assert line.startswith("raptor_ik: " + message), line


def test_a_batch_with_a_target_beyond_any_reach_prints_nothing():
    result = raptor_ik("--batch", stdin="1.2 0 0.3\n0 0 -1e300\n")
    assert result.returncode == 2 and result.stdout == b""
    assert result.stderr.startswith(b"raptor_ik: line 2: target z = -1e+300 m: beyond any")


def test_negative_numbers_are_numbers_and_far_targets_still_say_how_far():
    """-1e3 is a coordinate, not an option; 1 km away is within the bound (a thousand arm
    lengths) and answered out of reach, in JSON without NaN."""
    result = raptor_ik("-1e3", "0", "-0.5")
    assert result.returncode == 1, result.stderr
    answer = no_nan_json(result.stdout)
    assert answer["unreachable"]["reason"] == "out of reach"
    assert 998.0 < answer["unreachable"]["distance_m"] < 1000.0
