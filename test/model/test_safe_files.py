"""Files the package writes (model/safe_files.py; the console's self-report, raptor_calibrate's
serial.yaml): never through a link someone planted, never half written, the mode kept."""
import glob
import json
import os
import stat

import pytest

from raptor_viz.console import self_report
from raptor_viz.model import safe_files


def mode(path):
    return stat.S_IMODE(os.lstat(path).st_mode)


def test_a_new_file_is_whole_with_the_umask_mode_and_no_temporary_left(tmp_path):
    path = str(tmp_path / "report.json")
    safe_files.replace_file(path, "{}\n")
    assert open(path).read() == "{}\n"
    assert mode(path) == safe_files.default_mode()
    assert os.listdir(str(tmp_path)) == ["report.json"]


def test_the_replaced_file_keeps_its_mode(tmp_path):
    path = tmp_path / "serial.yaml"
    path.write_text("old\n")
    os.chmod(str(path), 0o600)
    safe_files.replace_file(str(path), b"new\n")
    assert path.read_bytes() == b"new\n" and mode(str(path)) == 0o600


def test_planted_links_at_the_old_temporary_names_are_not_followed(tmp_path):
    """The self-report wrote PATH.tmp and raptor_calibrate PATH.calibrate-PID: a link
    planted there sent the bytes into its target (issue 20). Now neither name is used,
    and a link at the target itself is replaced, not written through."""
    victim = tmp_path / "victim"
    victim.write_text("someone else's\n")
    os.chmod(str(victim), 0o600)
    path = str(tmp_path / "report.json")
    for name in (path + ".tmp", "%s.calibrate-%d" % (path, os.getpid())):
        os.symlink(str(victim), name)
    self_report.write(path, {"rows": []})
    assert json.load(open(path)) == {"rows": []}
    assert victim.read_text() == "someone else's\n" and mode(str(victim)) == 0o600
    planted_at_target = str(tmp_path / "target.json")
    os.symlink(str(victim), planted_at_target)
    safe_files.replace_file(planted_at_target, "mine\n")
    assert not os.path.islink(planted_at_target)
    assert open(planted_at_target).read() == "mine\n"
    assert victim.read_text() == "someone else's\n"


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    path = tmp_path / "serial.yaml"
    path.write_text("old\n")

    def broken(*args):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(os, "fsync", broken)
    with pytest.raises(OSError):
        safe_files.replace_file(str(path), "new\n")
    assert path.read_text() == "old\n"
    assert glob.glob(str(tmp_path / ".*")) == []


def test_a_fifo_or_a_link_to_one_at_the_target_is_replaced_never_opened(tmp_path):
    """Opening a FIFO for writing blocks until a reader comes: a writer that opened the
    target would hang the console's timer or raptor_calibrate. The rename replaces it."""
    fifo = str(tmp_path / "fifo")
    os.mkfifo(fifo)
    link = str(tmp_path / "report.json")
    os.symlink(fifo, link)
    self_report.write(link, {"rows": []})
    safe_files.replace_file(fifo, "mine\n")
    assert json.load(open(link)) == {"rows": []} and not os.path.islink(link)
    assert open(fifo).read() == "mine\n" and stat.S_ISREG(os.lstat(fifo).st_mode)
