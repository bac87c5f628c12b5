"""raptor_check_launch: checks a launch file's arguments before roslaunch starts anything.

  raptor_check_launch LAUNCH_FILE NAME=VALUE ...

display.launch and replay.launch run it as a command parameter, which roslaunch runs
while it reads the file, before it starts a node. A bad value gives one line naming
the launch file, the argument and what is wrong, and exit status 2; roslaunch then
stops ("Cannot load command parameter") and nothing runs. Valid arguments print nothing.

The package's data files (config/raptor/) are checked first, as the nodes read them.
Each argument is checked the way the program that uses it would read it (the emulator's
rate, motion and faults through raptor_emulator's own checks), so a launch never starts
a program that would refuse its arguments a moment later. mesh_dir is checked for every
mesh file the URDF names: a missing file would otherwise be an invisible link in rviz.
"""
import argparse
import os
import sys
import urllib.parse
import xml.etree.ElementTree as ElementTree

from raptor_viz.camera import calibration, mount
from raptor_viz.cli import arguments, emulator as emulator_cli
from raptor_viz.link import health, settings as link_settings
from raptor_viz.model import data_files, joints, validation
from raptor_viz.model.data_errors import DataFileError

#: display.launch's sources of joint angles.
SOURCES = ("emulator", "serial", "sim", "gui")
MACRO = ("urdf", "raptor_macro.xacro")
XACRO = "{http://www.ros.org/wiki/xacro}"


class BadArgument(ValueError):
    pass


def one_of(choices):
    def check(text):
        if text not in choices:
            raise argparse.ArgumentTypeError("must be one of %s" % ", ".join(choices))
        return text
    return check


#: The word each argument's default is when it means "not given" (serial.yaml's baud,
#: no vehicle ...): a word, not empty, because roslaunch --ros-args lists an argument
#: whose default is empty as "Required". Empty still means the same.
NOT_GIVEN = {"port": "config", "baud": "config", "faults": "none", "mesh_rpy": "cad",
             "vehicle": "none", "altimeter_offset_m": "vehicle", "camera_info_url": "none",
             "camera_mount": "none"}


def given(name, text):
    """Whether an argument's value says something: not empty, not its word for none."""
    return text.strip() not in ("", NOT_GIVEN.get(name, ""))


def unless_not_given(name, check):
    """The check, for a value that is given (see given())."""
    return lambda text: check(text) if given(name, text) else text


def anything(text):
    return text


def boolean(text):
    """What roslaunch's if= takes; $(eval ...) would take any word as true."""
    if text.lower() not in ("true", "false", "1", "0"):
        raise argparse.ArgumentTypeError("must be true or false")
    return text


def mesh_names():
    """The mesh files the URDF names: the file= of each xacro:raptor_link in the arm's
    macro, as xacro puts them after ${mesh_dir}/. Read from the macro, not from a second
    xacro run, which would double the launch's start-up time
    (test/cli/test_check_launch_args.py checks the two agree)."""
    root = ElementTree.parse(os.path.join(data_files.package_dir(), *MACRO)).getroot()
    return sorted({link.get("file") for link in root.iter(XACRO + "raptor_link")})


def local_path(url):
    """The file a package:// or file:// URL names (as rviz's resource_retriever reads
    them); ArgumentTypeError for anything else."""
    parts = urllib.parse.urlsplit(url)
    if parts.scheme == "file":
        if parts.netloc not in ("", "localhost"):
            raise argparse.ArgumentTypeError("a file:// URL on another host (%s)" % parts.netloc)
        return urllib.parse.unquote(parts.path)
    if parts.scheme == "package":
        import rospkg   # only needed for package:// URLs
        try:
            return rospkg.RosPack().get_path(parts.netloc) + urllib.parse.unquote(parts.path)
        except rospkg.ResourceNotFound:
            raise argparse.ArgumentTypeError("no ROS package %r" % parts.netloc) from None
    raise argparse.ArgumentTypeError(
        "not a package:// or file:// URL or an absolute path")


def mesh_dir(text):
    """Every mesh the URDF names exists in the folder and can be read."""
    if not text:
        raise argparse.ArgumentTypeError("empty")
    folder = local_path(text)
    missing = [name for name in mesh_names()
               if not (os.path.isfile(os.path.join(folder, name))
                       and os.access(os.path.join(folder, name), os.R_OK))]
    if missing:
        raise argparse.ArgumentTypeError("%d of the URDF's mesh files missing or unreadable "
                                         "in %s: %s" % (len(missing), folder, ", ".join(missing)))
    return text


def rpy(text):
    """Roll pitch yaw: three finite numbers (rad)."""
    parts = text.split()
    if len(parts) != 3:
        raise argparse.ArgumentTypeError("must be three numbers, roll pitch yaw in rad, "
                                         "not %r" % text)
    for part in parts:
        arguments.number(part)
    return text


def vehicle(text):
    """A name in config/vehicle/, or a vehicle file's absolute path, whose contents
    raptor_clearance and the URDF will accept (model/validation.py VEHICLE): a bad file
    stops the whole launch here, not the clearance node alone."""
    if "/" in text:
        path = arguments.readable_file(text)
    else:
        folder = os.path.join(data_files.package_dir(), "config", "vehicle")
        path = os.path.join(folder, text + ".yaml")
        if not os.path.isfile(path):
            known = sorted(os.path.splitext(name)[0] for name in os.listdir(folder)
                           if name.endswith(".yaml"))
            raise argparse.ArgumentTypeError("no config/vehicle/%s.yaml (there: %s)"
                                             % (text, ", ".join(known)))
    try:
        data_files.load_yaml(None, model="vehicle", path=path)   # validated on load
    except DataFileError as error:
        raise argparse.ArgumentTypeError(str(error)) from None
    return text


def altimeter_offset(text):
    """The altimeter's height above base_link (m), as raptor_clearance takes it: a finite
    number within validation.VEHICLE_EXTENT_M, the bound of a vehicle file's
    altimeter.offset_m."""
    value = arguments.number(text)
    if abs(value) > validation.VEHICLE_EXTENT_M:
        raise argparse.ArgumentTypeError("must be within %g m of base_link, as a vehicle "
                                         "file's altimeter.offset_m, not %r"
                                         % (validation.VEHICLE_EXTENT_M, text))
    return text


def camera_mount(text):
    """A name in config/camera/, or a mount file's absolute path, whose contents follow
    camera/mount.py's schema (xacro checks it again, with the same line, for who runs
    xacro alone)."""
    if "/" in text and not os.path.isabs(text):
        raise argparse.ArgumentTypeError("must be a name in config/camera/ or an absolute "
                                         "path (roslaunch's working directory is not yours)")
    try:
        mount.read(text)
    except DataFileError as error:
        raise argparse.ArgumentTypeError(str(error)) from None
    return text


def camera_info_url(text):
    """A calibration file (file:// URL or absolute path) that raptor_camera will accept,
    read by its own reader."""
    try:
        path = calibration.path_of(text)
        if path and not os.path.isabs(path):
            raise argparse.ArgumentTypeError("must be a file:// URL or an absolute path "
                                             "(roslaunch's working directory is not yours)")
        if path:
            calibration.read(path)
    except DataFileError as error:
        raise argparse.ArgumentTypeError(str(error)) from None
    return text


def faults(text):
    return emulator_cli.fault_list(text)


#: What each launch argument must be. Names not here are refused: a launch file that
#: passes one has a check missing.
CHECKS = {
    "source": one_of(SOURCES),
    "port": anything,                      # a device that may be plugged in later, or a URL
    "baud": unless_not_given("baud", arguments.positive_integer),
    "rate": arguments.positive_number,     # display: frames/s; replay: playback speed
    "motion": emulator_cli.motion_name,
    "faults": faults,                      # raptor_emulator takes none too
    "mesh_dir": mesh_dir,
    "mesh_rpy": unless_not_given("mesh_rpy", rpy),
    "vehicle": unless_not_given("vehicle", vehicle),
    "arm_colour": one_of(("neutral", "real")),   # urdf/raptor.urdf.xacro's palettes
    "altimeter_offset_m": unless_not_given("altimeter_offset_m", altimeter_offset),
    "clearance": boolean,
    "rviz_config": arguments.readable_file,
    "bag": arguments.readable_file,
    "camera_rate": arguments.positive_number,
    "tracer_window": arguments.positive_number,
    "joint_state_rate": arguments.positive_number,
    "camera": boolean, "rviz": boolean, "console": boolean, "tracer": boolean,
    "ghost": boolean, "use_joint_state_publisher": boolean, "preview": boolean,
    "camera_mount": unless_not_given("camera_mount", camera_mount),
    "camera_info_url": unless_not_given("camera_info_url", camera_info_url),
}


#: The launch arguments raptor_check_launch does not see, and why: each is read and
#: refused by what uses it, in one line of its own. With CHECKS, every argument of
#: display.launch and replay.launch is one or the other: `make docs` writes the check's
#: command line into each launch file from these two, and stops at an argument in
#: neither (raptor_viz_dev.doc_tables.launch_check).
UNCHECKED = {
    "name_map": "YAML: roslaunch parses it (rosparam), raptor_state_publisher checks it",
    "record_raw": "raptor_serial_node opens it and reports a file it cannot write",
    "record_bag": "rosbag record's path prefix",
    "camera_device": "raptor_camera opens it and says what it cannot open",
    "tf_publisher": "launch/tf_publisher.launch refuses any other name",
    "altimeter_topic": "a topic name: raptor_clearance subscribes to it and reports silence",
}
#: Arguments checked as the internal argument they become in the launch file: mesh_url
#: (mesh_dir as a URL), rviz_file (rviz_config's file, for auto).
CHECKED_AS = {"mesh_dir": "mesh_url", "rviz_config": "rviz_file"}


def check_combination(values):
    """Arguments that would be ignored with this source are refused: the launch would not
    do what was asked (display.launch)."""
    if given("camera_info_url", values.get("camera_info_url", "")) and \
            values.get("camera", "false").lower() not in ("true", "1"):
        raise BadArgument("camera_info_url:=%s: only camera:=true uses it (camera:=%s)"
                          % (values["camera_info_url"], values.get("camera", "false")))
    source = values.get("source")
    if source is None:
        return
    for name, used_by in (("port", "serial"), ("baud", "serial"), ("faults", "emulator")):
        if given(name, values.get(name, "")) and source != used_by:
            raise BadArgument("%s:=%s: only source:=%s uses it (source:=%s)"
                              % (name, values[name], used_by, source))


def check_data_files():
    """BadArgument (one line, file and key) for the first bad file of config/raptor/,
    read as the nodes read it: a bad file stops the launch before a node starts, instead
    of one node exiting (and respawning) while the rest of the display runs without it."""
    try:
        for name in validation.SCHEMAS:
            data_files.load_yaml(name)
        registry = joints.load()
        link_settings.load()
        health.sensors_from_yaml(data_files.load_yaml("sensors.yaml"), registry)
        health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))
    except DataFileError as error:
        raise BadArgument(str(error)) from None


def check(launch_file, pairs):
    """BadArgument (one line) for the first bad data file, or the first bad argument of
    NAME=VALUE pairs."""
    check_data_files()
    values = {}
    for pair in pairs:
        name, equals, value = pair.partition("=")
        if not equals or name not in CHECKS:
            raise BadArgument("%r: not NAME=VALUE of a checked argument (%s)"
                              % (pair, ", ".join(sorted(CHECKS))))
        values[name] = value
    for name, value in values.items():
        try:
            CHECKS[name](value)
        except argparse.ArgumentTypeError as error:
            raise BadArgument("%s:=%s: %s" % (name, value, error)) from None
    check_combination(values)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv:
        sys.stderr.write("usage: raptor_check_launch LAUNCH_FILE NAME=VALUE ...\n")
        return arguments.EXIT_BAD_INPUT
    try:
        check(argv[0], argv[1:])
    except BadArgument as error:
        sys.stderr.write("%s: %s\n" % (argv[0], error))
        return arguments.EXIT_BAD_INPUT
    return 0


if __name__ == "__main__":
    sys.exit(main())
