# Installs src/raptor_viz through catkin (catkin_python_setup); not for pip. The
# development tools in dev/ are not installed (docs/architecture.md).
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(
    packages=["raptor_viz", "raptor_viz.model", "raptor_viz.link", "raptor_viz.sim",
              "raptor_viz.display", "raptor_viz.console", "raptor_viz.nodes", "raptor_viz.cli",
              "raptor_viz.clearance", "raptor_viz.reach", "raptor_viz.camera"],
    package_dir={"": "src"}))
