"""The rostests' copies of the .rviz files: only the Frame Rate differs."""
import glob
import os

import pytest
import yaml

from raptor_viz.model import data_files
from raptor_viz_dev import rviz_frame_rate

CONFIGS = sorted(glob.glob(os.path.join(data_files.package_dir(), "rviz", "*.rviz")))


def load(path):
    with open(path) as stream:
        return yaml.safe_load(stream)


@pytest.mark.parametrize("path", CONFIGS, ids=os.path.basename)
def test_the_copy_differs_only_in_its_frame_rate(path, tmp_path, monkeypatch):
    monkeypatch.delenv("RAPTOR_DOC_PICTURES", raising=False)
    copy = rviz_frame_rate.at_frame_rate(path, 7, str(tmp_path))
    original, changed = load(path), load(copy)
    assert changed["Visualization Manager"]["Global Options"]["Frame Rate"] == 7
    changed["Visualization Manager"]["Global Options"]["Frame Rate"] = \
        original["Visualization Manager"]["Global Options"]["Frame Rate"]
    assert changed == original


def test_a_file_without_a_frame_rate_is_refused(tmp_path, monkeypatch):
    monkeypatch.delenv("RAPTOR_DOC_PICTURES", raising=False)
    path = tmp_path / "bare.rviz"
    path.write_text("Visualization Manager:\n  Global Options:\n    Fixed Frame: base_link\n")
    with pytest.raises(ValueError, match="bare.rviz: no .*Frame Rate"):
        rviz_frame_rate.at_frame_rate(str(path), folder=str(tmp_path / "out"))


def test_the_docs_pictures_are_taken_at_the_file_s_own_rate(monkeypatch):
    monkeypatch.setenv("RAPTOR_DOC_PICTURES", "1")
    assert rviz_frame_rate.at_frame_rate(CONFIGS[0]) == CONFIGS[0]
