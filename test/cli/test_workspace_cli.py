"""`rosrun raptor_viz raptor_workspace`: the key numbers as JSON, the plot into a new file
only."""
import json
import math
import subprocess

import pytest

from cli import in_process
from raptor_viz.cli import workspace as workspace_cli
from raptor_viz.reach import workspace
from sweeps import samples

#: The picture's section in make test: elevation and elbow in 2 deg steps (1.7 million
#: samples, 1 s) instead of workspace.SECTION_STEPS's 1 deg (6.6 million, 7 to 10 s;
#: make test-long): only how fine the picture is changes, not what is printed or written.
PLOT_STEPS = samples(tuple(math.radians(deg) for deg in (2.0, 2.0, 5.0, 20.0)),
                     workspace.SECTION_STEPS)


def raptor_workspace(*args):
    return subprocess.run(["rosrun", "raptor_viz", "raptor_workspace"] + list(args),
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)


def test_prints_the_key_numbers_and_draws_the_section(tmp_path, monkeypatch):
    """main() in this process (cli/in_process.py), with the section sampled at PLOT_STEPS;
    the next test runs the installed script through rosrun. The Noetic check's venv has
    no matplotlib (tools/requirements-noetic.txt): there it is skipped."""
    pytest.importorskip("matplotlib")
    sample = workspace.Section.sample
    monkeypatch.setattr(workspace.Section, "sample",
                        lambda section, steps=PLOT_STEPS, **kw: sample(section, steps, **kw))
    path = tmp_path / "section.png"
    result = in_process.run(workspace_cli.main, ["--plot", str(path)])
    assert result.returncode == 0, result.stderr
    numbers = json.loads(result.stdout)
    assert numbers["max_horizontal_reach_m"] == pytest.approx(1.64, abs=1e-4)
    assert numbers["max_reach_at_deg"]["elbow_pivot"] == pytest.approx(120.0)
    assert numbers["lowest_point_m"] < 0 < numbers["max_height_m"]
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not (tmp_path / "section.png.part").exists()


def test_an_existing_file_is_refused_and_kept(tmp_path):
    path = tmp_path / "mine.png"
    path.write_bytes(b"a user's file")
    result = raptor_workspace("--plot", str(path))
    assert result.returncode == 2
    assert b"exists: refusing to overwrite it" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert path.read_bytes() == b"a user's file"
