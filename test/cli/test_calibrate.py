"""`raptor_calibrate` end to end: a fake arm with a known miscalibration sends frames over
a pty, the real command (scripts/raptor_calibrate, a subprocess) is driven through its
prompts, and the serial.yaml it writes (a tmp copy) must give back the true joint
values; readings it must refuse leave the file alone.

The fake arm sends raw = (q - offset) / (sign * scale) per joint, the values that a node
calibrated with (sign, scale, offset) turns back into q: what the emulator's
--miscalibration will do."""
import math
import os
import queue
import random
import re
import subprocess
import sys
import threading
import time

import pytest
import serial
import yaml

from conftest import PACKAGE_DIR
from raptor_viz.cli import calibrate
from raptor_viz.link import port_writer, protocol, settings
from raptor_viz.model import data_files, joints
from raptor_viz.sim import emulator

REGISTRY = joints.load()
NAMES = REGISTRY.names
SCRIPT = os.path.join(PACKAGE_DIR, "scripts", "raptor_calibrate")
IDENTITY = settings.Calibration(1, 1.0, 0.0)
ELBOW = REGISTRY["elbow_pivot"]
JAW = REGISTRY[REGISTRY.of_kind("prismatic")[0]]
#: The fake arm's frames per second: each pose's SAMPLES frames take 40 ms to arrive (at
#: 200/s they took 0.2 s, 3.2 s of waiting for the 16 poses of a full calibration).
RATE = 1000.0
SAMPLES = 40
TIMEOUT_S = 60.0


def miscalibration():
    """Azimuth offset +7.3 deg, elevation sign -1, elbow scale 1.02 and offset -3 deg,
    wrist pitch offset -1.5 deg, jaw offset +4 mm."""
    truth = [IDENTITY] * len(NAMES)
    truth[REGISTRY.index("shoulder_azimuth")] = settings.Calibration(1, 1.0, math.radians(7.3))
    truth[REGISTRY.index("shoulder_elevation")] = settings.Calibration(-1, 1.0, 0.0)
    truth[ELBOW.index] = settings.Calibration(1, 1.02, math.radians(-3.0))
    truth[REGISTRY.index("wrist_pitch")] = settings.Calibration(1, 1.0, math.radians(-1.5))
    truth[JAW.index] = settings.Calibration(1, 1.0, 0.004)
    return truth


class FakeArm(object):
    """Frames at RATE over a pty from the pose it is told to hold, with sensor noise;
    optionally one joint drifting (an arm that is not held still)."""

    def __init__(self, link, truth, drift=None, seed=0, raw=None):
        """raw(q): the values sent for q; by default through `truth` inverted."""
        self.output = port_writer.PtyOutput(link)
        self.truth, self.drift = truth, drift or {}
        self.raw = raw or (lambda q: [(v - c.offset) / (c.sign * c.scale)
                                      for v, c in zip(q, truth)])
        self.random = random.Random(seed)
        self.pose = [0.0] * len(NAMES)
        self.lock = threading.Lock()
        self.written = 0
        self.stopped = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        start, k = time.monotonic(), 0
        while not self.stopped.is_set():
            with self.lock:
                q = list(self.pose)
            for index, speed in self.drift.items():
                q[index] += speed * k / RATE
            q = [v + self.random.gauss(0.0, 2e-5 if j.kind == "revolute" else 2e-6)
                 for v, j in zip(q, REGISTRY.values())]
            self.output.write(protocol.encode_telemetry(k % 65536, int(k * 1e6 / RATE),
                                                        self.raw(q)))
            with self.lock:
                self.written += 1
            k += 1
            delay = start + k / RATE - time.monotonic()
            if delay > 0:
                time.sleep(delay)

    def hold(self, q):
        """Moves to q and returns once frames of q are on the line."""
        with self.lock:
            self.pose = list(q)
            target = self.written + 2
        while True:
            with self.lock:
                if self.written >= target:
                    return
            time.sleep(0.002)

    def close(self):
        self.stopped.set()
        self.thread.join()
        self.output.close()


@pytest.fixture
def config(tmp_path):
    path = tmp_path / "serial.yaml"
    path.write_bytes(open(data_files.config_path("serial.yaml"), "rb").read())
    return path


@pytest.fixture
def arm_factory(tmp_path):
    arms = []

    def make(truth=None, drift=None, raw=None):
        arms.append(FakeArm(str(tmp_path / "raptor"), truth or miscalibration(), drift,
                            raw=raw))
        return arms[-1]
    yield make
    for arm in arms:
        arm.close()


def zero():
    return [0.0] * len(NAMES)


def trial_pose(joint, number):
    """The joint moved into its range from zero: 10 deg (jaw 15 mm), more in trial 2."""
    direction = 1 if joint.upper > 0 else -1
    size = math.radians(10.0) if joint.kind == "revolute" else 0.015
    q = zero()
    q[joint.index] = direction * size * (1.0 + 0.3 * (number - 1))
    return q


def normal_pose(kind, name, number):
    if kind == "zero":
        return zero()
    if kind == "trial":
        return trial_pose(REGISTRY[name], number)
    q = zero()
    q[ELBOW.index] = math.radians(90.0)
    return q


STEP = re.compile(r"^Step (\d+)/(\d+): (.*)$")


def step_kind(text):
    """What a prompt asks for: ('zero', None, 0), ('trial', joint, n), ('known', joint, 0)."""
    if text.startswith("Put the arm in the zero pose"):
        return "zero", None, 0
    trial = re.search(r"[Mm]ove (\w+) by about .* \(trial (\d+) of \d+\)", text)
    if trial:
        return "trial", trial.group(1), int(trial.group(2))
    known = re.search(r"[Pp]ut (\w+) at ", text)
    assert known, text
    return "known", known.group(1), 0


def drive(arm, args, pose=normal_pose, write_answer="y"):
    """Runs raptor_calibrate, answering each step once the arm holds what it asks for.
    Returns (exit status, stdout, stderr, the steps seen)."""
    process = subprocess.Popen([sys.executable, SCRIPT] + [str(a) for a in args],
                               stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put(line) for line in process.stdout] + [
        lines.put(None)], daemon=True).start()
    out, steps, deadline = [], [], time.monotonic() + TIMEOUT_S
    try:
        while True:
            line = lines.get(timeout=max(0.1, deadline - time.monotonic()))
            if line is None:
                break
            out.append(line)
            step = STEP.match(line.rstrip("\n"))
            if step:
                kind, name, number = step_kind(step.group(3))
                steps.append((kind, name, number))
                arm.hold(pose(kind, name, number))
                process.stdin.write("\n")
                process.stdin.flush()
            elif line.startswith("Write this calibration"):
                process.stdin.write(write_answer + "\n")
                process.stdin.flush()
        process.wait(timeout=10)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    return process.returncode, "".join(out), process.stderr.read(), steps


def common_args(arm, config):
    return ["--port", arm.output.link, "--config", config, "--samples", SAMPLES]


def backups(config):
    folder = os.path.dirname(str(config))
    return sorted(n for n in os.listdir(folder) if n.startswith("serial.yaml.bak-"))


def max_error(found, truth, joint):
    """The largest |q shown - q| over the joint's range for a node calibrated with found."""
    worst = 0.0
    for k in range(121):
        q = joint.lower + (joint.upper - joint.lower) * k / 120.0
        raw = (q - truth.offset) / (truth.sign * truth.scale)
        worst = max(worst, abs(settings.apply([found], [raw])[0] - q))
    return worst


def emulator_raw(truth):
    """The emulator's own raw values for q under the miscalibration `truth` (in-process
    raptor_viz.sim.emulator.Emulator(..., miscalibration=...)); skips if it has none."""
    try:
        plan = emulator.Emulator(RATE, "chapter6", REGISTRY, miscalibration=truth)
    except TypeError:
        pytest.skip("raptor_viz.sim.emulator.Emulator takes no miscalibration yet")
    return plan.raw


@pytest.mark.parametrize("source", ["fake", "emulator"])
def test_a_known_miscalibration_is_recovered_and_written_with_a_backup(arm_factory, config,
                                                                        source):
    """source: the test's own inverse calibration, or the emulator's."""
    original = config.read_bytes()
    raw = emulator_raw(miscalibration()) if source == "emulator" else None
    arm = arm_factory(raw=raw)
    status, out, err, steps = drive(arm, common_args(arm, config)
                                    + ["--known", "elbow_pivot=90"])
    assert status == 0, out + err
    assert [s[0] for s in steps] == ["zero"] + ["trial"] * 2 * len(NAMES) + ["known"]
    assert [s[1] for s in steps if s[0] == "trial"][::2] == list(NAMES)
    # the file now turns the arm's raw values into the true joint values
    found = settings.calibrations(yaml.safe_load(config.read_text())["serial"], NAMES)
    truth = miscalibration()
    report = []
    for joint in REGISTRY.values():
        f, t = found[joint.index], truth[joint.index]
        error = max_error(f, t, joint)
        report.append("%s %s" % (joint.name, joint.format(error, digits=4, ascii_only=True)))
        assert f.sign == t.sign, joint.name
        limit = math.radians(0.1) if joint.kind == "revolute" else 0.0001
        assert abs(f.offset - t.offset) < limit, joint.name
        assert error < limit, (joint.name, report)
    assert abs(found[ELBOW.index].scale - 1.02) < 1e-3
    print("worst error over each joint's range: " + ", ".join(report))
    # the backup is the old file, byte for byte; only calibration lines changed
    assert len(backups(config)) == 1
    assert re.match(r"^serial\.yaml\.bak-\d{8}-\d{6}$", backups(config)[0])
    assert (config.parent / backups(config)[0]).read_bytes() == original
    old_lines, new_lines = original.decode().splitlines(), config.read_text().splitlines()
    assert len(old_lines) == len(new_lines)
    differ = [old for old, new in zip(old_lines, new_lines) if old != new]
    # every joint's offset moves by its noise at least; nothing else changes
    changed_keys = {line.split(":")[0].strip() for line in differ}
    assert {n for n, t in zip(NAMES, truth) if t != IDENTITY} <= changed_keys <= set(NAMES)
    assert all(re.match(r"^    \w+: +\{sign: .*\}$", line) for line in differ), differ
    assert sum(line.lstrip().startswith("#") for line in new_lines) == sum(
        line.lstrip().startswith("#") for line in old_lines)
    old_doc, new_doc = yaml.safe_load(original), yaml.safe_load(config.read_text())
    del old_doc["serial"]["calibration"], new_doc["serial"]["calibration"]
    assert old_doc == new_doc
    # the summary says what changed, in display units
    assert re.search(r"shoulder_azimuth +\+1 +1\.0000 +0\.00 deg -> \+7\.30 deg", out), out
    assert re.search(r"shoulder_elevation +\+1 -> -1", out), out
    assert re.search(r"elbow_pivot .*1\.0000 -> 1\.0200", out), out
    assert re.search(r"jaw .*0\.00 mm -> \+4\.00 mm +-4\.00 mm -> 0\.00 mm", out), out
    assert "Wrote %s" % config in out
    assert re.search(r"reads it as shoulder_azimuth -7\.30 deg, shoulder_elevation 0\.00 deg, "
                     r"elbow_pivot \+2\.94 deg, wrist_pitch \+1\.50 deg, .* jaw -4\.00 mm", out)


def test_a_joint_that_did_not_move_is_refused_and_nothing_written(arm_factory, config):
    original = config.read_bytes()
    arm = arm_factory()

    def wrist_yaw_stuck(kind, name, number):
        return zero() if name == "wrist_yaw" else normal_pose(kind, name, number)
    status, out, err, steps = drive(arm, common_args(arm, config) + ["--yes"],
                                    wrist_yaw_stuck)
    assert status == 1, out + err
    assert "refused: joint wrist_yaw did not move in trial 1" in err
    assert "Nothing written" in err
    assert steps[-1] == ("trial", "wrist_yaw", 1)     # refused at once, at its step
    assert config.read_bytes() == original and backups(config) == []


def test_a_sign_that_flips_between_trials_is_refused(arm_factory, config):
    original = config.read_bytes()
    arm = arm_factory()

    def elbow_back_and_forth(kind, name, number):
        q = normal_pose(kind, name, number)
        if name == "wrist_pitch" and number == 2:
            q[REGISTRY.index(name)] *= -1
        return q
    status, out, err, steps = drive(arm, common_args(arm, config) + ["--yes"],
                                    elbow_back_and_forth)
    assert status == 1, out + err
    assert "refused: sign of wrist_pitch flips between trials" in err
    assert steps[-1] == ("trial", "wrist_pitch", 2)
    assert config.read_bytes() == original and backups(config) == []


def test_an_unsteady_pose_is_refused(arm_factory, config):
    original = config.read_bytes()
    # 10 deg/s: 0.4 deg over the 40 frames of the zero pose, 4 times the steady spread
    arm = arm_factory(drift={REGISTRY.index("wrist_rotate"): math.radians(10.0)})
    status, out, err, steps = drive(arm, common_args(arm, config) + ["--yes"])
    assert status == 1, out + err
    assert re.search(r"refused: the zero pose: the readings are not steady, the arm moved "
                     r"while it was sampled \(wrist_rotate by 0\.\d\d deg", err), err
    assert steps == [("zero", None, 0)]
    assert config.read_bytes() == original and backups(config) == []


def test_declining_the_write_leaves_the_file(arm_factory, config):
    original = config.read_bytes()
    arm = arm_factory()
    status, out, err, _ = drive(arm, common_args(arm, config) + ["--trials", "1"],
                                write_answer="n")
    assert status == 1, out + err
    assert "Not written." in out
    assert config.read_bytes() == original and backups(config) == []


def test_answers_from_a_script_file(arm_factory, config, tmp_path):
    """--script FILE answers (here for an arm that never moves: the first trial is
    refused); # lines are skipped."""
    original = config.read_bytes()
    arm = arm_factory()
    script = tmp_path / "answers.txt"
    script.write_text("# zero pose\n\n# shoulder_azimuth\n\n\n\n")
    result = subprocess.run([sys.executable, SCRIPT, "--script", str(script)]
                            + [str(a) for a in common_args(arm, config)],
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, timeout=TIMEOUT_S)
    assert result.returncode == 1, result.stdout + result.stderr
    assert result.stdout.count("Step ") == 2
    assert "refused: joint shoulder_azimuth did not move in trial 1" in result.stderr
    assert config.read_bytes() == original


def test_a_script_that_ends_early_aborts(arm_factory, config, tmp_path):
    original = config.read_bytes()
    arm = arm_factory()
    script = tmp_path / "answers.txt"
    script.write_text("\n")
    result = subprocess.run([sys.executable, SCRIPT, "--script", str(script)]
                            + [str(a) for a in common_args(arm, config)],
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, timeout=TIMEOUT_S)
    assert result.returncode == 1
    assert "aborted: %s ended before the procedure did; nothing written" % script in (
        result.stderr)
    assert config.read_bytes() == original


def test_a_port_held_by_another_reader_is_one_line_and_exit_2(arm_factory, config):
    arm = arm_factory()
    holder = serial.serial_for_url(arm.output.link, exclusive=True)
    try:
        result = subprocess.run([sys.executable, SCRIPT]
                                + [str(a) for a in common_args(arm, config)],
                                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, timeout=TIMEOUT_S)
    finally:
        holder.close()
    assert result.returncode == 2
    assert "is raptor_serial_node (or another reader) running on it?" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_a_port_that_sends_nothing_is_one_line_and_exit_2(tmp_path, config):
    silent = port_writer.PtyOutput(str(tmp_path / "silent"))
    try:
        result = subprocess.run([sys.executable, SCRIPT, "--port", silent.link, "--config",
                                 str(config)], input="\n", stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, timeout=TIMEOUT_S)
    finally:
        silent.close()
    assert result.returncode == 2
    assert re.search(r"no telemetry from .*silent for 2 s", result.stderr), result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("args, message", [
    (["--port", "/nonexistent/ttyRaptor"], "serial port /nonexistent/ttyRaptor not found"),
    (["--known", "elbow=90"], "--known 'elbow=90': use JOINT=VALUE"),
    (["--known", "elbow_pivot=ninety"], "'ninety' is not a number (deg)"),
    (["--known", "elbow_pivot=nan"], "must be finite"),
    (["--samples", "3"], "--samples must be at least 10"),
    (["--bogus"], "unrecognized arguments: --bogus"),
    (["--script", "/nonexistent/answers"], "cannot read --script /nonexistent/answers"),
    (["--config", "/nonexistent/serial.yaml"], "cannot read /nonexistent/serial.yaml"),
])
def test_bad_arguments_are_one_line_and_exit_2(args, message, config):
    original = config.read_bytes()
    result = subprocess.run([sys.executable, SCRIPT, "--config", str(config), "--port",
                             "/nonexistent/ttyRaptor"] + args, stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            timeout=TIMEOUT_S)
    assert result.returncode == 2, result.stderr
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert result.stdout == ""
    assert config.read_bytes() == original


def test_a_config_whose_calibration_cannot_be_rewritten_is_exit_2(config):
    config.write_text(config.read_text().replace(
        "    jaw:                {sign: 1, scale: 1.0, offset: 0.0}\n",
        "    jaw:\n      sign: 1\n      scale: 1.0\n      offset: 0.0\n"))
    result = subprocess.run([sys.executable, SCRIPT, "--config", str(config)],
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, timeout=TIMEOUT_S)
    assert result.returncode == 2
    assert "no one-line entry" in result.stderr and "for jaw" in result.stderr


def test_a_backup_never_overwrites_another(config):
    text = config.read_text()
    document = yaml.safe_load(text)
    new = miscalibration()
    new_text = calibrate.calib.rewrite_calibration(text, NAMES, new)
    now = time.mktime((2024, 5, 6, 7, 8, 9, 0, 0, -1))
    first = calibrate.write_with_backup(str(config), text, new_text, document, NAMES, new,
                                        now=now)
    assert os.path.basename(first) == "serial.yaml.bak-20240506-070809"
    assert open(first).read() == text
    again = calibrate.calib.rewrite_calibration(new_text, NAMES, [IDENTITY] * len(NAMES))
    second = calibrate.write_with_backup(str(config), new_text, again,
                                         yaml.safe_load(new_text), NAMES,
                                         [IDENTITY] * len(NAMES), now=now)
    assert os.path.basename(second) == "serial.yaml.bak-20240506-070809-1"
    assert open(first).read() == text and open(second).read() == new_text
    assert config.read_text() == text    # back to identity, exactly the original text


def test_a_file_with_crlf_line_ends_keeps_them(config):
    config.write_bytes(config.read_bytes().replace(b"\n", b"\r\n"))
    original = config.read_bytes()
    text, document, old = calibrate.read_config(str(config), REGISTRY)
    new = miscalibration()
    new_text = calibrate.calib.rewrite_calibration(text, NAMES, new)
    backup = calibrate.write_with_backup(str(config), text, new_text, document, NAMES, new)
    assert open(backup, "rb").read() == original
    written = config.read_bytes()
    assert written.count(b"\r\n") == original.count(b"\r\n") and b"\r\r" not in written
    assert settings.calibrations(yaml.safe_load(written)["serial"], NAMES) == [
        calibrate.calib.written_values(c) for c in new]


def test_a_rewrite_that_does_not_read_back_is_not_written(config):
    text = config.read_text()
    new = miscalibration()
    wrong = calibrate.calib.rewrite_calibration(text, NAMES, new).replace("baud: 1000000",
                                                                          "baud: 115200")
    with pytest.raises(calibrate.BadInput, match="does not read back"):
        calibrate.write_with_backup(str(config), text, wrong, yaml.safe_load(text), NAMES,
                                    new)
    assert config.read_text() == text and backups(config) == []


EMULATOR = os.path.join(PACKAGE_DIR, "scripts", "raptor_emulator")


def test_the_emulator_with_a_miscalibration_shows_the_zero_pose_error(tmp_path, config):
    """raptor_emulator --miscalibration as a subprocess. With a lag longer than the test,
    its slave arm holds where the motion starts, the zero pose, while the master's
    command frames (sent too) move: the command averages the telemetry only, shows what
    the file's identity calibration reads at zero (the miscalibration's error there),
    then refuses the first trial, in which nothing moved, and writes nothing."""
    usage = subprocess.run([sys.executable, EMULATOR, "--help"], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True).stdout
    if "--miscalibration" not in usage or "--lag" not in usage:
        pytest.skip("raptor_emulator has no --miscalibration or --lag yet")
    original = config.read_bytes()
    truth = miscalibration()
    spec = ",".join("%s:%d:%r:%r" % (name, c.sign, c.scale, c.offset)
                    for name, c in zip(NAMES, truth) if c != IDENTITY)
    link = tmp_path / "emulator"
    process = subprocess.Popen([sys.executable, EMULATOR, "--link", str(link), "--rate",
                                "500", "--miscalibration", spec, "--lag", "100000"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 10.0
        while not link.exists() and time.monotonic() < deadline and process.poll() is None:
            time.sleep(0.02)
        assert link.exists(), process.communicate()
        script = tmp_path / "answers.txt"
        script.write_text("\n\n")
        result = subprocess.run([sys.executable, SCRIPT, "--port", str(link), "--config",
                                 str(config), "--samples", "40", "--script", str(script)],
                                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, timeout=TIMEOUT_S)
    finally:
        process.terminate()
        process.communicate(timeout=10)
    assert result.returncode == 1, result.stdout + result.stderr
    assert "40 frames, steady" in result.stdout
    line = next(text for text in result.stdout.splitlines() if "reads it as" in text)
    shown = {name: float(value) for name, value in
             re.findall(r"(\w+) ([-+]?\d+\.\d+) (?:deg|mm)", line)}
    assert sorted(shown) == sorted(NAMES)
    for joint, c in zip(REGISTRY.values(), truth):
        expected = joint.to_display((0.0 - c.offset) / (c.sign * c.scale))
        assert abs(shown[joint.name] - expected) < 0.01, (joint.name, line)
    assert "refused: joint shoulder_azimuth did not move in trial 1" in result.stderr
    assert config.read_bytes() == original and backups(config) == []
