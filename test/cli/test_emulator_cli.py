"""raptor_emulator's options: every bad one is one line naming it, exit status 2, no
traceback, before anything runs; --link and --log-commands never delete or overwrite a
file that is not the emulator's own."""
import os
import subprocess
import sys

import pytest

from raptor_viz.cli import emulator as emulator_cli

ARABIC_INDIC_100 = "\u0661\u0660\u0660"


def refusal(argv, capsys):
    """The one error line of parse_args(argv), which must exit with status 2."""
    with pytest.raises(SystemExit) as exit_:
        emulator_cli.parse_args(argv)
    assert exit_.value.code == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert captured.out == "" and len(lines) == 1, captured.err
    assert lines[0].startswith("raptor_emulator: error: "), lines
    return lines[0]


@pytest.mark.parametrize("argv, words", [
    (["--rate", "0"], ["--rate", "> 0"]),
    (["--rate", "-5"], ["--rate", "> 0"]),
    (["--rate", "nan"], ["--rate", "'nan' is not a number"]),
    (["--rate", "inf"], ["--rate", "'inf' is not a number"]),
    (["--rate", "1e999"], ["--rate", "not a finite number"]),
    (["--rate", "1_0"], ["--rate", "'1_0' is not a number"]),
    (["--rate", ARABIC_INDIC_100], ["--rate", "is not a number"]),
    (["--rate", "1,5"], ["--rate", "'1,5' is not a number"]),
    (["--motion", "dance"], ["--motion", "unknown motion 'dance'"]),
    (["--motion", "sweep:jaw"], ["--motion", "unknown motion 'sweep:jaw'"]),
    (["--fault", "bogus"], ["--fault", "bad fault 'bogus'"]),
    (["--fault", "freeze@1:jaw"], ["--fault", "needs +DURATION"]),
    (["--fault", "freeze@1.2.3+1:jaw"], ["--fault", "bad fault"]),
    (["--fault", "freeze@\u0661+1:jaw"], ["--fault", "bad fault"]),
    (["--fault", "close@1+1:jaw"], ["--fault", "takes no joint"]),
    (["--fault", "nan@1+1:knee"], ["--fault", "unknown joint 'knee'"]),
    (["--faults", "close@1+1 bogus"], ["--faults", "bad fault 'bogus'"]),
    (["--sensor", "ideal"], ["--sensor", "invalid choice"]),
    (["--miscalibration", "jaw:1:1_0:0"], ["--miscalibration", "jaw:1:1_0:0"]),
    (["--miscalibration", "jaw:1:\u0661:0"], ["--miscalibration", "must be numbers"]),
    (["--lag", "-1"], ["--lag", ">= 0"]),
    (["--lag", "nan"], ["--lag", "not a number"]),
    (["--duration", "-1"], ["--duration", ">= 0"]),
    (["--seed", "1_0"], ["--seed", "not a whole number"]),
    (["--seed", "\u0661"], ["--seed", "not a whole number"]),
    (["--command-rate", "0"], ["--command-rate", "> 0"]),
    (["--port", "/dev/null", "--baud", "0"], ["--baud", "> 0"]),
    (["--port", "/dev/null", "--baud", "abc"], ["--baud", "not a whole number"]),
    (["--baud", "115200"], ["--baud", "--port"]),
    (["--port", "/dev/null", "--link", "/tmp/raptor_x"], ["--link", "--port"]),
    (["--log-commands", "/nowhere/log.jsonl"], ["--log-commands", "/nowhere: no such directory"]),
    (["--link", "/nowhere/pty"], ["--link", "/nowhere: no such directory"]),
])
def test_a_bad_option_is_one_line_naming_it(argv, words, capsys):
    line = refusal(argv, capsys)
    for word in words:
        assert word in line, line


def test_numbers_are_read_as_typed_not_by_the_locale():
    args = emulator_cli.parse_args(["--rate", "2.5e2", "--lag", ".25", "--seed", "-3"])
    assert (args.rate, args.lag, args.seed) == (250.0, 0.25, -3)


# -- never delete or overwrite a file that is not the emulator's --------------------------

def user_files(tmp_path):
    """A regular file, a directory and a symlink to a user's file, each with content."""
    regular = tmp_path / "notes.txt"
    regular.write_text("the user's notes\n")
    folder = tmp_path / "folder"
    folder.mkdir()
    (folder / "inside.txt").write_text("kept\n")
    link = tmp_path / "to_notes"
    os.symlink(regular, link)
    return {"regular file": regular, "directory": folder, "link to a user's file": link}


@pytest.mark.parametrize("kind", ["regular file", "directory", "link to a user's file"])
def test_link_onto_an_existing_file_is_refused_and_the_file_kept(kind, tmp_path, capsys):
    path = user_files(tmp_path)[kind]
    before = sorted((str(p), p.is_symlink(), p.read_text() if p.is_file() else None)
                    for p in tmp_path.rglob("*"))
    line = refusal(["--link", str(path)], capsys)
    assert "--link" in line and "refusing to replace it" in line and str(path) in line
    after = sorted((str(p), p.is_symlink(), p.read_text() if p.is_file() else None)
                   for p in tmp_path.rglob("*"))
    assert after == before


def test_the_link_s_temporary_name_is_not_deleted_either(tmp_path, capsys):
    """The pty writer replaces the link through PATH.new: a user's PATH.new is kept."""
    (tmp_path / "pty.new").write_text("the user's\n")
    line = refusal(["--link", str(tmp_path / "pty")], capsys)
    assert "pty.new exists" in line
    assert (tmp_path / "pty.new").read_text() == "the user's\n"


def test_log_commands_onto_an_existing_file_is_refused(tmp_path, capsys):
    for name in ("log.jsonl", "other.jsonl.part"):
        (tmp_path / name).write_text("the user's\n")
    assert "log.jsonl exists" in refusal(["--log-commands", str(tmp_path / "log.jsonl")], capsys)
    assert "other.jsonl.part exists" in refusal(
        ["--log-commands", str(tmp_path / "other.jsonl")], capsys)
    assert {p.read_text() for p in tmp_path.iterdir()} == {"the user's\n"}


def run_emulator(*argv, timeout=30):
    return subprocess.run([sys.executable, "-c", "import sys; from raptor_viz.cli import "
                           "emulator; sys.exit(emulator.main())"] + list(argv),
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout,
                          check=False)


def test_a_stale_pty_link_of_a_killed_run_is_replaced_and_removed_at_the_end(tmp_path):
    """A symlink into /dev/pts/ is what a killed emulator leaves: it is taken over, and on
    exit the emulator removes its own link and nothing else."""
    link = tmp_path / "pty"
    os.symlink("/dev/pts/999999", link)
    neighbour = tmp_path / "notes.txt"
    neighbour.write_text("kept\n")
    seen = tmp_path / "seen"
    result = run_emulator("--rate", "50", "--duration", "0.3", "--link", str(link),
                          "--log-commands", str(seen))
    assert result.returncode == 0, result.stderr
    printed = result.stdout.decode()
    assert "(link %s)" % link in printed
    assert not os.path.lexists(link)                     # its own link, removed
    assert neighbour.read_text() == "kept\n" and seen.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt", "seen"]


def test_a_port_that_cannot_be_opened_is_one_line_and_status_2(tmp_path):
    result = run_emulator("--port", str(tmp_path / "ttyNothing"), "--duration", "0.1")
    assert result.returncode == 2
    lines = result.stderr.decode().strip().splitlines()
    assert len(lines) == 1
    assert lines[0].startswith("raptor_emulator: %s" % (tmp_path / "ttyNothing"))
    assert result.stdout == b""


def test_the_command_itself_refuses_in_one_line_without_a_traceback():
    result = run_emulator("--rate", "0")
    assert result.returncode == 2 and result.stdout == b""
    assert result.stderr.decode().splitlines() == [
        "raptor_emulator: error: argument --rate: must be a number > 0, not '0' "
        "(raptor_emulator -h: the options)"]


def test_two_pose_faults_that_overlap_are_one_line_not_a_traceback(capsys):
    """Each fault parses alone; together they would drive the arm two ways at once."""
    from raptor_viz.cli import emulator as emulator_cli
    code = emulator_cli.main(["--faults", "vehicle@1+7 self@5+7", "--duration", "1"])
    err = capsys.readouterr().err
    assert code == 2
    assert "overlap" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_help_lists_every_fault_kind_with_the_sizes_the_emulator_uses(capsys):
    """Each kind of emulator.KINDS once, with its syntax; limit and jump say the sizes of
    OVER_LIMIT and JUMP, not numbers of their own."""
    from raptor_viz.sim import emulator
    with pytest.raises(SystemExit) as exit_info:
        emulator_cli.parse_args(["--help"])
    assert exit_info.value.code == 0
    text = capsys.readouterr().out
    listed = [line.split()[0] for line in text.split("faults (")[1].splitlines()[1:]
              if line.startswith("  ") and "@" in line.split()[0]]
    assert sorted(syntax.split("@")[0] for syntax in listed) == sorted(emulator.KINDS)
    for kind in emulator.KINDS_WITH_JOINT:
        assert "%s@T+D:JOINT" % kind in listed
    assert "10 deg (jaw: 20 mm) beyond its upper limit" in text
    assert "stepped by 0.5 rad (jaw: 50 mm)" in text


def test_the_listed_sizes_follow_the_emulator_s_constants(monkeypatch):
    from raptor_viz.sim import emulator
    monkeypatch.setitem(emulator.JUMP, "revolute", 0.25)
    what = dict(emulator.fault_kinds())["jump@T+D:JOINT"]
    assert "0.25 rad" in what
