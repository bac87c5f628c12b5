"""The launch files, parsed without a master (roslaunch --nodes, --dump-params):
display.launch starts the nodes each source needs, and only those; description.launch is
the one place that loads robot_description; every launch argument is documented, and
checked before anything starts; the nodes a display cannot do without are required.

What a launch file starts and sets is read in this process with roslaunch's own loader,
once for each set of arguments (test/launch_reading.py); a test checks that roslaunch's
--nodes, --dump-params and --args print what that reading gives. The refused arguments
of display.launch and replay.launch are read so too (the checker's one line on stderr);
the mesh check's and a misspelt tf_publisher's refusals, and the real launches, go
through roslaunch itself."""
import ast
import glob
import os
import re
import select
import signal
import subprocess
import time
import xml.etree.ElementTree as ET

import pytest
import rosgraph
import yaml

from launch_reading import node_command, node_list as launch_nodes, params, reading
from raptor_viz_dev import offscreen

PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DESCRIPTION_LAUNCH = os.path.join(PACKAGE_DIR, "launch", "description.launch")
MODEL_XACRO = os.path.join(PACKAGE_DIR, "urdf", "raptor.urdf.xacro")


def package_files(*patterns):
    return sorted(path for pattern in patterns
                  for path in glob.glob(os.path.join(PACKAGE_DIR, pattern)))


LAUNCH_FILES = package_files("launch/*.launch", "bench/launch/*.launch")
ROSTEST_FILES = package_files("test/*.test")


def relative(path):
    return os.path.relpath(path, PACKAGE_DIR)


def roslaunch(option, launch_file, *args):
    result = subprocess.run(["roslaunch", option, "raptor_viz", launch_file] + list(args),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, check=False)
    return result.returncode, result.stdout.decode()


def nodes(*args):
    return roslaunch("--nodes", "display.launch", *args)


def node_list(*args):
    """What `roslaunch --nodes raptor_viz display.launch args` prints."""
    return launch_nodes("display.launch", *args)


def node_set(*args):
    return set(node_list(*args))


def canonical(xml_text):
    """The XML without comments or whitespace between elements, for comparison."""
    return ET.canonicalize(xml_data=xml_text, strip_text=True)


def test_roslaunch_s_commands_print_what_the_tests_read():
    """`reading` is roslaunch's own: --nodes, --dump-params and --args print the same."""
    args = ("source:=serial", "ghost:=true", "camera:=true")
    code, listed = nodes(*args)
    assert code == 0, listed
    assert listed.split() == node_list(*args)
    code, dumped = roslaunch("--dump-params", "display.launch", *args)
    assert code == 0, dumped
    assert yaml.safe_load(dumped) == params("display.launch", *args)
    for name in (GHOST, "/rviz"):
        code, command = roslaunch("--args=" + name, "display.launch", *args)
        assert code == 0, command
        assert command.strip() == node_command(name, "display.launch", *args)


@pytest.mark.parametrize("source", ["emulator", "serial"])
def test_live_sources_turn_every_frame_into_tf_with_raptor_state_publisher(source):
    started = node_set("source:=" + source)
    assert {"/raptor_serial_node", "/raptor_state_publisher"} <= started
    assert not started & {"/robot_state_publisher", "/joint_state_publisher"}


@pytest.mark.parametrize("source, feeder", [("sim", "/raptor_sim_publisher"),
                                            ("gui", "/joint_state_publisher")])
def test_sim_and_gui_keep_the_thesis_stack(source, feeder):
    started = node_set("source:=" + source)
    assert {feeder, "/robot_state_publisher"} <= started
    assert "/raptor_state_publisher" not in started


def test_robot_state_publisher_can_take_the_live_path_back():
    started = node_set("tf_publisher:=robot_state_publisher")
    assert "/robot_state_publisher" in started and "/raptor_state_publisher" not in started


def test_a_misspelt_tf_publisher_is_refused_not_ignored():
    code, output = nodes("tf_publisher:=robot_state_publishr")
    assert code != 0 and "robot_state_publishr" in output


GHOST = "/raptor_command_state_publisher"


@pytest.mark.parametrize("source", ["emulator", "serial"])
def test_ghost_puts_the_live_command_on_tf_under_its_own_prefix(source):
    started = node_set("source:=" + source, "ghost:=true")
    assert {GHOST, "/raptor_state_publisher", "/raptor_serial_node"} <= started
    command = node_command(GHOST, "display.launch", "source:=" + source, "ghost:=true")
    assert command.split()[0].endswith("/raptor_state_publisher")
    assert "joint_states:=raptor/command" in command.split()
    assert params("display.launch", "source:=" + source,
                  "ghost:=true")[GHOST + "/frame_prefix"] == "command/"


@pytest.mark.parametrize("args", [[], ["ghost:=false"], ["source:=serial", "ghost:=false"],
                                  ["source:=sim", "ghost:=true"],
                                  ["source:=gui", "ghost:=true"]])
def test_no_ghost_unless_asked_for_and_live(args):
    started = node_set(*args)
    assert GHOST not in started
    assert not any(name.endswith("/frame_prefix") for name in params("display.launch", *args))


def test_description_launch_sets_only_robot_description():
    loaded = params("description.launch")
    assert set(loaded) == {"/robot_description"}
    assert '<robot name="raptor"' in loaded["/robot_description"]
    # Its defaults are the bare xacro call's (the comments hold the file's path: ignored).
    bare = subprocess.run(["xacro", MODEL_XACRO], stdout=subprocess.PIPE, check=True)
    assert canonical(loaded["/robot_description"]) == canonical(bare.stdout.decode())


def test_description_launch_mounts_the_arm_on_a_parent_link():
    urdf = ET.fromstring(params("description.launch", "parent:=rov_frame",
                                "mount_xyz:=0.1 0 -0.2")["/robot_description"])
    assert "rov_frame" in [link.get("name") for link in urdf.findall("link")]
    mounts = [joint for joint in urdf.findall("joint")
              if joint.find("parent").get("link") == "rov_frame"]
    assert len(mounts) == 1, [joint.get("name") for joint in mounts]
    (mount,) = mounts
    assert mount.get("type") == "fixed"
    assert mount.find("child").get("link") == "base_link"
    origin = mount.find("origin")
    assert [float(v) for v in origin.get("xyz").split()] == pytest.approx([0.1, 0.0, -0.2])
    assert [float(v) for v in origin.get("rpy").split()] == pytest.approx([0.0, 0.0, 0.0])


@pytest.fixture
def mesh_copy(tmp_path):
    """A folder of the user's own meshes: links to every generated one."""
    folder = tmp_path / "raptor_stl"
    folder.mkdir()
    for path in glob.glob(os.path.join(PACKAGE_DIR, "meshes", "visual", "*.stl")):
        os.symlink(path, folder / os.path.basename(path))
    return folder


@pytest.fixture
def bag(tmp_path):
    """A file for replay.launch's bag:= (roslaunch only reads the launch file)."""
    path = tmp_path / "dive.bag"
    path.write_bytes(b"")
    return str(path)


@pytest.mark.parametrize("launch_file", ["display.launch", "replay.launch"])
@pytest.mark.parametrize("form", ["file://%s", "%s"])
def test_the_displays_pass_mesh_dir_on_to_the_description(launch_file, form, mesh_copy, bag):
    """A file:// URL, or an absolute path (made a file:// URL)."""
    args = ["bag:=" + bag] if launch_file == "replay.launch" else []
    urdf = params(launch_file, "mesh_dir:=" + form % mesh_copy, *args)["/robot_description"]
    meshes = [mesh.get("filename") for mesh in ET.fromstring(urdf).iter("mesh")]
    assert meshes and all(name.startswith("file://%s/" % mesh_copy) for name in meshes), meshes


def declared_args(root):
    """The <arg> declarations under root: not the <arg>s an <include> passes on."""
    for child in root:
        if child.tag == "arg":
            yield child
        if child.tag != "include":
            yield from declared_args(child)


def test_every_launch_argument_has_a_doc():
    undocumented, count = [], 0
    for path in LAUNCH_FILES:
        for arg in declared_args(ET.parse(path).getroot()):
            count += 1
            if not (arg.get("doc") or "").strip():
                undocumented.append("%s: %s" % (relative(path), arg.get("name")))
    assert count > 20, count  # the files were found and read
    assert not undocumented, "no doc=: " + ", ".join(undocumented)


# xacro as a command: `xacro ...`, `$(find xacro)/xacro ...`, `xacro.py ...`.
XACRO_COMMAND = re.compile(r"(?:^|[\s/])xacro(?:\.py)?(?:\s|$)")


def xacro_commands(path):
    """The attribute values in path that run xacro (doc= text is prose, not a command)."""
    return [value for element in ET.parse(path).iter()
            for name, value in element.attrib.items()
            if name != "doc" and XACRO_COMMAND.search(value)]


def test_only_description_launch_runs_xacro():
    assert xacro_commands(DESCRIPTION_LAUNCH)  # the pattern finds the one that exists
    others = [path for path in LAUNCH_FILES + ROSTEST_FILES if path != DESCRIPTION_LAUNCH]
    assert len(others) > 10, others
    offenders = {relative(path): xacro_commands(path) for path in others
                 if xacro_commands(path)}
    assert not offenders, "include launch/description.launch instead: %s" % offenders


def imports_dev(script):
    """True if the Python script imports raptor_viz_dev (not merely names it)."""
    with open(script) as stream:
        tree = ast.parse(stream.read(), script)
    names = [alias.name for node in ast.walk(tree) if isinstance(node, ast.Import)
             for alias in node.names]
    names += [node.module or "" for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)]
    return any(name.split(".")[0] == "raptor_viz_dev" for name in names)


def test_rostests_whose_check_imports_raptor_viz_dev_put_dev_on_the_path():
    checked = 0
    for path in ROSTEST_FILES:
        root = ET.parse(path).getroot()
        scripts = [os.path.join(PACKAGE_DIR, "test", "rostest", test.get("type"))
                   for test in root.iter("test")]
        if not any(imports_dev(script) for script in scripts):
            continue
        checked += 1
        paths = [env.get("value", "").split(":") for env in root.findall("env")
                 if env.get("name") == "PYTHONPATH"]
        assert any(value[0] == "$(find raptor_viz)/dev" for value in paths), relative(path)
    assert checked >= 2, checked  # rviz_render.test and console.test at least


# -- every launch argument is checked before anything starts -------------------------------

#: How long roslaunch may take to refuse (it reads the file, runs the checker): generous
#: for a loaded machine; it takes about 1 s.
REFUSAL_S = 30


def refused(launch_file, *args, option="--nodes"):
    """(exit status, the checker's lines, all output) of roslaunch refusing the args."""
    result = subprocess.run(["roslaunch", option, "raptor_viz", launch_file] + list(args),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            timeout=REFUSAL_S, check=False)
    output = result.stdout.decode(errors="replace")
    ours = [line for line in output.splitlines() if line.startswith(launch_file + ": ")]
    return result.returncode, ours, output


def refused_reading(capfd, launch_file, *args):
    """(the checker's lines, its stderr) of reading launch_file with args in this process
    (launch_reading.py), which must fail. roslaunch's own exit status and output for a
    refused argument are checked through the command by the mesh check's test below and
    by the misspelt tf_publisher's."""
    import roslaunch.core
    with pytest.raises(roslaunch.core.RLException):
        reading(launch_file, tuple(args))
    output = capfd.readouterr().err
    return [text for text in output.splitlines() if text.startswith(launch_file + ": ")], output


@pytest.mark.parametrize("args, line", [
    (["source:=bogus"], "source:=bogus: must be one of emulator, serial, sim, gui"),
    (["source:=serial", "baud:=abc"], "baud:=abc: 'abc' is not a whole number"),
    (["source:=serial", "baud:=0"], "baud:=0: must be a whole number > 0"),
    (["source:=serial", "baud:=1e6"], "baud:=1e6: '1e6' is not a whole number"),
    (["rate:=0"], "rate:=0: must be a number > 0"),
    (["rate:=-5"], "rate:=-5: must be a number > 0"),
    (["rate:=nan"], "rate:=nan: 'nan' is not a number"),
    (["rate:=1_0"], "rate:=1_0: '1_0' is not a number"),
    (["motion:=dance"], "motion:=dance: unknown motion 'dance'"),
    (["faults:=bogus"], "faults:=bogus: bad fault 'bogus'"),
    (["faults:=freeze@1+1:knee"], "unknown joint 'knee'"),
    (["faults:=close@2"], "needs +DURATION"),
    (["source:=serial", "faults:=close@1+1"], "faults:=close@1+1: only source:=emulator uses it"),
    (["port:=/dev/ttyUSB1"], "port:=/dev/ttyUSB1: only source:=serial uses it"),
    (["mesh_dir:=/nowhere"], "mesh_dir:=file:///nowhere: 9 of the URDF's mesh files missing"),
    (["mesh_dir:=package://raptor_viz/urdf"], "base.stl"),
    (["mesh_dir:=package://no_such_package/meshes"], "no ROS package 'no_such_package'"),
    (["mesh_dir:=meshes/visual"], "not a package:// or file:// URL or an absolute path"),
    (["rviz_config:=/nowhere.rviz"], "rviz_config:=/nowhere.rviz: /nowhere.rviz: no such file"),
    (["ghost:=maybe"], "ghost:=maybe: must be true or false"),
    (["rviz:=yes"], "rviz:=yes: must be true or false"),
    (["tracer_window:=0"], "tracer_window:=0: must be a number > 0"),
    (["camera_rate:=-1"], "camera_rate:=-1: must be a number > 0"),
])
def test_a_bad_display_argument_is_one_line_and_nothing_starts(args, line, capfd):
    ours, output = refused_reading(capfd, "display.launch", *args)
    assert len(ours) == 1 and line in ours[0], output
    assert "Traceback" not in output


@pytest.mark.parametrize("args, line", [
    (["bag:=/nowhere/dive.bag"], "bag:=/nowhere/dive.bag: /nowhere/dive.bag: no such file"),
    (["bag:=/tmp"], "bag:=/tmp: /tmp: is a directory"),
    (["rate:=0"], "rate:=0: must be a number > 0"),
    (["mesh_dir:=/nowhere"], "mesh_dir:=file:///nowhere: 9 of the URDF's mesh files missing"),
])
def test_a_bad_replay_argument_is_one_line_and_nothing_starts(args, line, bag, capfd):
    given = {arg.split(":=")[0] for arg in args}
    ours, output = refused_reading(capfd, "replay.launch", *(args if "bag" in given
                                                             else ["bag:=" + bag] + args))
    assert len(ours) == 1 and line in ours[0], output


def test_the_mesh_check_names_only_the_missing_files(mesh_copy):
    os.remove(mesh_copy / "link-8.stl")
    code, ours, output = refused("display.launch", "mesh_dir:=file://%s" % mesh_copy)
    assert code != 0 and len(ours) == 1, output
    assert "Traceback" not in output
    assert ours[0].endswith("1 of the URDF's mesh files missing or unreadable in %s: link-8.stl"
                            % mesh_copy), ours


@pytest.mark.parametrize("args", [[], ["source:=serial", "port:=/dev/ttyUSB1", "baud:=115200"],
                                  ["source:=sim", "motion:=sweep:wrist_pitch"],
                                  ["faults:=freeze@10+5:wrist_pitch close@20+2", "rate:=500"]])
def test_good_arguments_pass_the_check(args):
    started = node_set(*args)
    assert "/raptor_state_publisher" in started or "/robot_state_publisher" in started


def test_a_bad_argument_stops_a_real_launch_before_any_node_starts():
    """roslaunch itself (not --nodes), with a master port of its own: it exits at once,
    starting neither a master nor a node."""
    port = offscreen.free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    started = time.monotonic()
    result = subprocess.run(["roslaunch", "-p", str(port), "raptor_viz", "display.launch",
                             "rate:=0", "rviz:=false"], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, env=env, timeout=REFUSAL_S, check=False)
    output = result.stdout.decode(errors="replace")
    assert result.returncode != 0, output
    assert "display.launch: rate:=0: must be a number > 0" in output
    assert "process[" not in output and "started roslaunch server" not in output, output
    # roslaunch's own notice follows; it quotes the <param> as written: a short one
    assert "$(arg source)" not in output, output
    assert time.monotonic() - started < REFUSAL_S


def test_the_check_runs_before_the_description_is_loaded():
    """First in the file, so that nothing else runs (xacro included) for a bad argument."""
    root = ET.parse(os.path.join(PACKAGE_DIR, "launch", "display.launch")).getroot()
    elements = [child for child in root if child.tag != "arg"]
    assert "raptor_check_launch" in elements[0].get("command", "")


# -- serial.yaml's port and baud are the defaults -------------------------------------------

def test_serial_yaml_s_port_and_baud_are_not_overridden_unless_given():
    loaded = params("display.launch", "source:=serial")
    assert "/raptor_serial_node/port" not in loaded and "/raptor_serial_node/baud" not in loaded
    given = params("display.launch", "source:=serial", "port:=1234", "baud:=115200")
    assert given["/raptor_serial_node/port"] == "1234"          # a string, as a device name
    assert given["/raptor_serial_node/baud"] == 115200
    emulated = params("display.launch")
    assert emulated["/raptor_serial_node/port"].startswith("/tmp/raptor_emulator_")
    assert "/raptor_serial_node/baud" not in emulated


# -- the nodes a display cannot do without are required -----------------------------------

def launch_config(launch_file, *args):
    """roslaunch's own reading of the file: its nodes, with required and respawn."""
    return {node.name: node for node in reading(launch_file, args).nodes}


@pytest.mark.parametrize("args, required", [
    ([], {"raptor_emulator"}),
    (["source:=serial"], set()),
    (["source:=sim"], {"raptor_sim_publisher"}),
    (["source:=gui"], {"joint_state_publisher"}),
    (["use_joint_state_publisher:=true"], {"raptor_emulator", "joint_state_publisher"}),
])
def test_the_source_is_required_and_every_raptor_viz_node_respawns(args, required):
    """The source ends the display when it ends (it only stops on an error); every
    other part is started again a second after it dies (issue 20), and named by the
    watchers meanwhile."""
    started = launch_config("display.launch", "preview:=true", "camera:=true",
                            "ghost:=true", *args)
    assert {name for name, node in started.items() if node.required} == required
    ours = [node for name, node in started.items()
            if node.package in ("raptor_viz", "robot_state_publisher")
            and name not in required]
    assert len(ours) >= 6
    for node in ours:
        assert node.respawn and not node.required, node.name
        assert node.respawn_delay >= 1.0, node.name


def test_a_dead_emulator_stops_the_whole_launch():
    """required="true": the emulator killed, roslaunch shuts everything down and exits
    instead of running on with a link that waits for frames forever."""
    port = offscreen.free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    args = ["raptor_viz", "display.launch", "rviz:=false", "tracer:=false"]
    nodes = node_set(*args[2:])
    launch = subprocess.Popen(["roslaunch", "-p", str(port)] + args, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, env=env, start_new_session=True)
    output = []

    def read_until(done, timeout):
        """Reads roslaunch's output until done(text) or the timeout; never blocks past it
        (its nodes keep the pipe open after roslaunch itself has gone)."""
        deadline = time.monotonic() + timeout
        while not done("".join(output)) and time.monotonic() < deadline:
            ready, _, _ = select.select([launch.stdout], [], [], 0.2)
            if ready:
                chunk = os.read(launch.stdout.fileno(), 65536)
                if not chunk and launch.poll() is not None:
                    break
                output.append(chunk.decode(errors="replace"))
        return "".join(output)

    try:
        # every node started first: roslaunch hangs ("cannot add process ... after process
        # monitor has been shut down") if a required node dies while it still starts others
        # (rosout, the master's, is not one of --nodes: counting it killed the emulator
        # one node early, and roslaunch crashed and left its master running)
        text = read_until(lambda t: len(re.findall(r"process\[(?!rosout-)\S+\]: started "
                                                   r"with pid", t)) >= len(nodes), 90)
        found = re.search(r"process\[raptor_emulator-\d+\]: started with pid \[(\d+)\]", text)
        assert found, text
        killed = time.monotonic()
        os.kill(int(found.group(1)), signal.SIGKILL)
        text = read_until(lambda t: re.search(r"REQUIRED process \[raptor_emulator-\d+\] has "
                                              r"died", t), 60)
        assert re.search(r"REQUIRED process \[raptor_emulator-\d+\] has died", text), text
        launch.wait(timeout=60)
        assert time.monotonic() - killed < 60
    finally:
        if launch.poll() is None:          # SIGINT: roslaunch stops its nodes (their own
            os.killpg(launch.pid, signal.SIGINT)   # sessions: a SIGKILL would orphan them)
            try:
                launch.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(launch.pid, signal.SIGKILL)
                launch.wait()
        # roslaunch gone, its master may not be (a roslaunch that crashes leaves it, in a
        # session of its own): asked for its pid on this test's port, it is stopped
        try:
            os.kill(rosgraph.Master("/test_launch", master_uri=env["ROS_MASTER_URI"])
                    .getPid(), signal.SIGTERM)
        except (OSError, rosgraph.MasterException):
            pass


# -- rviz's configuration: the Camera display only with the camera ---------------------------

def rviz_file(launch_file, *args):
    command = node_command("/rviz", launch_file, *args)
    return os.path.basename(command.split("-d", 1)[1].split()[0])


def test_rviz_shows_the_camera_display_only_with_the_camera(bag):
    assert rviz_file("display.launch") == "raptor.rviz"
    assert rviz_file("display.launch", "camera:=true") == "raptor_camera.rviz"
    assert rviz_file("replay.launch", "bag:=" + bag) == "raptor.rviz"
    assert rviz_file("replay.launch", "bag:=" + bag, "camera:=true") == "raptor_camera.rviz"


def test_rviz_shows_the_preview_displays_only_with_the_preview():
    """Without raptor_preview nothing feeds the preview's displays: they come with
    preview:=true only."""
    assert rviz_file("display.launch") == "raptor.rviz"
    assert rviz_file("display.launch", "preview:=true") == "raptor_preview.rviz"
    assert rviz_file("display.launch", "preview:=true", "camera:=true") == \
        "raptor_camera_preview.rviz"
    loaded = params("display.launch", "console:=true", "camera:=true", "preview:=true")
    assert os.path.basename(loaded["/raptor_console/rviz_config"]) == "raptor_preview.rviz"


def test_the_console_shows_the_camera_in_its_own_panel_not_in_its_rviz():
    loaded = params("display.launch", "console:=true", "camera:=true")
    assert os.path.basename(loaded["/raptor_console/rviz_config"]) == "raptor.rviz"


def test_a_given_rviz_config_is_used_as_it_is(tmp_path):
    mine = tmp_path / "mine.rviz"
    mine.write_text("Panels: []\n")
    assert rviz_file("display.launch", "camera:=true", "rviz_config:=%s" % mine) == "mine.rviz"


#: The arguments a user must give: nothing else may be listed as required.
REQUIRED = {"replay.launch": ["bag"]}


@pytest.mark.parametrize("launch_file", [os.path.basename(p) for p in LAUNCH_FILES
                                         if p.startswith(os.path.join(PACKAGE_DIR, "launch"))])
def test_ros_args_lists_optional_arguments_as_optional_with_no_machine_path(launch_file):
    """roslaunch lists an argument whose default is empty as required: the defaults that
    mean "not given" are words (none, config, cad, auto), and none is a path of this
    machine."""
    code, output = roslaunch("--ros-args", launch_file)
    assert code == 0, output
    required = output.split("Required Arguments:", 1)[1].split("Optional Arguments:")[0] \
        if "Required Arguments:" in output else ""
    names = [line.split(":")[0].strip() for line in required.splitlines() if line.strip()]
    assert names == REQUIRED.get(launch_file, []), output
    assert PACKAGE_DIR not in output and os.path.realpath(PACKAGE_DIR) not in output, output


@pytest.mark.parametrize("args", [
    ["vehicle:=", "mesh_rpy:=", "faults:=", "camera_info_url:=", "altimeter_offset_m:="],
    ["vehicle:=none", "mesh_rpy:=cad", "faults:=none", "port:=config", "baud:=config"],
])
def test_empty_and_the_default_words_mean_the_same(args):
    """As before, empty means "not given"; the words are the defaults."""
    assert node_set(*args) == node_set()
    assert params("display.launch", *args)["/robot_description"] == \
        params("display.launch")["/robot_description"]
