# raptor_viz's own rosdep rules: the PyPI packages it needs for which ros/rosdistro has
# no rosdep key. A rosdep source, as rosdistro's rosdep/python.yaml is: one line
#   yaml file:///PATH/TO/raptor_viz/tools/rosdep.yaml
# in /etc/ros/rosdep/sources.list.d/50-raptor_viz.list, then `rosdep update`
# (docs/catkin.md). Pip keys are named as rosdistro's CONTRIBUTING.md asks
# (python3-NAME-pip).
#
# Names, not versions: rosdep runs `pip install -U NAME` for each and checks the result
# by name in `pip freeze` (a NAME==VERSION would never be found installed). The versions
# are those of the requirements files beside this one, which docs/catkin.md gives pip as
# constraints (PIP_CONSTRAINT), with PIP_NO_DEPS=1. test/package/test_rosdep_rules.py
# checks that each list names the packages of its requirements file, no more, no fewer.

# The clearance check's collision library (src/raptor_viz/clearance/coal_shapes.py) and
# every package its wheels need: requirements-nodeps.txt. With pip's own resolution
# coal would pull in numpy 2 and break Debian's cv2 and scipy (that file says why), hence
# --no-deps. Not for Noetic: coal's wheels need Python >= 3.9, and package.xml asks
# Noetic for hpp-fcl (ros-noetic-hpp-fcl) instead.
python3-coal-pip:
  debian: &coal
    pip:
      packages: [coal, libcoal, eigenpy, cmeel, cmeel-boost, cmeel-qhull, cmeel-assimp,
                 cmeel-octomap, cmeel-zlib]
  ubuntu: *coal

# xacro is a ROS package; Debian 12 packages ROS 1 without it (Debian's rosdep rules,
# /usr/share/python3-rosdep2/debian.yaml, have no xacro), so on Debian the key is PyPI's
# xacro: requirements.txt. Other platforms keep their own rule (ros-noetic-xacro
# on Ubuntu): rosdep merges the rules of one key per OS, the first source's winning.
xacro:
  debian:
    pip:
      packages: [xacro]
