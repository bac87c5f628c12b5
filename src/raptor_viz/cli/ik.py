"""raptor_ik: the joint angles that put tool0 at a target, every branch, as JSON.

  raptor_ik X Y Z                    position of tool0 in base_link (m): position-only IK
  raptor_ik X Y Z ROLL PITCH YAW     and its orientation (rad, fixed axes x, y, z as in
                                     URDF rpy): full-pose IK
  raptor_ik --batch < FILE           one target (3 or 6 numbers) per line, one JSON line out
  --deg                              ROLL PITCH YAW and --from in degrees
  --from J1 J2 J3 J4 J5 J6           the current pose (rad; default: the middle of each
                                     joint's range): solutions are ranked by their
                                     distance from it and position-only keeps its wrist

Exit status: 0 when every target has a solution; 1 when one has none (its JSON says
"reachable": false, how far tool0 stays from it and which joint limits block); 2 on bad
input, with one line on stderr and nothing on stdout. Numbers are raptor_fk's: ASCII
digits, sign, point, exponent, never read with the locale; each must be finite (nan,
-inf, 1e999 are refused, naming the argument), and a target farther from base_link than
the solver takes (reach.ik.FARTHEST_TARGET_ARM_LENGTHS arm lengths) is refused too.
"""
import json
import math
import sys

import numpy as np

from raptor_viz.cli.fk import BadInput, is_number_word, parse_number
from raptor_viz.model import kinematics, transforms
from raptor_viz.model.data_errors import EXIT_BAD_INPUT
from raptor_viz.reach import ik

EXIT_UNREACHABLE = 1
#: How the errors name a target's numbers.
TARGET_NAMES = ("X", "Y", "Z", "ROLL", "PITCH", "YAW")
USAGE = ("usage: raptor_ik [--deg] [--from J1 J2 J3 J4 J5 J6] X Y Z [ROLL PITCH YAW] | "
         "raptor_ik --batch [--deg] [--from J1 .. J6] < FILE")


def finite_number(word, name):
    """The finite number a word is; BadInput naming the argument (name) otherwise."""
    try:
        value = parse_number(word)
    except BadInput as error:
        if not is_number_word(word):
            raise BadInput("%s %s" % (name, error))
        value = math.nan         # "nan", "-inf": refused below with the others
    if not math.isfinite(value):
        raise BadInput("%s %r is not a finite number" % (name, word))
    return value


def parse_arguments(argv):
    """(options, numbers): options --deg, --batch, --from (its six words); every other word
    must be a number (negative numbers are numbers, not options: -1e3, -inf)."""
    options = {"deg": False, "batch": False, "from": None, "help": False}
    numbers = []
    words = list(argv)
    while words:
        word = words.pop(0)
        if word in ("-h", "--help"):
            options["help"] = True
        elif word == "--deg":
            options["deg"] = True
        elif word == "--batch":
            options["batch"] = True
        elif word == "--from":
            if options["from"] is not None:
                raise BadInput("--from given twice")
            if len(words) < 6 or not all(is_number_word(w) for w in words[:6]):
                raise BadInput("--from needs 6 joint angles, got %r" % " ".join(words[:6]))
            options["from"] = words[:6]
            del words[:6]
        elif word.startswith("-") and not is_number_word(word):
            raise BadInput("unknown option %r" % word)
        else:
            numbers.append(word)
    return options, numbers


def parse_target(words, degrees, where):
    """A 4x4 pose (full pose) or a 3-vector (position only) from 3 or 6 words."""
    if len(words) not in (3, 6):
        raise BadInput("%s: expected X Y Z or X Y Z ROLL PITCH YAW, got %d numbers"
                       % (where, len(words)))
    try:
        values = [finite_number(word, name) for word, name in zip(words, TARGET_NAMES)]
    except BadInput as error:
        raise BadInput("%s: %s" % (where, error))
    position = np.array(values[:3])
    if len(values) == 3:
        return position
    rpy = np.radians(values[3:]) if degrees else np.array(values[3:])
    pose = np.eye(4)
    pose[:3, :3] = transforms.rpy_matrix(rpy)
    pose[:3, 3] = position
    return pose


def joints_json(q):
    return {name: float(v) for name, v in zip(kinematics.ARM_JOINTS, q)}


def result_json(target, result):
    shown = target.tolist() if target.ndim == 1 else {
        "position": target[:3, 3].tolist(), "matrix": target.tolist()}
    out = {"frame": "base_link", "child": "tool0", "target": shown,
           "mode": "position" if target.ndim == 1 else "pose",
           "reachable": bool(result.solutions)}
    if result.solutions:
        out["solutions"] = [{"branch": s.branch, "joints": joints_json(s.q),
                             "distance_from_current": s.distance} for s in result.solutions]
    else:
        u = result.unreachable
        out["unreachable"] = {"reason": u.reason, "distance_m": u.distance,
                              "blocking": list(u.blocking), "closest": joints_json(u.closest_q)}
    return json.dumps(out, allow_nan=False)     # JSON has no NaN: never print one


def solve(solver, target, current):
    if target.ndim == 1:
        return solver.solve_position(target, current)
    return solver.solve_pose(target, current)


def parse_current(options, solver):
    """The --from pose (rad), None without one; BadInput naming a joint that is not
    finite or outside its limits."""
    if options["from"] is None:
        return None
    values = [finite_number(w, "--from %s" % name)
              for w, name in zip(options["from"], solver.names)]
    current = np.radians(values) if options["deg"] else np.array(values)
    outside = [name for name, v, lo, hi in zip(solver.names, current, solver.lower,
                                               solver.upper) if not lo <= v <= hi]
    if outside:
        raise BadInput("--from: %s outside its limits" % ", ".join(outside))
    return current


def read_targets(options, numbers, stdin):
    """[(where, target)]: where names the target's line or "arguments" in errors."""
    if not options["batch"]:
        return [("arguments", parse_target(numbers, options["deg"], "arguments"))]
    if numbers:
        raise BadInput("--batch reads standard input; give no target")
    targets = []
    for number, line in enumerate(stdin, start=1):
        if line.split():
            where = "line %d" % number
            targets.append((where, parse_target(line.split(), options["deg"], where)))
    return targets


def check_target(solver, target, where):
    """The solver's own check (ik.TargetRefused: beyond any reach, no rotation) as
    BadInput, before anything is solved."""
    try:
        if target.ndim == 1:
            solver.check_position(target)
        else:
            solver.check_pose(target)
    except ik.TargetRefused as error:
        raise BadInput("%s: %s" % (where, error))


def run(options, numbers, stdin, out):
    solver = ik.Solver()
    current = parse_current(options, solver)
    targets = read_targets(options, numbers, stdin)
    for where, target in targets:
        check_target(solver, target, where)
    status = 0
    for _, target in targets:    # all read and checked first: bad input prints nothing
        result = solve(solver, target, current)
        out.write(result_json(target, result) + "\n")
        if not result.solutions:
            status = EXIT_UNREACHABLE
    return status


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    try:
        options, numbers = parse_arguments(argv)
        if options["help"]:
            print(__doc__)
            return 0
        return run(options, numbers, sys.stdin, sys.stdout)
    except BadInput as error:
        sys.stderr.write("raptor_ik: %s\n" % error)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
