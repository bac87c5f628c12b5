"""A node given a bad parameter of its own says so in one line naming it, and exits 2
(run by hand; under roslaunch it stays down saying it on /diagnostics, as for a bad data
file: nodes/reporting.py): never a traceback from float() in main().

Each node is run with rosrun against a roscore of the test's own (ros_graph.py)."""
import re
import subprocess

import pytest

from conftest import expand_xacro
from raptor_viz.model.data_errors import EXIT_BAD_DATA
from ros_graph import Graph, machine_env, new_master_uri, set_param, start_roscore

TOPSIDE = "127.0.0.1"
#: rospy's start and one parameter read, on two busy cores.
REFUSAL_S = 60.0


@pytest.fixture(scope="module")
def master_env(tmp_path_factory):
    graph = Graph()
    uri = new_master_uri(TOPSIDE)
    env = machine_env(TOPSIDE, uri, str(tmp_path_factory.mktemp("ros_home")))
    start_roscore(graph, env)
    set_param(uri, "/robot_description", expand_xacro())
    yield env
    graph.stop_all()


@pytest.mark.parametrize("node, argument, line", [
    ("raptor_tracer", "_window:=0", "raptor_tracer: ~window: must be a number > 0, not '0'"),
    ("raptor_tracer", "_rate:=fast", "raptor_tracer: ~rate: 'fast' is not a number"),
    ("raptor_camera", "_rate:=-15", "raptor_camera: ~rate: must be a number > 0, not '-15'"),
    ("raptor_sim_publisher", "_rate:=nan",
     "raptor_sim_publisher: ~rate: 'nan' is not a number"),
    ("raptor_sim_publisher", "_motion:=dance",
     "raptor_sim_publisher: ~motion: unknown motion 'dance'"),
    ("raptor_serial_node", "_status_rate:=0",
     "raptor_serial_node: ~status_rate: must be a number > 0, not '0'"),      # a logfatal
])
def test_a_bad_parameter_is_one_line_naming_it_and_exit_2(master_env, node, argument, line):
    # a name of its own: rosrun leaves the private parameter on the master
    name = "%s_refused_%s" % (node, re.sub(r"\W", "_", argument.split(":=")[0]))
    result = subprocess.run(["rosrun", "raptor_viz", node, argument, "__name:=" + name],
                            env=master_env,
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, timeout=REFUSAL_S)
    assert result.returncode == EXIT_BAD_DATA, result.stderr
    assert "Traceback" not in result.stderr, result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and line in lines[0], result.stderr
