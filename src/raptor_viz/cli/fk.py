"""raptor_fk: pose of tool0 in base_link from six joint angles, as JSON.

  raptor_fk Q1 Q2 Q3 Q4 Q5 Q6        radians (--deg: degrees), one JSON object
  raptor_fk --batch [--deg] < FILE   one joint vector per line in, one JSON line out

Bad input (wrong count, not a number) gives a one-line error and exit status 2. Numbers
are parsed with float(), never with the locale, so "1,5" is an error, not 1.5 or 15.
"""
import argparse
import json
import math
import sys

import numpy as np

from raptor_viz.model import kinematics

EXIT_BAD_INPUT = 2


class BadInput(ValueError):
    pass


def parse_joints(words, degrees, where="arguments"):
    if len(words) != 6:
        raise BadInput("%s: expected 6 joint angles, got %d" % (where, len(words)))
    try:
        values = [float(word) for word in words]
    except ValueError as error:
        raise BadInput("%s: %s" % (where, error))
    if not all(math.isfinite(v) for v in values):
        raise BadInput("%s: joint angles must be finite numbers" % where)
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
    args = parser.parse_args(argv)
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
