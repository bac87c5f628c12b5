"""raptor_replay: sends a recorded raw serial stream again, paced by its frames' clock.

  raptor_replay RECORDING [--speed 1.0] [--link /tmp/raptor] [--port DEVICE] [--loop]

Record with `roslaunch raptor_viz display.launch record_raw:=/path/file.raw`, then point
raptor_serial_node (source:=serial port:=<the printed pty or --link>) at the replay.
"""
import argparse
import sys
import time

from raptor_viz.link import port_writer
from raptor_viz.sim import replay


def main(argv=None):
    if argv is None:  # roslaunch appends remappings such as __name:=...; they are not ours
        argv = [arg for arg in sys.argv[1:] if ":=" not in arg]
    parser = argparse.ArgumentParser(prog="raptor_replay", description=__doc__.split("\n")[0])
    parser.add_argument("recording", help="file written by raptor_serial_node ~record_raw")
    parser.add_argument("--speed", type=float, default=1.0, help="time factor (1.0)")
    parser.add_argument("--port", help="write to this serial device instead of a new pty")
    parser.add_argument("--baud", type=int, default=1000000, help="baud rate of --port")
    parser.add_argument("--link", help="keep a symlink to the pty here")
    parser.add_argument("--start-delay", type=float, default=1.0,
                        help="seconds to wait for the reader before sending (1.0)")
    parser.add_argument("--loop", action="store_true", help="start again at the end")
    args = parser.parse_args(argv)
    with open(args.recording, "rb") as stream:
        data = stream.read()
    output = port_writer.open_output(args.port, args.link, args.baud)
    print("raptor_replay: %d bytes from %s on %s" % (len(data), args.recording, output.path),
          flush=True)
    try:
        time.sleep(args.start_delay)
        while True:
            start = time.monotonic()
            for at, chunk in replay.paced_chunks(data, args.speed):
                if at is not None:
                    delay = start + at - time.monotonic()
                    if delay > 0:
                        time.sleep(delay)
                output.write(chunk)
            if not args.loop:
                break
        time.sleep(0.5)  # closing a pty discards what the reader has not read yet
    except (KeyboardInterrupt, BrokenPipeError):
        pass
    finally:
        output.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
