"""Generates the arm's collision geometry: convex hulls of the visual meshes
(meshes/visual/*.stl -> meshes/collision/*.stl, same names, frame and unit), the hulls
that src/raptor_viz/clearance checks the clearance on.

    python3 -m raptor_viz_dev.collision_geometry            # regenerate meshes/collision
    python3 -m raptor_viz_dev.collision_geometry --check    # exit 1 naming stale files
    python3 -m raptor_viz_dev.collision_geometry --mesh-dir DIR --out OUT
        # hulls of other meshes (a manufacturer's, same names): written to OUT, never
        # into DIR; the clearance node also makes them on demand into a cache
        # (raptor_viz.clearance.arm_geometry.cached_hulls, docs/clearance.md).

A hull file holds the same vertex set however qhull orders its faces, so --check compares
the hulls (vertices and volume), not the bytes.
"""
import argparse
import os
import subprocess
import sys

import numpy as np

from raptor_viz.clearance import arm_geometry, thresholds
from raptor_viz.model import data_files, urdf_model

EXIT_BAD_INPUT = 2


def expand_urdf(mesh_dir=None):
    """The package's URDF, with mesh_dir:= when given (xacro, as roslaunch runs it)."""
    command = ["xacro", os.path.join(data_files.package_dir(), "urdf", "raptor.urdf.xacro")]
    if mesh_dir is not None:
        command.append("mesh_dir:=file://%s" % os.path.abspath(mesh_dir))
    return subprocess.run(command, stdout=subprocess.PIPE, check=True).stdout.decode()


def generated_hulls(model, part_gap_m):
    """{hull file name: [Hull in the mesh file's frame and unit]} for each visual mesh."""
    hulls = {}
    for meshes in arm_geometry.visual_meshes(model).values():
        for mesh in meshes:
            hulls[os.path.basename(mesh.path)] = arm_geometry.make_hulls(
                mesh.path, part_gap_m, mesh.scale)
    return hulls


def hulls_differ(expected, path, tolerance=1e-9):
    """Why the hull file at path is not the expected hulls, or None if it is."""
    if not os.path.isfile(path):
        return "missing"
    found = arm_geometry.read_hull_file(path)
    if len(found) != len(expected):
        return "%d hulls, expected %d" % (len(found), len(expected))
    for have, want in zip(sorted(found, key=lambda h: tuple(h.vertices[0])), expected):
        if have.vertices.shape != want.vertices.shape or np.max(
                np.abs(have.vertices - want.vertices)) > tolerance:
            return "other vertices"
    return None


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m raptor_viz_dev.collision_geometry",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--mesh-dir", help="visual meshes to bound (default: the package's)")
    parser.add_argument("--out", help="folder for the hull files (default: meshes/collision)")
    parser.add_argument("--urdf", help="an expanded URDF (robot_description) to read the "
                                       "visual meshes from, instead of the package's xacro")
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 naming the hull files that are stale")
    args = parser.parse_args(argv)
    if args.mesh_dir is not None:
        if not os.path.isdir(args.mesh_dir):
            print("collision_geometry: --mesh-dir %s is not a folder" % args.mesh_dir,
                  file=sys.stderr)
            return EXIT_BAD_INPUT
        if args.out is None or os.path.realpath(args.out) == os.path.realpath(args.mesh_dir):
            print("collision_geometry: --mesh-dir needs --out, a folder other than the "
                  "meshes' own (their files are never overwritten)", file=sys.stderr)
            return EXIT_BAD_INPUT
    out = args.out or arm_geometry.package_hull_dir()
    gap = thresholds.load().hull_part_gap_m
    if args.urdf is not None:
        with open(args.urdf, encoding="utf-8") as stream:
            text = stream.read()
    else:
        text = expand_urdf(args.mesh_dir)
    hulls = generated_hulls(urdf_model.UrdfModel(text), gap)
    if args.check:
        stale = [(name, hulls_differ(h, os.path.join(out, name)))
                 for name, h in sorted(hulls.items())]
        stale = [(name, why) for name, why in stale if why]
        for name, why in stale:
            print("out of date: %s (%s)" % (os.path.join(out, name), why), file=sys.stderr)
        if stale:
            print("run `make collision-geometry` to regenerate", file=sys.stderr)
            return 1
        print("%d hull files up to date" % len(hulls))
        return 0
    os.makedirs(out, exist_ok=True)
    for name, found in sorted(hulls.items()):
        with open(os.path.join(out, name), "wb") as stream:
            stream.write(arm_geometry.hull_file_bytes(found, name))
    print("wrote %d hull files to %s" % (len(hulls), out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
