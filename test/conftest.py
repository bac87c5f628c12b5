"""Shared helpers: expand the xacro the way roslaunch does, and parse the result."""
import functools
import os
import signal
import subprocess

import pytest

# raptor_viz comes from the catkin workspace (it has the generated raptor_viz.msg) and
# raptor_viz_dev from dev/ on PYTHONPATH: tools/run-pytest sets both up.
from raptor_viz.model import urdf_model

TEST_DIR = os.path.dirname(os.path.abspath(__file__))
PACKAGE_DIR = os.path.dirname(TEST_DIR)

MODEL_XACRO = os.path.join(PACKAGE_DIR, "urdf", "raptor.urdf.xacro")
PREVIEW_XACRO = os.path.join(PACKAGE_DIR, "urdf", "raptor_preview.urdf.xacro")


def transform_stamped(stamp, x=0.1, child="tool0"):
    """A TransformStamped base_link -> child at `stamp` (s), x m along x, no rotation:
    what the tf tests feed their buffers."""
    import rospy   # only the tests that drive node code need rospy
    from geometry_msgs.msg import TransformStamped
    message = TransformStamped()
    message.header.frame_id = "base_link"
    message.child_frame_id = child
    message.header.stamp = rospy.Time.from_sec(stamp)
    message.transform.translation.x = x
    message.transform.rotation.w = 1.0
    return message


def expand_xacro(env=None, **args):
    """The URDF that `xacro raptor.urdf.xacro name:=value ...` prints. In this process's
    environment it is run once for each set of arguments and kept (0.35 s each: a
    dozen tests ask for the bare model), so a file an argument names must not change
    after it was expanded; with an env of its own, xacro runs every time."""
    if env is None:
        return _expanded(tuple(sorted(args.items())))
    return _run_xacro(env, args)


@functools.lru_cache(maxsize=None)
def _expanded(items):
    return _run_xacro(None, dict(items))


@functools.lru_cache(maxsize=None)
def expand_preview_xacro():
    """The preview arm's URDF (robot_description_preview), once per process."""
    return _run_xacro(None, {}, PREVIEW_XACRO)


@pytest.fixture(scope="session")
def preview_xml():
    return expand_preview_xacro()


@pytest.fixture(scope="session")
def arm_xml():
    return expand_xacro()


def _run_xacro(env, args, path=MODEL_XACRO):
    command = ["xacro", path] + ["%s:=%s" % item for item in sorted(args.items())]
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            env=env, check=False)
    assert result.returncode == 0, result.stderr.decode()
    return result.stdout.decode()


WATCHED_SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGCHLD)


@pytest.fixture(autouse=True)
def no_signal_handler_left_behind(request):
    """A test that calls a main() in this process must leave its signal handlers as it
    found them: a SIGTERM handler left by the emulator's main() once made a later,
    unrelated test end in SystemExit (issue 21)."""
    before = {number: signal.getsignal(number) for number in WATCHED_SIGNALS}
    yield
    left = [signal.Signals(number).name for number, handler in before.items()
            if signal.getsignal(number) is not handler]
    for number, handler in before.items():
        signal.signal(number, handler)
    assert not left, "%s left a handler for %s" % (request.node.nodeid, ", ".join(left))


@pytest.fixture(scope="session")
def ros_wall_clock():
    """Node classes run in pytest without rospy.init_node() and without a master. rospy's
    throttled log calls read rospy.Time.now(), which init_node would have started on the
    wall clock; this does the same, nothing more (pytest.mark.usefixtures)."""
    import rospy.rostime   # only the tests that drive node code need rospy
    rospy.rostime.set_rostime_initialized(True)


@pytest.fixture(scope="session")
def urdf_xml():
    return expand_xacro()


@pytest.fixture(scope="session")
def model(urdf_xml):
    return urdf_model.UrdfModel(urdf_xml)
