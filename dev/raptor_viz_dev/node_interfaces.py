"""What each raptor_viz node publishes, subscribes and serves, as the ROS master sees it
while the display runs: the table of docs/architecture.md ("The nodes' interfaces").

The interfaces are facts of the code (the publishers, subscribers and services each
node's main() makes), so they are read from a running display, not written by hand:
`make docs` starts display.launch headless with every part on (OBSERVED_ARGS) on a
master of its own and writes the table; check_liveness, which runs the same display
(test/liveness.test), compares the table of what it sees with the doc's.

Left out: what every rospy node has (/rosout, its get_loggers and set_logger_level
services) and nodes that are not raptor_viz's.

Development tool (not installed).
"""
import os
import signal
import subprocess
import tempfile
import time
import xmlrpc.client

from raptor_viz_dev import offscreen

#: display.launch with every raptor_viz node it can start, without a screen: the
#: arguments of test/liveness.test (a camera whose device is missing still reports).
OBSERVED_ARGS = ("rviz:=false", "vehicle:=generic_workclass", "preview:=true",
                 "ghost:=true", "camera:=true",
                 "camera_device:=/tmp/raptor_node_interfaces_no_camera.avi")
#: Every rospy node's own: not part of what a node of ours offers.
COMMON_TOPICS = {"/rosout"}
COMMON_SERVICE_SUFFIXES = ("/get_loggers", "/set_logger_level")
#: How long the graph must stay the same to count as complete, and how long to wait.
SETTLED_S = 3.0
START_TIMEOUT_S = 90.0


def interfaces(system_state, nodes):
    """{node: (published topics, subscribed topics, services)} of the named nodes (no
    leading slash), each a sorted tuple, from the master's getSystemState."""
    publishers, subscribers, services = system_state
    found = {node: (set(), set(), set()) for node in nodes}
    for column, entries in enumerate((publishers, subscribers, services)):
        for name, owners in entries:
            for owner in owners:
                owner = owner.lstrip("/")
                if owner not in found or name in COMMON_TOPICS:
                    continue
                if column == 2 and name.endswith(COMMON_SERVICE_SUFFIXES):
                    continue
                found[owner][column].add(name)
    return {node: tuple(tuple(sorted(names)) for names in columns)
            for node, columns in found.items()}


def table(found):
    def names(topics):
        return "<br>".join("`%s`" % topic for topic in topics) or "-"
    rows = ["| node | publishes | subscribes | serves |", "|---|---|---|---|"]
    for node in sorted(found):
        published, subscribed, served = found[node]
        rows.append("| `%s` | %s | %s | %s |" % (node, names(published), names(subscribed),
                                                  names(served)))
    return "\n".join(rows) + "\n"


def expected_nodes(master):
    """The raptor_viz nodes display.launch started: raptor_watch's list, and itself."""
    code, _, watched = master.getParam("/node_interfaces", "/raptor_watch/expected")
    return (watched.split() + ["raptor_watch"]) if code == 1 else None


def observe(timeout=START_TIMEOUT_S):
    """{node: interfaces} of a display started for the purpose; RuntimeError with the
    launch's log when it does not settle."""
    port = offscreen.free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    env.pop("ROS_NAMESPACE", None)
    log = tempfile.NamedTemporaryFile(prefix="node_interfaces_", suffix=".log", delete=False)
    launch = subprocess.Popen(["roslaunch", "-p", str(port), "raptor_viz", "display.launch"]
                              + list(OBSERVED_ARGS), env=env, stdout=log,
                              stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                              start_new_session=True)
    master = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"])
    try:
        found, since = None, None
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and launch.poll() is None:
            time.sleep(0.5)
            try:
                nodes = expected_nodes(master)
                now = interfaces(master.getSystemState("/node_interfaces")[2], nodes or [])
            except OSError:
                continue
            if not nodes or not all(any(columns) for columns in now.values()):
                continue           # not every node has registered yet
            if now != found:
                found, since = now, time.monotonic()
            elif time.monotonic() - since >= SETTLED_S:
                return found
        raise RuntimeError("display.launch did not settle within %.0f s (log: %s)"
                           % (timeout, log.name))
    finally:
        stop(launch)
        log.close()


def stop(process):
    """SIGINT to the launch's process group (roslaunch stops its nodes and its master),
    then SIGKILL."""
    if process.poll() is not None:
        return
    os.killpg(process.pid, signal.SIGINT)
    try:
        process.wait(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()
