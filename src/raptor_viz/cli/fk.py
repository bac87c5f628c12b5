"""raptor_fk: pose of tool0 in base_link from six joint angles, as JSON.

  raptor_fk Q1 Q2 Q3 Q4 Q5 Q6        radians (--deg: degrees), one JSON object
  raptor_fk --batch [--deg] < FILE   one joint vector per line in, one JSON line out

Bad input (wrong count, not a number) gives a one-line error and exit status 2. A number
is ASCII digits with an optional sign, point and exponent (-1e-3 is one; "1,5", "1_0"
and other scripts' digits are not, though Python's float() takes the last two), never
read with the locale.
"""
import argparse
import json
import math
import re
import sys

import numpy as np

from raptor_viz.model import kinematics
from raptor_viz.model.data_errors import EXIT_BAD_INPUT  # noqa: F401 (the commands' one)


class BadInput(ValueError):
    pass


#: A joint angle as people type it: ASCII only (re.ASCII: \d is 0-9, no other scripts).
NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", re.ASCII)


def parse_number(word):
    if NUMBER.fullmatch(word):
        return float(word)
    try:
        special = float(word)
    except ValueError:
        special = None
    if special is not None and not math.isfinite(special):
        raise BadInput("joint angles must be finite numbers, not %r" % word)
    raise BadInput("%r is not a number (digits, a point, an exponent)" % word)


def is_number_word(word):
    """A word meant as a number: NUMBER, or a word float() reads as one that is not finite
    ("-inf", "nan"): that is refused as a number, not taken for an option."""
    if NUMBER.fullmatch(word):
        return True
    try:
        return not math.isfinite(float(word))
    except ValueError:
        return False


def angles_after_options(argv):
    """argparse takes "-1e-3" (and "-inf") for an option: the options first, then "--"
    and the rest, in their order, so that every negative number reaches the angles."""
    options = [a for a in argv if a.startswith("-") and not is_number_word(a)]
    rest = [a for a in argv if not (a.startswith("-") and not is_number_word(a))]
    return options + (["--"] + rest if rest else [])


def parse_joints(words, degrees, where="arguments"):
    if len(words) != 6:
        raise BadInput("%s: expected 6 joint angles, got %d" % (where, len(words)))
    try:
        values = [parse_number(word) for word in words]
    except BadInput as error:
        raise BadInput("%s: %s" % (where, error))
    return np.radians(values) if degrees else np.array(values)


def pose_json(matrix):
    return json.dumps({"frame": "base_link", "child": "tool0",
                       "matrix": [[float(v) for v in row] for row in matrix]})


def run_batch(stream, out, degrees, table, chunk=4096):
    """Reads all lines first so that the poses are computed in vectorised chunks."""
    rows = []
    for number, line in enumerate(stream, start=1):
        words = line.split()
        if not words:
            continue
        rows.append(parse_joints(words, degrees, where="line %d" % number))
    for start in range(0, len(rows), chunk):
        for matrix in kinematics.forward(np.array(rows[start:start + chunk]), table):
            out.write(pose_json(matrix) + "\n")


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="raptor_fk", description="Forward kinematics of the Raptor (D-H model).")
    parser.add_argument("--deg", action="store_true", help="angles in degrees")
    parser.add_argument("--batch", action="store_true",
                        help="read one joint vector per line from standard input")
    parser.add_argument("joints", nargs="*", help="Q1..Q6 (shoulder azimuth .. wrist rotate)")
    args = parser.parse_args(angles_after_options(sys.argv[1:] if argv is None else argv))
    table = kinematics.load_dh_table()
    try:
        if args.batch:
            if args.joints:
                raise BadInput("--batch reads standard input; give no joint angles")
            run_batch(sys.stdin, sys.stdout, args.deg, table)
        else:
            q = parse_joints(args.joints, args.deg)
            print(pose_json(kinematics.forward(q, table)))
    except BadInput as error:
        sys.stderr.write("raptor_fk: %s\n" % error)
        return EXIT_BAD_INPUT
    return 0


if __name__ == "__main__":
    sys.exit(main())
