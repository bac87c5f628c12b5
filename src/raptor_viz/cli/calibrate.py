"""raptor_calibrate: finds serial.yaml's joint calibration with the arm in known poses.

  raptor_calibrate [--port PORT] [--baud B] [--config PATH] [--samples N] [--trials N]
                   [--known JOINT=VALUE ...] [--yes] [--script FILE]

It reads the arm's frames straight from the serial port (no ROS master; the
raptor_serial_node must not have the port open) and guides the integrator step by step:
the zero pose gives the offsets, each joint moved into its range gives its sign, and a
known pose (--known elbow_pivot=90: degrees, the jaw in mm) gives that joint's scale. It
then shows what changes and writes serial.yaml, after a backup
serial.yaml.bak-YYYYmmdd-HHMMSS next to it. Inconsistent readings are refused, and
nothing is written. docs/calibration.md has the procedure.

The answers (Enter for each step, y to write) come from the terminal, or from --script
FILE or standard input when it is not a terminal, one line each (lines starting with #
are skipped; q aborts).

Exit status: 0 written (or nothing to change); 1 not written: readings refused, write
declined or aborted; 2 bad arguments, or a config file or port that cannot be used.
"""
import argparse
import collections
import errno
import math
import os
import sys
import time

import serial
import yaml

from raptor_viz.link import calibration as calib
from raptor_viz.link import port_reader, protocol, settings
from raptor_viz.model import data_files, joints, safe_files, validation
from raptor_viz.model.data_errors import EXIT_BAD_INPUT, DataFileError

EXIT_WRITTEN = 0
EXIT_NOT_WRITTEN = 1
PROG = "raptor_calibrate"
#: A pose's sampling fails if no frame arrives for this long.
QUIET_S = 2.0
OPEN_WAIT_S = 0.3
ZERO_POSE = ("the zero pose (docs/kinematics.md, thesis Table 4.1): upper arm vertical, "
             "forearm folded down in front of it, wrist and gripper pointing straight down, "
             "jaws closed")


class BadInput(ValueError):
    """Arguments, a config file or a port that cannot be used (exit 2)."""


class Aborted(Exception):
    """The person (or the script) stopped the procedure (exit 1)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise BadInput("%s (see --help)" % message)


def parse_args(argv):
    parser = _Parser(prog=PROG, description=__doc__.split("\n")[0],
                     formatter_class=argparse.RawDescriptionHelpFormatter,
                     epilog="Exit status: 0 written, 1 not written, 2 bad input.")
    parser.add_argument("--config", help="the serial.yaml to calibrate and write "
                        "(default: the package's config/raptor/serial.yaml)")
    parser.add_argument("--port", help="serial device or pyserial URL (default: the "
                        "config's serial.port)")
    parser.add_argument("--baud", type=int, help="bit/s (default: the config's serial.baud)")
    parser.add_argument("--samples", type=int, default=100,
                        help="frames averaged per pose (100, at least %d)" % calib.MIN_FRAMES)
    parser.add_argument("--trials", type=int, default=2,
                        help="times each joint is moved to find its sign (2)")
    parser.add_argument("--known", action="append", default=[], metavar="JOINT=VALUE",
                        help="a known pose of one joint, in display units (degrees, the "
                             "jaw in mm), e.g. elbow_pivot=90: gives its scale; repeatable")
    parser.add_argument("--yes", action="store_true",
                        help="write without asking (the readings are still checked)")
    parser.add_argument("--script", help="read the answers from FILE, one line each")
    args = parser.parse_args(argv)
    if args.samples < calib.MIN_FRAMES:
        raise BadInput("--samples must be at least %d" % calib.MIN_FRAMES)
    if args.trials < 1:
        raise BadInput("--trials must be at least 1")
    if args.baud is not None and args.baud <= 0:
        raise BadInput("--baud must be positive")
    return args


def parse_known(texts, registry):
    """JOINT=VALUE (display units) -> {name: value in SI}."""
    known = {}
    for text in texts:
        name, equals, value = text.partition("=")
        name = name.strip()
        if not equals or name not in registry:
            raise BadInput("--known %r: use JOINT=VALUE with JOINT one of %s"
                           % (text, ", ".join(registry.names)))
        joint = registry[name]
        try:
            number = float(value)
        except ValueError:
            raise BadInput("--known %r: %r is not a number (%s)"
                           % (text, value, joint.display_unit)) from None
        if not math.isfinite(number):
            raise BadInput("--known %r: the value must be finite" % text)
        if name in known:
            raise BadInput("--known %s is given twice" % name)
        known[name] = number / joint.display_factor
    return known


def read_config(path, registry):
    """(text, parsed document, old calibration) of serial.yaml; BadInput if unusable."""
    try:
        with open(path, encoding="utf-8", newline="") as stream:   # line ends as they are
            text = stream.read()
        document = validation.validate(   # the schema's one line: file, key, what is wrong
            "serial.yaml", yaml.safe_load(text), data_files.shown_path(path),
            collections.OrderedDict((n, j.kind) for n, j in registry.items()))
        old = settings.calibrations(document["serial"], registry.names)
    except OSError as error:
        raise BadInput("cannot read %s: %s" % (path, error.strerror or error)) from None
    except DataFileError as error:
        raise BadInput(str(error)) from None
    except (yaml.YAMLError, KeyError, TypeError, ValueError) as error:
        raise BadInput("%s has no usable serial.calibration: %s"
                       % (path, str(error).replace("\n", " "))) from None
    try:
        calib.rewrite_calibration(text, registry.names, old)
    except calib.ConfigError as error:
        raise BadInput("%s: %s" % (path, error)) from None
    folder = os.path.dirname(os.path.abspath(path))
    if not os.access(path, os.W_OK) or not os.access(folder, os.W_OK | os.X_OK):
        raise BadInput("cannot write %s or its backup in %s: calibrate a writable copy "
                       "with --config PATH" % (path, folder))
    return text, document, old


class Answers(object):
    """One answer per prompt: from the terminal, or lines of a script or a pipe."""

    def __init__(self, stream, interactive, out, name):
        self.stream, self.interactive, self.out, self.name = stream, interactive, out, name

    def ask(self, prompt):
        self.out.write(prompt + "\n")
        self.out.flush()
        if self.interactive:
            try:
                answer = input("> ")
            except EOFError:
                raise Aborted("no answer (end of input)") from None
        else:
            while True:
                line = self.stream.readline()
                if not line:
                    raise Aborted("%s ended before the procedure did" % self.name)
                if not line.lstrip().startswith("#"):
                    break
            answer = line.rstrip("\r\n")
        if answer.strip().lower() in ("q", "quit"):
            raise Aborted("stopped on request")
        return answer.strip()


class Sampler(object):
    """Telemetry frames from the port (PortReader + StreamDecoder), newest only."""

    def __init__(self, port, baud, err):
        self.port, self.baud, self.err = port, baud, err
        self.problems = []
        self.busy = False
        self.reader = port_reader.PortReader(port, baud, 0.05, 0.5, self._report,
                                             opener=self._opener)

    def _opener(self, name, baud):
        """PortReader's default opener, noting a port that another program holds."""
        try:
            return serial.serial_for_url(name, baudrate=baud, timeout=0.0, exclusive=True)
        except (serial.SerialException, OSError) as error:
            self.busy = getattr(error, "errno", None) in (errno.EBUSY, errno.EAGAIN)
            raise

    def _report(self, level, message):
        if level == "info":
            return
        self.problems.append(message)
        if self.reader.opened_count:    # after the first open: say it as it happens
            self.err.write("%s: %s\n" % (PROG, message))

    def open(self):
        self.reader.read(OPEN_WAIT_S)
        if not self.reader.is_open:
            message = (self.problems[-1] if self.problems else
                       "serial port %s did not open" % self.port)
            if self.busy:
                message += (": is raptor_serial_node (or another reader) running on it? "
                            "Stop it first")
            raise BadInput(message)

    def drain(self, limit_s=2.0):
        """Drops what arrived before now: the pose was not held yet."""
        deadline = time.monotonic() + limit_s
        while self.reader.read(0.0) and time.monotonic() < deadline:
            pass

    def sample(self, count):
        """The next `count` frames after now; BadInput if the port goes quiet."""
        self.drain()
        decoder = protocol.StreamDecoder()   # a fresh one drops a half frame of before
        frames = []
        last = time.monotonic()
        while len(frames) < count:
            # Telemetry only: the slave arm's sensors. Electronics that also send the
            # master arm's command frames deliver those as another type.
            new = [frame for frame in decoder.feed(self.reader.read(0.05))
                   if isinstance(frame, protocol.Telemetry)]
            now = time.monotonic()
            if new:
                frames += new
                last = now
            elif now - last > QUIET_S:
                errors = sum(v for k, v in decoder.counters.items()
                             if k not in ("frames", "commands", "nonfinite"))
                raise BadInput(
                    "no telemetry from %s for %.0f s (%d frames this pose, %d bad): is the "
                    "arm's interface electronics on and sending at %d bit/s?"
                    % (self.port, QUIET_S, len(frames), errors, self.baud))
        return frames[:count]

    def close(self):
        self.reader.close()


def _backup_path(path, now):
    stamp = time.strftime("%Y%m%d-%H%M%S", time.localtime(now))
    base = "%s.bak-%s" % (path, stamp)
    candidate, number = base, 1
    while os.path.lexists(candidate):
        candidate = "%s-%d" % (base, number)
        number += 1
    return candidate


def write_with_backup(path, old_text, new_text, document, names, new, now=None):
    """Writes new_text to path after checking that it parses back to `document` with
    only the calibration of `names` changed to `new` (as written, rounded); first copies
    the file, as it is on disk, to a backup that never overwrites another. Returns the
    backup's path."""
    if not _reads_back(new_text, document, names, new):
        raise BadInput("internal error: the rewritten %s does not read back as the new "
                       "calibration; nothing written" % path)
    path = os.path.realpath(path)     # a symlinked serial.yaml: write its target
    with open(path, "rb") as stream:
        on_disk = stream.read()
    if on_disk.decode("utf-8") != old_text:
        raise BadInput("%s changed during the calibration; nothing written, run again"
                       % path)
    backup = _backup_path(path, time.time() if now is None else now)
    with open(backup, "xb") as stream:     # x: never overwrite an existing backup
        stream.write(on_disk)
    safe_files.replace_file(path, new_text)     # a random name, O_EXCL; path's mode
    return backup


def _reads_back(text, document, names, new):
    """Whether text parses as `document` with the calibration of `names` set to `new`."""
    try:
        parsed = yaml.safe_load(text)
        entries = parsed["serial"]["calibration"]
        found = [settings.Calibration(int(entries[n]["sign"]), float(entries[n]["scale"]),
                                      float(entries[n]["offset"])) for n in names]
    except (yaml.YAMLError, KeyError, TypeError, ValueError):
        return False
    if [calib.written_values(e) for e in found] != [calib.written_values(e) for e in new]:
        return False
    if any(set(entries[n]) != {"sign", "scale", "offset"} for n in names):
        return False

    def without_names(doc):
        doc = dict(doc, serial=dict(doc["serial"]))
        doc["serial"]["calibration"] = {k: v for k, v in doc["serial"]["calibration"].items()
                                        if k not in names}
        return doc

    return without_names(parsed) == without_names(document)


class Procedure(object):
    """The steps, in order: the zero pose, each joint's trials, the known poses."""

    def __init__(self, registry, old, sampler, answers, out, samples, trials, known):
        self.registry, self.old, self.sampler = registry, old, sampler
        self.answers, self.out = answers, out
        self.samples, self.trials, self.known = samples, trials, known
        self.total = 1 + len(registry) * trials + len(known)
        self.step = 0

    def _pose(self, label, instruction):
        self.step += 1
        self.answers.ask("Step %d/%d: %s. Hold it, then press Enter."
                         % (self.step, self.total, instruction))
        frames = self.sampler.sample(self.samples)
        pose = calib.measure(label, frames, self.registry, self.old)
        widest = max(self.registry.values(),
                     key=lambda j: pose.spread[j.index] * abs(self.old[j.index].scale))
        self.out.write("  %d frames, steady (largest spread %s, %s)\n" % (
            pose.count, widest.format(pose.spread[widest.index] *
                                      abs(self.old[widest.index].scale),
                                      digits=3, ascii_only=True), widest.name))
        return pose

    def run(self):
        zero = self._pose("the zero pose", "Put the arm in " + ZERO_POSE)
        read = settings.apply(self.old, zero.mean)
        self.out.write("  the file's calibration reads it as %s\n" % ", ".join(
            "%s %s" % (j.name, j.format(read[j.index], signed=True, digits=2,
                                        ascii_only=True)) for j in self.registry.values()))
        trials = {}
        previous = None     # the joint the person should put back to zero first
        for joint in self.registry.values():
            entry = self.old[joint.index]
            direction = calib.trial_direction(joint)
            amount = joint.format(calib.SUGGESTED_MOVE[joint.kind], digits=0,
                                  ascii_only=True)
            for number in range(1, self.trials + 1):
                instruction = ("%s %s by about %s from zero in %s (trial %d of %d)"
                               % (self._back(previous, "move"), joint.name, amount,
                                  calib.direction_text(joint, direction), number,
                                  self.trials))
                trials.setdefault(joint.name, []).append(
                    self._pose("trial %d of %s" % (number, joint.name), instruction))
                # At once, so that a refusal names the step that caused it.
                sign = calib.sign_from_trials(joint, entry, zero, trials[joint.name],
                                              direction)
                previous = joint.name
            self.out.write("  %s: sign %+d\n" % (joint.name, sign))
        known = {}
        for name, value in self.known.items():
            joint = self.registry[name]
            instruction = ("%s %s at %s from its zero (the other joints may stay at "
                           "zero); its scale depends on this being exact"
                           % (self._back(previous, "put"), name,
                              joint.format(value, digits=2, ascii_only=True)))
            pose = self._pose("the known pose of %s" % name, instruction)
            sign = calib.sign_from_trials(joint, self.old[joint.index], zero, trials[name])
            scale = calib.scale_from_known(joint, self.old[joint.index], zero, pose, value,
                                           sign)
            self.out.write("  %s: scale %.4f\n" % (name, scale))
            known[name] = (value, pose)
            previous = name
        return calib.solve(self.registry, self.old, zero, trials, known)

    @staticmethod
    def _back(previous, verb):
        """The start of an instruction: 'Put X back to zero, then move' or 'Move'."""
        return ("Put %s back to zero, then %s" % (previous, verb)) if previous else (
            verb.capitalize())


def run(args, out, err, stdin):
    registry = joints.load()
    path = args.config or data_files.config_path("serial.yaml")
    text, document, old = read_config(path, registry)
    known = parse_known(args.known, registry)
    port = args.port or document["serial"].get("port")
    baud = args.baud or document["serial"].get("baud")
    if not port or not isinstance(baud, int) or baud <= 0:
        raise BadInput("no port and baud: give --port and --baud, or set serial.port "
                       "and serial.baud in %s" % path)
    if args.script:
        try:
            stream = open(args.script, encoding="utf-8")
        except OSError as error:
            raise BadInput("cannot read --script %s: %s"
                           % (args.script, error.strerror or error)) from None
        answers = Answers(stream, False, out, args.script)
    else:
        answers = Answers(stdin, stdin.isatty(), out, "standard input")
    sampler = Sampler(port, baud, err)
    sampler.open()
    try:
        out.write("%s: calibrating %s from %s at %d bit/s, %d frames per pose.\n"
                  "raptor_serial_node must not be running on this port. Answer each step "
                  "with Enter once the arm holds the pose (q stops; nothing is written "
                  "until the end).\n" % (PROG, path, port, baud, args.samples))
        result = Procedure(registry, old, sampler, answers, out, args.samples,
                           args.trials, known).run()
    finally:
        sampler.close()
    out.write("\nThe calibration found (q = sign * scale * raw + offset):\n")
    for line in calib.summary_lines(result, registry):
        out.write("  " + line + "\n")
    for line in result.warnings:
        out.write("warning: %s\n" % line)
    unmeasured = [n for n in registry.names if n not in known]
    if unmeasured:
        out.write("scale kept from the file (no --known pose) for: %s\n"
                  % ", ".join(unmeasured))
    if not calib.changed(result):
        out.write("%s already holds this calibration; nothing written.\n" % path)
        return EXIT_WRITTEN
    new_text = calib.rewrite_calibration(text, registry.names, result.calibration)
    if not args.yes:
        answer = answers.ask("Write this calibration to %s (after a backup)? [y/N]" % path)
        if answer.lower() not in ("y", "yes"):
            out.write("Not written.\n")
            return EXIT_NOT_WRITTEN
    backup = write_with_backup(path, text, new_text, document, registry.names,
                               result.calibration)
    out.write("Wrote %s (the old file is %s). Restart raptor_serial_node to use it; a "
              "private ~calibration parameter would override it.\n" % (path, backup))
    return EXIT_WRITTEN


def main(argv=None, stdin=None, out=None, err=None):
    if argv is None:  # roslaunch/rosrun may append remappings such as __name:=...
        argv = [arg for arg in sys.argv[1:] if ":=" not in arg]
    stdin = sys.stdin if stdin is None else stdin
    out = sys.stdout if out is None else out
    err = sys.stderr if err is None else err
    try:
        args = parse_args(argv)
        return run(args, out, err, stdin)
    except BadInput as error:
        err.write("%s: %s\n" % (PROG, error))
        return EXIT_BAD_INPUT
    except calib.Refused as error:
        err.write("%s: refused: %s. Nothing written.\n" % (PROG, error))
        return EXIT_NOT_WRITTEN
    except (Aborted, KeyboardInterrupt) as error:
        err.write("%s: aborted%s; nothing written.\n"
                  % (PROG, (": %s" % error) if str(error) else ""))
        return EXIT_NOT_WRITTEN


if __name__ == "__main__":
    sys.exit(main())
