"""The package's launch files as roslaunch reads them, read in the test's process.

Each command line of roslaunch (--nodes, --dump-params, --args) reads the whole file
again, the argument check and xacro included: 1 to 1.5 s each, and the three commands
of the same arguments read the same. Here roslaunch's own loader reads each file and
set of arguments once for the process (test/package/test_launch.py checks that the
three commands print what this gives).
"""
import functools
import os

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
    roslaunch.xmlloader.XmlLoader().load(os.path.join(PACKAGE_DIR, "launch", launch_file),
                                         config, argv=list(args), verbose=False)
    return config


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
