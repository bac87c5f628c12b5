"""Finds and reads the package's YAML data files (config/), without ROS.

The files are the one source of truth for geometry and limits; every consumer (URDF,
D-H model, health checks, emulator) goes through here or through xacro.load_yaml.
"""
import os

import yaml

_PACKAGE = "raptor_viz"


def package_dir():
    """The package's root: the source tree when run from it, else the installed share dir."""
    here = os.path.dirname(os.path.realpath(__file__))
    source_root = os.path.normpath(os.path.join(here, "..", "..", ".."))
    if os.path.isfile(os.path.join(source_root, "package.xml")) and os.path.isdir(
            os.path.join(source_root, "config")):
        return source_root
    import rospkg  # only needed outside the source tree (installed package)
    return rospkg.RosPack().get_path(_PACKAGE)


def config_path(name, model="raptor"):
    return os.path.join(package_dir(), "config", model, name)


def load_yaml(name, model="raptor"):
    """Parses config/<model>/<name>; numbers are parsed by YAML, never by the locale."""
    with open(config_path(name, model), encoding="utf-8") as stream:
        return yaml.safe_load(stream)
