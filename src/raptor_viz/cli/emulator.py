"""raptor_emulator: an arm that sends our serial frames (docs/protocol.md). No ROS needed.

  raptor_emulator [--rate 100] [--motion chapter6] [--link /tmp/raptor] [--fault ...]

It creates a pty pair and prints the path to open (or writes to --port DEVICE) and runs
the motions of thesis chapter 6; --fault injects faults (see raptor_viz.sim.emulator), e.g.
--fault freeze@5+3:wrist_pitch --fault close@12+2. --log-commands FILE writes every
frame's sequence, device time, commanded joint values (as sent, float32) and the host
wall times just before (write_time) and just after (host_time) its bytes were written,
as JSON lines (NaN is written as NaN).
"""
import argparse
import json
import os
import signal
import sys
import time

from raptor_viz.link import port_writer
from raptor_viz.model import joints
from raptor_viz.sim import emulator


DRAIN_S = 0.5


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="raptor_emulator", description=__doc__.split("\n")[0])
    parser.add_argument("--rate", type=float, default=100.0, help="frames per second (100)")
    parser.add_argument("--motion", default="chapter6",
                        help="chapter6 | code_5_7 | sweep:<joint> (chapter6)")
    parser.add_argument("--port", help="write to this serial device instead of a new pty")
    parser.add_argument("--baud", type=int, default=1000000, help="baud rate of --port")
    parser.add_argument("--link", help="keep a symlink to the pty here (for the reader)")
    parser.add_argument("--fault", action="append", default=[], type=emulator.parse_fault,
                        help="KIND@START[+DURATION][:JOINT], repeatable")
    parser.add_argument("--faults", default="",
                        help="several faults in one argument, separated by spaces")
    parser.add_argument("--duration", type=float, default=0.0, help="stop after S s (0: never)")
    parser.add_argument("--log-commands", help="JSON lines of every frame's command")
    parser.add_argument("--seed", type=int, default=0, help="seed of the noise and garbage")
    parser.add_argument("--no-noise", action="store_true",
                        help="send exact values (a joint at rest then looks frozen)")
    args = parser.parse_args(argv)
    if args.rate <= 0:
        parser.error("--rate must be positive")
    try:
        args.fault += [emulator.parse_fault(text) for text in args.faults.split()]
    except ValueError as error:
        parser.error(str(error))
    return args


def main(argv=None):
    if argv is None:  # roslaunch appends remappings such as __name:=...; they are not ours
        argv = [arg for arg in sys.argv[1:] if ":=" not in arg]
    args = parse_args(argv)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    plan = emulator.Emulator(args.rate, args.motion, joints.load(), args.fault, args.seed,
                             noise=not args.no_noise)
    output = port_writer.open_output(args.port, args.link, args.baud)
    # The log appears under its name only when complete, so readers can wait for it.
    log = open(args.log_commands + ".part", "w") if args.log_commands else None
    print("raptor_emulator: %g frames/s on %s%s" % (
        args.rate, output.path, " (link %s)" % output.link if output.link else ""), flush=True)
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
