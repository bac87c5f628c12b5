#!/usr/bin/env python3
"""Experiment, not part of the package: raptor_serial_node with one change applied from
outside, to measure what a change costs or saves (docs/performance.md).

  serial_node_variants.py _port:=/tmp/... _variant:=pyserial_read|sync_publish [__name:=...]

The node is raptor_viz.nodes.serial_node itself, run as is; only this changes:
  pyserial_read  the port read as before the fix in port_reader.PortReader: the timeout
                 assigned on every pass (pyserial then reconfigures the port: tcgetattr,
                 tcsetattr, flock) and pyserial's read(1) + in_waiting + read(n) (two
                 selects, two reads and an ioctl per frame) instead of one select and
                 one os.read;
  sync_publish   raptor published with queue_size=None: rospy writes to the subscribers'
                 sockets in the node's thread instead of handing every message to a
                 writer thread per subscriber. Not applied to the package: a stalled
                 subscriber would then stall the serial read loop.
Frames, their values and stamps, health and diagnostics are the same.
"""
import sys

import rospy

from raptor_viz.link import port_reader
from raptor_viz.nodes import serial_node

VARIANTS = ("pyserial_read", "sync_publish")


def pyserial_read_port(self, timeout):
    """port_reader.PortReader._read_port as it was: pyserial's calls for every port."""
    self.port.timeout = timeout
    data = self.port.read(1)
    waiting = self.port.in_waiting if data else 0
    return data + self.port.read(waiting) if waiting else data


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
    else:
        serial_node.rospy.Publisher = SynchronousPublisher
    return serial_node.run()


if __name__ == "__main__":
    sys.exit(main())
