"""The package's own rosdep source (tools/rosdep.yaml) and package.xml: every PyPI package
that make installs is in a pip rule, under the key package.xml declares; the lists name
the requirements files' packages exactly (the versions stay in those files, which the
catkin route gives pip as constraints: docs/catkin.md); Noetic asks for hpp-fcl instead
of coal. No rosdep database is needed: the files are read as rosdep and catkin_pkg read
them."""
import os
import re

import yaml
from catkin_pkg.package import parse_package

from conftest import PACKAGE_DIR

RULES = os.path.join(PACKAGE_DIR, "tools", "rosdep.yaml")
#: The rosdep key of each requirements file that make installs (tools/ensure-deps).
KEY_OF = {"requirements-nodeps.txt": "python3-coal-pip", "requirements.txt": "xacro"}


def requirement_names(name):
    """The package names of a requirements file of tools/, in order."""
    names = []
    with open(os.path.join(PACKAGE_DIR, "tools", name), encoding="utf-8") as stream:
        for line in stream:
            line = line.split("#")[0].strip()
            if line:
                names.append(re.match(r"[A-Za-z0-9._-]+", line).group(0).lower())
    return names


def rules():
    with open(RULES, encoding="utf-8") as stream:
        return yaml.safe_load(stream)


def pip_packages(rule):
    """{os: [pip packages]} of a key's rule (rosdep's form: os -> pip -> packages)."""
    return {os_name: [p.lower() for p in entry["pip"]["packages"]]
            for os_name, entry in rule.items()}


def depends(ros_distro):
    """The exec and build dependencies package.xml gives for ROS_DISTRO (its conditions
    evaluated as rosdep does, with ROS_PYTHON_VERSION 3)."""
    package = parse_package(os.path.join(PACKAGE_DIR, "package.xml"))
    package.evaluate_conditions({"ROS_DISTRO": ros_distro, "ROS_PYTHON_VERSION": "3"})
    return {d.name for d in package.exec_depends + package.build_depends
            if d.evaluated_condition}


def test_every_pip_requirement_make_installs_has_a_rule_with_the_same_packages():
    every = rules()
    for requirements, key in sorted(KEY_OF.items()):
        assert key in every, "tools/rosdep.yaml has no %s (for %s)" % (key, requirements)
        for os_name, packages in sorted(pip_packages(every[key]).items()):
            assert sorted(packages) == sorted(requirement_names(requirements)), \
                "tools/rosdep.yaml's %s on %s is not %s" % (key, os_name, requirements)


def test_every_rule_is_for_debian_and_a_key_package_xml_declares():
    debian = depends("Debian")
    for key, rule in sorted(rules().items()):
        assert "debian" in rule, key
        assert key in debian, "package.xml does not declare %s" % key
        assert key == "xacro" or re.fullmatch(r"python3-[a-z0-9-]+-pip", key), \
            "%s: a pip key is python3-NAME-pip (rosdistro's CONTRIBUTING.md)" % key


def test_noetic_gets_hpp_fcl_and_every_other_distribution_coal():
    """coal's wheels need Python >= 3.9; Noetic (3.8) has ros-noetic-hpp-fcl, which
    clearance/coal_shapes.py takes when coal is missing."""
    noetic, debian = depends("noetic"), depends("Debian")
    assert "hpp-fcl" in noetic and "python3-coal-pip" not in noetic
    assert "python3-coal-pip" in debian and "hpp-fcl" not in debian
    assert {"xacro", "python3-rospkg"} <= noetic & debian
