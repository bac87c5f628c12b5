"""Every node's reports on /diagnostics, at the liveness rate, and what a node does that
cannot go on for bad data.

Not a node itself: each node's main() calls start() after rospy.init_node().

start(): one diagnostic_updater.Updater with the node's tasks, published every
report_period_s (config/raptor/liveness.yaml) from a timer thread, whatever the tasks
say: the reports are the node's heartbeat, and a watcher in another process
(raptor_watch, the console) names the node silent when they stop (display.liveness).
Not Updater.update()'s polling: it asks the parameter server for its period several
times a second, a blocking call on the node's own thread.

stay_down(): a node started by roslaunch that finds its data bad (a file, a parameter)
would exit, be respawned after a second, and exit again for as long as the launch runs,
with the rest of the display up and one line more in the log each time. Instead it stays
up, sends one ERROR status "Stopped" with the one line that names file and key, and does
nothing else until it is stopped: the watchers show "<PART>: <node> stopped: <line>".
Run by hand (no roslaunch), it exits with EXIT_BAD_DATA as before.
"""
import sys

import diagnostic_updater
import rospy

from raptor_viz.display import liveness
from raptor_viz.link import severity
from raptor_viz.model.data_errors import EXIT_BAD_DATA


def start(hardware_id, tasks, settings=None):
    """tasks: [(name, function(status) -> status)]. Returns the Updater; its timer stops
    with the node."""
    settings = liveness.load() if settings is None else settings
    updater = diagnostic_updater.Updater()
    updater.setHardwareID(hardware_id)
    for name, task in tasks:
        updater.add(name, task)
    rospy.Timer(rospy.Duration(settings.report_period_s), lambda _: updater.force_update())
    return updater


def started_by_roslaunch(argv=None):
    """roslaunch gives every node it starts a __log:= argument; rosrun does not."""
    return any(arg.startswith("__log:=") for arg in (sys.argv if argv is None else argv))


def stay_down(line, hardware_id="raptor", settings=None):
    """After rospy.init_node and the one line written: report `line` as this node's
    ERROR "Stopped" status until shutdown, then return EXIT_BAD_DATA. Without roslaunch:
    return it at once."""
    if not started_by_roslaunch():
        return EXIT_BAD_DATA
    rospy.logfatal("%s stays down until the data are mended and the display restarted "
                   "(not respawned: the same data would stop it again)",
                   rospy.get_name().lstrip("/"))

    def stopped(status):
        status.summary(severity.ERROR, line)
        return status
    start(hardware_id, [(liveness.STOPPED_TASK, stopped)], settings)
    rospy.spin()
    return EXIT_BAD_DATA
