<?xml version="1.0"?>
<package format="3">
  <name>raptor_viz</name>
  <version>0.1.0</version>
  <description>
    Live 3D visualization of a Kraft TeleRobotics Raptor force-feedback manipulator on an
    ROV: URDF model, Denavit-Hartenberg kinematics checked against tf, serial input and
    signal health for the operator's display.
  </description>
  <maintainer email="raptor_viz@users.noreply.github.com">raptor_viz developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend condition="$ROS_PYTHON_VERSION == 3">python3-setuptools</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>xacro</build_depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>

  <exec_depend>message_runtime</exec_depend>
  <exec_depend>xacro</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>joint_state_publisher</exec_depend>
  <exec_depend>joint_state_publisher_gui</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python_qt_binding</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-pyqtgraph</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-rospkg</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>diagnostic_updater</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>interactive_markers</exec_depend>
  <exec_depend>camera_calibration_parsers</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-serial</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-opencv</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-numpy</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-yaml</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-scipy</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-matplotlib</exec_depend>
  <!-- raptor_preview draws the workspace envelope with contourpy, matplotlib's contour
       engine, which Debian 12's python3-matplotlib depends on (python3-contourpy). -->
  <!-- The clearance check's collision library (raptor_clearance, raptor_preview): coal,
       a key of the package's own rosdep source (tools/rosdep.yaml: pip; rosdistro
       has no rosdep key for it), or, on Noetic, whose Python 3.8 coal's wheels do not
       support, hpp-fcl 2.4 (ros-noetic-hpp-fcl). docs/catkin.md. So is xacro's rule
       on Debian 12, which has no ROS 1 xacro. -->
  <exec_depend condition="$ROS_DISTRO != noetic">python3-coal-pip</exec_depend>
  <exec_depend condition="$ROS_DISTRO == noetic">hpp-fcl</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>liburdfdom-tools</test_depend>
  <test_depend>rosbash</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>xvfb</test_depend>
  <test_depend condition="$ROS_PYTHON_VERSION == 3">python3-catkin-lint</test_depend>
  <test_depend condition="$ROS_PYTHON_VERSION == 3">python3-pytest</test_depend>
  <test_depend condition="$ROS_PYTHON_VERSION == 3">python3-hypothesis</test_depend>
  <!-- the symbolic D-H derivation in dev/ (not installed) and its test -->
  <test_depend condition="$ROS_PYTHON_VERSION == 3">python3-sympy</test_depend>
  <!-- make lint and its test (tools/run-flake8); make docs draws docs/images/architecture.png
       with graphviz's dot, and its test compares -->
  <test_depend condition="$ROS_PYTHON_VERSION == 3">python3-flake8</test_depend>
  <test_depend>graphviz</test_depend>

  <export/>
</package>
