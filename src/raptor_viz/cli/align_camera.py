"""raptor_align_camera: the camera's mount from views of the jaw tip, as a mount file.

  raptor_align_camera VIEWS CALIBRATION OUTPUT [--replace]
                      [--parent LINK --mount-xyz "X Y Z" --mount-rpy "R P Y"]

VIEWS (YAML or JSON): `angles: deg` (or rad) and `views:`, a list of {joints: {name:
angle, ...} (the six arm joints), pixel: [u, v]} (where the jaw tip, tool0, is in that
picture, px). CALIBRATION: the camera's calibration file (camera_calibration's YAML).
OUTPUT: the mount file to write (config/camera/NAME.yaml's format); an existing file is
refused unless --replace. --parent: the link the camera is fixed to (default vehicle,
which coincides with base_link); for another link give base_link's pose in it as the
xacro's mount_xyz (m) and mount_rpy (rad) say it.

Prints the reprojection error (RMS and max, px), the uncertainty that 1 px of click noise
gives with these views, and the mount. Bad input (a bad file, too few or degenerate views,
a pixel outside the image) gives one line on stderr, writes nothing and exits 2. Numbers
in the files are YAML's, on the command line raptor_fk's: never read with the locale.
"""
import argparse
import math
import os
import sys

from raptor_viz.camera import alignment, calibration, mount, projection
from raptor_viz.cli import arguments
from raptor_viz.model import data_files, kinematics, safe_files, schema
from raptor_viz.model.data_errors import DataFileError

PROG = "raptor_align_camera"
EXIT_BAD_INPUT = arguments.EXIT_BAD_INPUT


def three_numbers(text):
    words = text.split()
    if len(words) != 3:
        raise argparse.ArgumentTypeError("must be three numbers in one argument, e.g. "
                                         "\"0.1 0 -0.2\", not %r" % text)
    return tuple(arguments.number(word) for word in words)


def parse(argv):
    parser = arguments.Parser(prog=PROG, description="The camera's mount from views of "
                              "the jaw tip (solvePnP), written as a mount file.")
    parser.add_argument("views", type=arguments.readable_file,
                        help="views file: angles (deg|rad), views: [{joints, pixel}]")
    parser.add_argument("calibration", type=arguments.readable_file,
                        help="the camera's calibration (camera_calibration's YAML)")
    parser.add_argument("output", help="the mount file to write")
    parser.add_argument("--replace", action="store_true",
                        help="replace OUTPUT if it exists (default: refuse)")
    parser.add_argument("--parent", default=mount.VEHICLE,
                        help="the link the camera is fixed to (default vehicle: base_link "
                             "or the vehicle link, which coincides with it)")
    parser.add_argument("--mount-xyz", type=three_numbers,
                        help="base_link's position in --parent (m), as the xacro's mount_xyz")
    parser.add_argument("--mount-rpy", type=three_numbers,
                        help="base_link's orientation in --parent (rad), as mount_rpy")
    args = parser.parse_args(argv)
    if not schema.IDENTIFIER.match(args.parent):
        parser.error("--parent %r is not a link name (letters, digits, _)" % args.parent)
    coincident = args.parent in (mount.VEHICLE, "base_link")
    if coincident and (args.mount_xyz or args.mount_rpy):
        parser.error("--mount-xyz/--mount-rpy place base_link in another --parent; %s "
                     "coincides with base_link" % args.parent)
    if not coincident and (args.mount_xyz is None or args.mount_rpy is None):
        parser.error("--parent %s needs --mount-xyz and --mount-rpy (base_link's pose in it)"
                     % args.parent)
    if not args.replace and os.path.lexists(args.output):
        parser.error("%s exists: refusing to overwrite it (--replace replaces it)"
                     % args.output)
    if os.path.isdir(args.output):
        parser.error("%s is a directory" % args.output)
    if not os.path.isdir(os.path.dirname(os.path.abspath(args.output))):
        parser.error("%s: no such directory" % os.path.dirname(os.path.abspath(args.output)))
    return args


def mount_document(result, parent, source):
    rpy = projection.rpy_from_matrix(result.link_in_parent[:3, :3])
    return {"camera": {"parent": parent,
                       "xyz": [round(float(v), 6) for v in result.link_in_parent[:3, 3]],
                       "rpy": [round(float(v), 6) for v in rpy],
                       "source": source}}


def mount_text(document, views_path, calibration_path, result):
    camera = document["camera"]
    return "".join([
        "# Written by raptor_align_camera from %d views (%s) and the calibration %s.\n"
        % (len(result.points), views_path, calibration_path),
        "# Reprojection error: RMS %.2f px, max %.2f px. 1 px of click noise gives about "
        "%.1f mm and %.2f deg (1 sigma).\n" % (result.rms_px, result.max_px, result.sigma_mm,
                                               result.sigma_deg),
        "# camera_link's pose in parent: xyz m, rpy rad (docs/camera.md, \"The mount file\").\n",
        "camera:\n",
        "  parent: %s\n" % camera["parent"],
        "  xyz: [%s]\n" % ", ".join(repr(v) for v in camera["xyz"]),
        "  rpy: [%s]\n" % ", ".join(repr(v) for v in camera["rpy"]),
        "  source: \"%s\"\n" % camera["source"].replace("\\", "\\\\").replace('"', '\\"'),
    ])


def run(args):
    views_where = data_files.shown_path(args.views)
    views = alignment.parse_views(data_files.read_yaml(args.views, views_where),
                                  kinematics.ARM_JOINTS, views_where)
    try:
        camera = projection.camera_model(calibration.read(args.calibration))
    except projection.CameraModelError as error:
        raise DataFileError(data_files.shown_path(args.calibration), "", str(error))
    base_in_parent = None
    if args.mount_xyz is not None:
        base_in_parent = projection.pose_matrix(args.mount_xyz, args.mount_rpy)
    try:
        result = alignment.align(views, camera, kinematics.load_dh_table(),
                                 alignment.load_thresholds(), base_in_parent)
    except alignment.AlignmentError as error:
        raise DataFileError(views_where, "", str(error))
    source = ("raptor_align_camera: %d views in %s, calibration %s; reprojection RMS %.2f "
              "px, max %.2f px" % (len(views), os.path.basename(args.views),
                                   os.path.basename(args.calibration), result.rms_px,
                                   result.max_px))
    document = mount_document(result, args.parent, source)
    mount.check(document, args.output)    # what it writes, mount.read reads
    print("%s: %d views, reprojection error RMS %.2f px, max %.2f px (view %d)"
          % (PROG, len(views), result.rms_px, result.max_px, result.worst_view + 1))
    print("uncertainty for 1 px of click noise: %.1f mm, %.2f deg (1 sigma)"
          % (result.sigma_mm, result.sigma_deg))
    camera_doc = document["camera"]
    print("camera_link in %s: xyz %s m, rpy %s rad" % (
        args.parent, " ".join("%.4f" % v for v in camera_doc["xyz"]),
        " ".join("%.4f" % v for v in camera_doc["rpy"])))
    if not all(math.isfinite(v) for v in camera_doc["xyz"] + camera_doc["rpy"]):
        raise DataFileError(views_where, "", "the solution is not finite")
    # a half-written mount file never exists, and no link planted beside it is followed
    safe_files.replace_file(args.output, mount_text(document, args.views, args.calibration, result))
    print("wrote %s" % args.output)


def main(argv=None):
    args = parse(sys.argv[1:] if argv is None else argv)
    try:
        run(args)
    except DataFileError as error:
        sys.stderr.write("%s: %s\n" % (PROG, error))
        return EXIT_BAD_INPUT
    return 0


if __name__ == "__main__":
    sys.exit(main())
