"""raptor_emulator: an arm that sends our serial frames (docs/protocol.md). No ROS needed.

  raptor_emulator [--rate 100] [--motion chapter6] [--link /tmp/raptor] [--fault ...]

It creates a pty pair and prints the path to open (or writes to --port DEVICE) and runs
the motions of thesis chapter 6. It sends the master arm's command (one command frame per
telemetry frame; --command-rate, or --no-commands as older electronics) and the slave's
telemetry, which follows the command --lag s late, read by the sensors of --sensor (or
with small gaussian noise; --no-noise: exactly). --miscalibration sends raw values that
a node calibrated with the given entries turns back into the joint values. --fault
injects faults (each kind: --help), e.g. --fault freeze@5+3:wrist_pitch
--fault close@12+2 --fault cmddrop@8+1. A `limit` fault on a joint without position
limits (has_position_limits: false) is refused.

--log-commands FILE writes, for every telemetry frame, its sequence, device time, joint
values (as sent, float32), whether it was sent intact, the faults in force, the host
wall times just before (write_time) and just after (host_time) its bytes were written,
and under "master" the command frames sent just before it (sequence, device_time_us,
positions as sent, sent), as JSON lines (NaN is written as NaN).
"""
import argparse
import json
import os
import signal
import sys
import textwrap
import time

import serial

from raptor_viz.cli import arguments
from raptor_viz.model import joints
from raptor_viz.sim import emulator, motions, sensors


DRAIN_S = 0.5


def parse_args(argv):
    """The options, each checked (raptor_viz.cli.arguments): anything wrong is one
    argparse line naming the option, and exit status 2, before anything runs."""
    parser = arguments.Parser(prog="raptor_emulator", description=__doc__.split("\n")[0],
                              epilog=fault_epilog(),
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rate", type=arguments.positive_number, default=100.0,
                        help="frames per second (100)")
    parser.add_argument("--motion", type=motion_name, default="chapter6",
                        help="chapter6 | code_5_7 | sweep:<joint> (chapter6)")
    arguments.add_output_options(parser)
    parser.add_argument("--fault", action="append", default=[], type=fault,
                        help="KIND@START[+DURATION][:JOINT], repeatable")
    parser.add_argument("--faults", type=fault_list, default=[],
                        help="several faults in one argument, separated by spaces (none: "
                             "no fault)")
    parser.add_argument("--duration", type=arguments.non_negative_number, default=0.0,
                        help="stop after S s (0: never)")
    parser.add_argument("--log-commands", type=arguments.new_file,
                        help="JSON lines of every frame's command, to a new file (written "
                             "as FILE.part, renamed when complete)")
    parser.add_argument("--seed", type=arguments.integer, default=0,
                        help="seed of the noise and garbage")
    readings = parser.add_mutually_exclusive_group()
    readings.add_argument("--no-noise", action="store_true",
                          help="send exact values (a joint at rest then looks frozen)")
    readings.add_argument("--sensor", choices=sensors.KINDS,
                          help="the slave's sensors (raptor_viz.sim.sensors): bits16, adc12 "
                               "(dither at rest), filtered (holds at rest), exact; default: "
                               "small gaussian noise")
    parser.add_argument("--lag", type=arguments.non_negative_number,
                        default=emulator.DEFAULT_LAG_S,
                        help="s the slave follows the master's command late (%g)"
                             % emulator.DEFAULT_LAG_S)
    commands = parser.add_mutually_exclusive_group()
    commands.add_argument("--command-rate", type=arguments.positive_number,
                          help="command frames per second (default: --rate, one per "
                               "telemetry frame)")
    commands.add_argument("--no-commands", action="store_true",
                          help="send no command frames, as older electronics")
    parser.add_argument("--miscalibration", type=miscalibration,
                        help="joint:sign:scale:offset[,...]: send raw = (q - offset) / "
                             "(sign * scale), what a node calibrated so turns back into q "
                             "(offset in rad, for a prismatic joint in m)")
    args = parser.parse_args(argv)
    arguments.check_output_options(parser, args)
    args.fault += args.faults
    return args


def motion_name(text):
    """argparse type of --motion."""
    try:
        return motions.check_name(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def fault_epilog():
    """The fault kinds, for --help (emulator.fault_kinds)."""
    lines = ["faults (--fault, --faults; T and D in seconds from the start):"]
    for syntax, what in emulator.fault_kinds():
        lines += textwrap.wrap(what, 88, initial_indent="  %-18s " % syntax,
                               subsequent_indent=" " * 21)
    return "\n".join(lines)


def fault(text):
    """argparse type of --fault: one Fault."""
    try:
        return emulator.parse_fault(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def fault_list(text):
    """argparse type of --faults: Faults separated by spaces (empty or none: none, the
    word display.launch's faults:= takes for it)."""
    return [] if text.strip() == "none" else [fault(word) for word in text.split()]


def miscalibration(text):
    """argparse type of --miscalibration: a Calibration per joint, in frame order."""
    try:
        return emulator.parse_miscalibration(text, joints.load())
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def main(argv=None):
    if argv is None:  # roslaunch appends remappings such as __name:=...; they are not ours
        argv = [arg for arg in sys.argv[1:] if ":=" not in arg]
    args = parse_args(argv)
    # SIGTERM (roslaunch's stop) ends the loop through its finally, as Ctrl-C does; the
    # handler before is put back on return, for a caller in the same process (a test).
    previous = signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    try:
        return run(args)
    finally:
        signal.signal(signal.SIGTERM, previous)


def run(args):
    """The emulator as parsed from its options: 0 when done, EXIT_BAD_INPUT."""
    try:   # what one flag cannot say alone: e.g. two pose faults that overlap in time
        plan = emulator.Emulator(
            args.rate, args.motion, joints.load(), args.fault, args.seed,
            noise=not args.no_noise, lag=args.lag,
            command_rate=None if args.no_commands else (args.command_rate or args.rate),
            sensor=args.sensor, miscalibration=args.miscalibration)
    except ValueError as error:
        sys.stderr.write("raptor_emulator: error: %s\n" % error)
        return arguments.EXIT_BAD_INPUT
    try:
        output = arguments.open_output(args)
    except (OSError, serial.SerialException) as error:
        sys.stderr.write("raptor_emulator: %s: %s\n" % (args.port or args.link or "pty", error))
        return arguments.EXIT_BAD_INPUT
    # The log appears under its name only when complete, so readers can wait for it;
    # "x": never over a file that appeared since the options were checked.
    log = open(args.log_commands + ".part", "x") if args.log_commands else None
    print("raptor_emulator: %g frames/s on %s%s; %s; the slave %g s behind" % (
        args.rate, output.path, " (link %s)" % output.link if output.link else "",
        "no commands" if plan.command_rate is None else "%g commands/s" % plan.command_rate,
        plan.lag), flush=True)
    start = time.monotonic()
    k = 0
    try:
        while not args.duration or k / args.rate < args.duration:
            t = k / args.rate
            delay = start + t - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            closed = plan.port_closed(t)
            if closed and output.is_open:
                output.close()
                print("raptor_emulator: port closed at %.2f s" % t, flush=True)
            elif not closed and not output.is_open:
                output.open()
                print("raptor_emulator: port open again on %s at %.2f s" % (output.path, t),
                      flush=True)
            frame = plan.frame(k)
            write_time = time.time()
            if frame.data:
                output.write(frame.data)
            if log is not None:
                # The write happened between the two times; a preempted emulator reads
                # the second late, so both are kept.
                record = dict(frame.command._asdict(), write_time=write_time,
                              host_time=time.time())
                record["master"] = [m._asdict() for m in frame.command.master]
                log.write(json.dumps(record) + "\n")
            k += 1
    except KeyboardInterrupt:
        pass
    finally:
        time.sleep(DRAIN_S)  # closing a pty discards what the reader has not read yet
        if log is not None:
            log.close()
            os.replace(args.log_commands + ".part", args.log_commands)
        output.close()
        print("raptor_emulator: %d frames planned, %d bytes not taken by the reader"
              % (k, output.dropped_bytes), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
