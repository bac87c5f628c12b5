"""Shared helpers: expand the xacro the way roslaunch does, and parse the result."""
import os
import subprocess

import pytest

# raptor_viz comes from the catkin workspace (it has the generated raptor_viz.msg) and
# raptor_viz_dev from dev/ on PYTHONPATH: tools/run-pytest sets both up.
from raptor_viz.model import urdf_model

TEST_DIR = os.path.dirname(os.path.abspath(__file__))
PACKAGE_DIR = os.path.dirname(TEST_DIR)

MODEL_XACRO = os.path.join(PACKAGE_DIR, "urdf", "raptor.urdf.xacro")


def expand_xacro(env=None, **args):
    """The URDF that `xacro raptor.urdf.xacro name:=value ...` prints."""
    command = ["xacro", MODEL_XACRO] + ["%s:=%s" % item for item in sorted(args.items())]
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            env=env, check=False)
    assert result.returncode == 0, result.stderr.decode()
    return result.stdout.decode()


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
