#!/usr/bin/env python3
"""Experiment, not part of the package: raptor_serial_node with one change applied from
outside, to measure what a change costs or saves (docs/performance.md).

  serial_node_variants.py _port:=/tmp/... _variant:=package|pyserial_read|sync_publish|batched_read
      [__name:=...]

The node is raptor_viz.nodes.serial_node itself, run as is; only this changes:
  package        nothing: the package's node, in the same pipeline as the others
                 (bench/launch/no_node.launch), to compare them with;
  pyserial_read  the port read as before the fix in port_reader.PortReader: the timeout
                 assigned on every pass (pyserial then reconfigures the port: tcgetattr,
                 tcsetattr, flock) and pyserial's read(1) + in_waiting + read(n) (two
                 selects, two reads and an ioctl per frame) instead of one select and
                 one os.read;
  sync_publish   raptor published with queue_size=None: rospy writes to the subscribers'
                 sockets in the node's thread instead of handing every message to a
                 writer thread per subscriber. Not applied to the package: a stalled
                 subscriber would then stall the serial read loop.
  batched_read   after the poll says bytes are there, wait BATCH_S before reading, so
                 that one read (and one pass of the loop) takes several frames: fewer
                 wake-ups and Python calls per frame, at the price of up to BATCH_S of
                 latency on every frame. Measured, not applied (docs/performance.md).
Frames, their values and stamps, health and diagnostics are the same.
"""
import os
import sys
import time

import rospy

from raptor_viz.link import port_reader
from raptor_viz.nodes import serial_node

VARIANTS = ("package", "pyserial_read", "sync_publish", "batched_read")
#: batched_read's wait: two frame periods at 500 frames/s.
BATCH_S = 0.004


def pyserial_read_port(self, timeout):
    """port_reader.PortReader._read_port as it was: pyserial's calls for every port."""
    self.port.timeout = timeout
    data = self.port.read(1)
    waiting = self.port.in_waiting if data else 0
    return data + self.port.read(waiting) if waiting else data


def batched_read_port(self, timeout):
    """port_reader.PortReader._read_port for a local tty, waiting BATCH_S after the poll
    so that more frames arrive before the one read."""
    if self.poller is None:
        return original_read_port(self, timeout)
    if not self.poller.poll(timeout * 1000.0):
        return b""
    time.sleep(BATCH_S)
    try:
        data = os.read(self.port.fd, port_reader.READ_CHUNK)
    except (BlockingIOError, InterruptedError):
        return b""
    return data


original_read_port = port_reader.PortReader._read_port


class SynchronousPublisher(rospy.Publisher):
    """raptor's publisher without a queue."""

    def __init__(self, name, data_class, **kwargs):
        if name == "raptor":
            kwargs["queue_size"] = None
        super(SynchronousPublisher, self).__init__(name, data_class, **kwargs)


def main():
    rospy.init_node(serial_node.NAME)
    variant = rospy.get_param("~variant")
    if variant not in VARIANTS:
        raise SystemExit("unknown variant %r: %s" % (variant, ", ".join(VARIANTS)))
    if variant == "pyserial_read":
        port_reader.PortReader._read_port = pyserial_read_port
    elif variant == "batched_read":
        port_reader.PortReader._read_port = batched_read_port
    elif variant == "sync_publish":
        serial_node.rospy.Publisher = SynchronousPublisher
    return serial_node.run()


if __name__ == "__main__":
    sys.exit(main())
