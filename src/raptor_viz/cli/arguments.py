"""Checks of command-line values shared by raptor_emulator, raptor_replay and
raptor_check_launch: numbers as people type them, paths the commands may write, and the
output options (--port, --baud, --link) of the two commands that send frames.

Each check returns the value or raises argparse.ArgumentTypeError with the reason, so
that argparse prints one line naming the option (and the launch checker one line naming
the launch argument). A number is raptor_fk's: ASCII digits with an optional sign, point
and exponent, never read with the locale; "1_0", other scripts' digits, "nan" and "inf"
are refused although Python's float() takes them.
"""
import argparse
import math
import os
import re

from raptor_viz.cli.fk import NUMBER
from raptor_viz.model.data_errors import EXIT_BAD_INPUT  # noqa: F401 (callers use it)
from raptor_viz.link import port_writer, settings as link_settings

#: The exit status of a command given bad input (argparse's own).
#: A count (baud rate, seed): ASCII digits only (re.ASCII: no other scripts' digits).
INTEGER = re.compile(r"[+-]?\d+", re.ASCII)
#: Where a pty's slave end lives: a symlink pointing here is a stale link of ours.
PTY_DIR = "/dev/pts/"


class Parser(argparse.ArgumentParser):
    """argparse, with an error in one line: "PROG: error: argument --rate: must be ...
    (PROG -h: the options)". argparse's own usage text before it is several lines for
    these commands, and says nothing about what is wrong."""

    def error(self, message):
        self.exit(EXIT_BAD_INPUT, "%s: error: %s (%s -h: the options)\n"
                  % (self.prog, message, self.prog))


def number(text):
    """A finite number, as raptor_fk reads one."""
    if not NUMBER.fullmatch(text):
        raise argparse.ArgumentTypeError(
            "%r is not a number (digits, a point, an exponent)" % text)
    value = float(text)
    if not math.isfinite(value):          # 1e999
        raise argparse.ArgumentTypeError("%r is not a finite number" % text)
    return value


def positive_number(text):
    value = number(text)
    if value <= 0:
        raise argparse.ArgumentTypeError("must be a number > 0, not %r" % text)
    return value


def non_negative_number(text):
    value = number(text)
    if value < 0:
        raise argparse.ArgumentTypeError("must be a number >= 0, not %r" % text)
    return value


def integer(text):
    if not INTEGER.fullmatch(text):
        raise argparse.ArgumentTypeError("%r is not a whole number (digits only)" % text)
    return int(text)


def positive_integer(text):
    value = integer(text)
    if value <= 0:
        raise argparse.ArgumentTypeError("must be a whole number > 0, not %r" % text)
    return value


def is_stale_pty_link(path):
    """A symlink into /dev/pts/: what --link leaves behind when its command was killed.
    Only such a link may be replaced; whatever it points to is never touched."""
    return os.path.islink(path) and os.readlink(path).startswith(PTY_DIR)


def pty_link(text):
    """--link PATH: a path the command may make (and later remove) a symlink at. The pty
    writer also uses PATH.new for a moment (to replace the link atomically), so both must
    be free or stale links of ours: a user's file, directory or other link is refused,
    never deleted or overwritten."""
    if not text:
        raise argparse.ArgumentTypeError("the link path is empty")
    for path in (text, text + ".new"):
        if os.path.lexists(path) and not is_stale_pty_link(path):
            raise argparse.ArgumentTypeError(
                "%s exists and is not a pty link of ours (a symlink into %s): refusing to "
                "replace it" % (path, PTY_DIR))
    parent = os.path.dirname(os.path.abspath(text))
    if not os.path.isdir(parent):
        raise argparse.ArgumentTypeError("%s: no such directory" % parent)
    return text


def new_file(text):
    """A file the command creates: it must not exist, its directory must. (A log is
    written as FILE.part and renamed when complete: that name must be free too.)"""
    for path in (text, text + ".part"):
        if os.path.lexists(path):
            raise argparse.ArgumentTypeError("%s exists: refusing to overwrite it" % path)
    parent = os.path.dirname(os.path.abspath(text))
    if not os.path.isdir(parent):
        raise argparse.ArgumentTypeError("%s: no such directory" % parent)
    return text


def readable_file(text):
    if not os.path.isfile(text):
        raise argparse.ArgumentTypeError(
            "%s: %s" % (text, "is a directory" if os.path.isdir(text) else "no such file"))
    if not os.access(text, os.R_OK):
        raise argparse.ArgumentTypeError("%s: not readable" % text)
    return text


def add_output_options(parser):
    """--port, --baud and --link: where a command that sends frames writes them."""
    parser.add_argument("--port", help="write to this serial device instead of a new pty")
    parser.add_argument("--baud", type=positive_integer,
                        help="baud rate of --port (default: config/raptor/serial.yaml's)")
    parser.add_argument("--link", type=pty_link,
                        help="keep a symlink to the pty here (for the reader); an existing "
                             "file is refused, only a stale link into %s is replaced" % PTY_DIR)


def check_output_options(parser, args):
    """Options that would be ignored are refused: the run would not be what was asked."""
    if args.port is not None and args.link is not None:
        parser.error("--link makes a pty's link; --port writes to a device: give one")
    if args.baud is not None and args.port is None:
        parser.error("--baud is the baud rate of --port (a pty has none)")


def open_output(args):
    """The pty (linked at --link), or --port at --baud, else at serial.yaml's baud."""
    if args.port is None:
        return port_writer.open_output(link=args.link)
    baud = args.baud if args.baud is not None else link_settings.load()["baud"]
    return port_writer.open_output(args.port, baud=baud)
