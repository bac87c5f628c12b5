"""raptor_console's main(): arguments and params, the QApplication, rospy, shutdown.

Each setting is a command-line option, else a private param, else its default:
  --joint-topic / ~joint_topic     JointState topic (default raptor)
  --health-topic / ~health_topic   ArmHealth topic (default raptor/health)
  --command-topic / ~command_topic the master arm's commands, JointState (default
                                   raptor/command; "" for none): the plots' dashed curve
  --image-topic / ~image_topic     sensor_msgs/Image topic (default camera/image_raw;
                                   "" for none)
  --rviz-config / ~rviz_config     rviz file (default the package's rviz/raptor.rviz)
  --no-rviz / ~rviz:=false         no embedded rviz (plots, table and camera only)
  --rate / ~update_rate            display updates per second (default 25)
  --plot-rate / ~plot_rate         plot and table redraws per second (default 10)
  --geometry / ~geometry           WIDTHxHEIGHT+X+Y of the window (default: the screen)
  --self-report / ~self_report     write what the console shows as JSON to this file
                                   every second (for tests and monitoring)
  ~name_map                        {old joint name: registry name} for joint states of a
                                   thesis-era publisher (joint0 ...); default none
  ~watched                         space-separated node names that must report on
                                   /diagnostics (the launch's nodes): named silent in the
                                   banner when never heard; default none (every
                                   raptor_viz part heard once is watched anyway)
The "Acknowledge jumps" button calls the service raptor/acknowledge (std_srvs/Trigger).
"""
import argparse
import os
import re
import signal
import sys

import rospy

from raptor_viz.clearance import thresholds as clearance_thresholds
from raptor_viz.display import liveness
from raptor_viz.model import data_files, joints
from raptor_viz.nodes.master_watch import watch_master

DEFAULTS = {"joint_topic": "raptor", "health_topic": "raptor/health",
            "command_topic": "raptor/command",
            "image_topic": "camera/image_raw", "rviz_config": None, "rviz": True,
            "update_rate": 25.0, "plot_rate": 10.0, "geometry": "", "self_report": ""}


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="raptor_console",
        description="Operator console: rviz, live joint plots with limits, joint table, "
                    "link state and camera image of the Raptor arm.")
    parser.add_argument("--joint-topic", dest="joint_topic",
                        help="sensor_msgs/JointState topic (~joint_topic, default raptor)")
    parser.add_argument("--health-topic", dest="health_topic",
                        help="raptor_viz/ArmHealth topic (~health_topic, default raptor/health)")
    parser.add_argument("--command-topic", dest="command_topic",
                        help="sensor_msgs/JointState topic of the master arm's commands, "
                             "drawn dashed in the plots (~command_topic, default "
                             "raptor/command; '' for none)")
    parser.add_argument("--image-topic", dest="image_topic",
                        help="sensor_msgs/Image topic (~image_topic, default camera/image_raw; "
                             "'' for none)")
    parser.add_argument("--rviz-config", dest="rviz_config",
                        help="rviz file (~rviz_config, default the package's rviz/raptor.rviz)")
    parser.add_argument("--no-rviz", dest="rviz", action="store_const", const=False,
                        help="no embedded rviz (~rviz:=false)")
    parser.add_argument("--rate", dest="update_rate", type=float,
                        help="display updates per second (~update_rate, default 25)")
    parser.add_argument("--plot-rate", dest="plot_rate", type=float,
                        help="plot and table redraws per second (~plot_rate, default 10)")
    parser.add_argument("--geometry", dest="geometry",
                        help="WIDTHxHEIGHT+X+Y of the window (~geometry, default the screen)")
    parser.add_argument("--self-report", dest="self_report", metavar="PATH",
                        help="write what the console shows as JSON to PATH every second "
                             "(~self_report)")
    return parser.parse_args(argv)


def settings(args):
    """Command line, else private param, else default."""
    result = {}
    for key, default in DEFAULTS.items():
        value = getattr(args, key)
        if value is None:
            value = rospy.get_param("~" + key, default)
        result[key] = value
    if not result["rviz_config"]:
        result["rviz_config"] = os.path.join(data_files.package_dir(), "rviz", "raptor.rviz")
    return result


def parse_geometry(text):
    match = re.match(r"^(\d+)x(\d+)(?:\+(\d+)\+(\d+))?$", text or "")
    if not match:
        return None
    width, height, x, y = match.groups()
    return int(x or 0), int(y or 0), int(width), int(height)


def main(argv=None):
    argv = rospy.myargv(sys.argv if argv is None else argv)
    args = parse_args(argv[1:])
    joints.load()   # a bad joints.yaml or joint_limits.yaml: one line, exit 2, before any window
    clearance = clearance_thresholds.load()   # the same for clearance.yaml
    parts = liveness.load()                   # and liveness.yaml
    # Qt first: python_qt_binding picks the binding that rviz and pyqtgraph then share.
    from python_qt_binding.QtCore import QTimer
    from python_qt_binding.QtWidgets import QApplication
    app = QApplication(argv[:1])
    app.setApplicationName("raptor_console")
    rospy.init_node("raptor_console", disable_signals=True)
    watch_master()   # a master restarted under a running console: register again
    from raptor_viz.console import camera_bridge, palette, ros_bridge, window

    options = settings(args)
    for key in ("update_rate", "plot_rate"):
        if not float(options[key]) > 0:
            raise SystemExit("raptor_console: %s must be positive, not %r" % (key, options[key]))
    palette.apply_style(app)
    # The picture comes through the camera bridge (its stamp, camera_info and the arm
    # drawn over it), so the ros_bridge does not subscribe it too.
    image_topic = rospy.resolve_name(options["image_topic"]) if options["image_topic"] else ""
    camera = camera_bridge.CameraBridge(image_topic) if image_topic else None
    try:
        bridge = ros_bridge.RosBridge(options["joint_topic"], options["health_topic"], "",
                                      name_map=rospy.get_param("~name_map", None),
                                      command_topic=options["command_topic"],
                                      watched=rospy.get_param("~watched", ""),
                                      liveness_settings=parts)
    except ValueError as problem:
        raise SystemExit("raptor_console: %s" % problem)
    console = window.ConsoleWindow(
        bridge, joints.load(), options["rviz_config"], rospy.get_time,
        self_report=options["self_report"] or None, rviz=bool(options["rviz"]),
        update_rate=float(options["update_rate"]), image_topic=image_topic,
        plot_rate=float(options["plot_rate"]), clearance_thresholds=clearance,
        camera_source=camera)
    geometry = parse_geometry(options["geometry"])
    if geometry is None:
        area = palette.screen_geometry(app)
        geometry = area.x(), area.y(), area.width(), area.height()
    console.setGeometry(*geometry)
    console.show()
    console.arrange()

    def quit_on_signal(number, frame):
        app.quit()
    signal.signal(signal.SIGINT, quit_on_signal)
    signal.signal(signal.SIGTERM, quit_on_signal)
    watchdog = QTimer()   # also lets Python run its signal handlers while Qt waits
    watchdog.timeout.connect(lambda: app.quit() if rospy.is_shutdown() else None)
    watchdog.start(200)
    rospy.loginfo("raptor_console: joints %s, commands %s, health %s, camera %s, rviz %s",
                  bridge.topics["joints"], bridge.topics["commands"] or "(none)",
                  bridge.topics["health"],
                  image_topic or "(none)",
                  options["rviz_config"] if options["rviz"] else "off")
    code = app.exec_()
    console.write_self_report()
    bridge.close()
    if camera is not None:
        camera.close()
    rospy.signal_shutdown("console closed")
    sys.stdout.flush()
    sys.stderr.flush()
    # rviz's VisualizationFrame neither survives Python's unordered teardown (a
    # segfault) nor an explicit delete (it hangs): the report is written and rospy has
    # unregistered, so leave at once.
    os._exit(code)
