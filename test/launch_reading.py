"""The package's launch files as roslaunch reads them, read in the test's process.

Each command line of roslaunch (--nodes, --dump-params, --args) reads the whole file
again, the argument check and xacro included: 1 to 1.5 s each, and the three commands
of the same arguments read the same. Here roslaunch's own loader reads each file and
set of arguments once for the process (test/package/test_launch.py checks that the
three commands print what this gives). The commands of its <param command=...> are
shortened (commands_here): xacro runs once for each command line, as most sets of
arguments leave robot_description's the same, and the argument check is its main().
"""
import contextlib
import functools
import io
import os
import subprocess
import sys

import rosgraph
import rosgraph.names

from conftest import PACKAGE_DIR


@functools.lru_cache(maxsize=None)
def reading(launch_file, args):
    """roslaunch's reading of launch/launch_file with args (a tuple), as --dump-params
    reads it (no roscore.xml: its /rosdistro and /rosversion are not the file's); raises
    roslaunch's RLException, as its commands would print it, when the file refuses
    them. Kept for the process: the same arguments are asked about by several tests."""
    import roslaunch.config      # roslaunch's Python API: only the launch tests need it
    import roslaunch.xmlloader
    config = roslaunch.config.ROSLaunchConfig()
    with commands_here():
        roslaunch.xmlloader.XmlLoader().load(os.path.join(PACKAGE_DIR, "launch", launch_file),
                                             config, argv=list(args), verbose=False)
    return config


class _Ran(object):
    """What roslaunch's loader asks of the Popen of a <param command=...>."""

    def __init__(self, stdout, returncode):
        self.stdout_bytes, self.returncode = stdout, returncode

    def communicate(self):
        return self.stdout_bytes, None


#: {xacro's command line: _Ran}, for the process.
_XACRO_RUNS = {}
#: The argument check that display.launch and replay.launch run first: $(find raptor_viz)
#: gives catkin's relay of scripts/raptor_check_launch in the devel space.
CHECKER = "raptor_check_launch"


def _check_here(argv):
    """scripts/raptor_check_launch (`sys.exit(main())`) as its main() in this process:
    its exit status, and its lines written to this process's stderr, as the script's
    go to the stderr it inherits from roslaunch."""
    from raptor_viz.cli import check_launch_args
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        code = check_launch_args.main(list(argv))
    sys.stderr.write(err.getvalue())
    return _Ran(b"", code or 0)


@contextlib.contextmanager
def commands_here():
    """While roslaunch's loader runs a file's <param command=...>: xacro runs once for
    each command line (its files do not change during the tests) and its output is given
    again; the argument check is its main() here (a Python start and its imports, 0.4 s,
    saved on each reading; the launch tests run the script itself through roslaunch);
    every other command runs as roslaunch runs it."""
    real = subprocess.Popen

    def popen(command, *args, **kwargs):
        if not (isinstance(command, list) and kwargs == {"stdout": subprocess.PIPE}
                and not args):
            return real(command, *args, **kwargs)
        if os.path.basename(command[0]) == CHECKER:
            return _check_here(command[1:])
        if os.path.basename(command[0]) == "xacro":
            key = tuple(command)
            if key not in _XACRO_RUNS:
                process = real(command, stdout=subprocess.PIPE)
                _XACRO_RUNS[key] = _Ran(process.communicate()[0], process.returncode)
            return _XACRO_RUNS[key]
        return real(command, *args, **kwargs)
    subprocess.Popen = popen
    try:
        yield
    finally:
        subprocess.Popen = real


def node_list(launch_file, *args):
    """What `roslaunch --nodes raptor_viz launch_file args` prints."""
    from roslaunch import node_args
    return node_args.get_node_list(reading(launch_file, args))


def params(launch_file, *args):
    """{name: value} of the parameters launch_file sets (`roslaunch --dump-params`)."""
    return {str(name): param.value
            for name, param in reading(launch_file, args).params.items()}


def node_command(name, launch_file, *args):
    """The command line `roslaunch --args=name raptor_viz launch_file args` prints: the
    environment the node gets beyond this one's, then its command."""
    import roslaunch.core
    from roslaunch import node_args
    (node,) = [node for node in reading(launch_file, args).nodes
               if rosgraph.names.ns_join(node.namespace, node.name) == name]
    machine = roslaunch.core.local_machine()
    env = roslaunch.core.setup_env(node, machine, rosgraph.get_master_uri())
    return " ".join(['%s="%s"' % (key, value) for key, value in env.items()
                     if value != os.environ.get(key)]
                    + node_args.create_local_process_args(node, machine))
