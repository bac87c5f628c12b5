"""A node's own parameters, checked when it starts: a bad value is one line naming the
node's parameter and what is wrong, never a traceback from float() deep in main().

Each node checks what it reads whoever started it (display.launch, a launch file of the
integrator's, rosrun): main() catches BadParameter, writes the line and stays down
saying it on /diagnostics (reporting.stay_down), as for a bad data file. display.launch
also checks its arguments before anything starts (cli/check_launch_args.py), with the
same rules (cli/arguments.py), so that a bad argument there stops the launch at once.

Not a node itself, as reporting.py is not.
"""
import argparse

import rospy

from raptor_viz.cli import arguments


class BadParameter(ValueError):
    """One line: "~name: what is wrong"."""


def checked(name, value, check):
    """value (as the parameter server gave it: a number or a string) through a check of
    cli/arguments.py, which reads text as a person typed it; BadParameter naming the
    parameter when the check refuses it."""
    text = value if isinstance(value, str) else repr(value)
    if isinstance(value, bool):           # rosparam's true is no rate
        text = str(value).lower()
    try:
        return check(text)
    except argparse.ArgumentTypeError as error:
        raise BadParameter("%s: %s" % (name, error)) from None


def positive_number(name, default, get_param=None):
    """The private parameter ~name (default when not set): a finite number > 0."""
    get_param = get_param or rospy.get_param
    return checked(name, get_param(name, default), arguments.positive_number)
