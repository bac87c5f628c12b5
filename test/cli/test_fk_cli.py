"""`rosrun raptor_viz raptor_fk`: one pose as JSON, batches as JSON lines, exit 2 on bad input."""
import json
import math
import subprocess

import numpy as np
import pytest

from cli import in_process
from raptor_viz.cli import fk as fk_cli
from raptor_viz.model import kinematics


def raptor_fk_script(*args, stdin=""):
    """The installed script, through rosrun."""
    return subprocess.run(["rosrun", "raptor_viz", "raptor_fk"] + list(args),
                          input=stdin.encode(), stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, check=False)


def raptor_fk(*args, stdin=""):
    """Its main() in this process (in_process.py says why)."""
    return in_process.run(fk_cli.main, args, stdin)


def test_prints_tool0_in_base_link_as_json():
    result = raptor_fk_script("0.1", "-0.5", "1.2", "0.3", "-0.4", "2.0")
    assert result.returncode == 0, result.stderr
    pose = json.loads(result.stdout)
    assert (pose["frame"], pose["child"]) == ("base_link", "tool0")
    expected = kinematics.forward(np.array([0.1, -0.5, 1.2, 0.3, -0.4, 2.0]),
                                  kinematics.load_dh_table())
    assert np.allclose(pose["matrix"], expected, atol=1e-15)


def test_deg_takes_degrees():
    in_degrees = json.loads(raptor_fk("--deg", "10", "-20", "30", "40", "50", "60").stdout)
    radians = [str(math.radians(v)) for v in (10, -20, 30, 40, 50, 60)]
    assert np.allclose(in_degrees["matrix"], json.loads(raptor_fk(*radians).stdout)["matrix"])


def test_batch_writes_one_json_line_per_input_line():
    rows = np.random.default_rng(0).uniform(-1, 1, (1000, 6))
    text = "\n".join(" ".join(repr(v) for v in row) for row in rows) + "\n"
    result = raptor_fk("--batch", stdin=text)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.decode().splitlines()
    assert len(lines) == 1000
    expected = kinematics.forward(rows, kinematics.load_dh_table())
    assert np.allclose([json.loads(line)["matrix"] for line in lines], expected)


@pytest.mark.parametrize("args, stdin, message", [
    (("1", "2", "3"), "", b"expected 6 joint angles, got 3"),
    (("1", "2", "3", "4", "5", "x"), "", b"'x' is not a number"),
    (("1", "2", "3", "4", "5", "nan"), "", b"finite"),
    (("-inf", "2", "3", "4", "5", "6"), "", b"finite numbers, not '-inf'"),   # not an option
    (("--deg", "1", "-nan", "3", "4", "5", "6"), "", b"finite numbers, not '-nan'"),
    (("1", "2", "3", "4", "5", "0,5"), "", b"'0,5' is not a number"),
    (("1", "2", "3", "4", "5", "1_0"), "", b"'1_0' is not a number"),
    (("1", "2", "3", "4", "5", "\u0661"), "", b"is not a number"),   # Arabic-Indic one
    (("--batch",), "0 0 0 0 0 0\n1 2 3 4 5\n", b"line 2: expected 6 joint angles, got 5"),
])
def test_bad_input_gives_one_line_error_and_exit_2(args, stdin, message):
    result = raptor_fk(*args, stdin=stdin)
    assert result.returncode == 2
    assert result.stdout == b""
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_negative_angles_with_an_exponent_are_angles_not_options():
    result = raptor_fk("0", "-1e-3", "0", "0", "0", "0")
    assert result.returncode == 0, result.stderr
    expected = kinematics.forward(np.array([0, -1e-3, 0, 0, 0, 0]), kinematics.load_dh_table())
    assert np.allclose(json.loads(result.stdout)["matrix"], expected)
    result = raptor_fk("--deg", "-.5", "-75", "120", "45", "0", "-1E+1")
    assert result.returncode == 0, result.stderr
