"""Where the emulator and the replay tool write their bytes: a pty pair they create, or a
real serial device (for a loop-back cable to another machine's adapter). No ROS.

A pty's slave end behaves like a serial port for pyserial. Writes never block: like a real
line with nobody listening, bytes that do not fit the kernel's buffer are dropped and
counted, so the sender's timing does not depend on the reader.
"""
import errno
import os
import tty

import serial


class PtyOutput(object):
    """A pseudo-terminal whose slave path readers open; optionally a stable symlink to it."""

    def __init__(self, link=None):
        self.link = link
        self.master = None
        self.slave = None
        self.path = None
        self.dropped_bytes = 0
        self.open()

    def open(self):
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)                      # no echo, no line discipline
        os.set_blocking(self.master, False)
        self.path = os.ttyname(self.slave)
        if self.link:
            temporary = self.link + ".new"
            if os.path.lexists(temporary):
                os.remove(temporary)
            os.symlink(self.path, temporary)
            os.replace(temporary, self.link)        # atomic: readers never see no link

    def write(self, data):
        if self.master is None:
            self.dropped_bytes += len(data)
            return
        try:
            written = os.write(self.master, data)
        except OSError as error:
            if error.errno not in (errno.EAGAIN, errno.EIO):
                raise
            written = 0
        self.dropped_bytes += len(data) - written

    def close(self):
        """Like pulling the plug: the reader's next read fails."""
        for fd in (self.master, self.slave):
            if fd is not None:
                os.close(fd)
        self.master = self.slave = None
        if self.link and os.path.islink(self.link):
            os.remove(self.link)

    @property
    def is_open(self):
        return self.master is not None


class DeviceOutput(object):
    """A real serial device (or pyserial URL), written without blocking."""

    def __init__(self, port, baud):
        self.port_name, self.baud = port, baud
        self.device = None
        self.path = port
        self.link = None
        self.dropped_bytes = 0
        self.open()

    def open(self):
        self.device = serial.serial_for_url(self.port_name, baudrate=self.baud,
                                            write_timeout=0)

    def write(self, data):
        if self.device is None:
            self.dropped_bytes += len(data)
            return
        try:
            self.dropped_bytes += len(data) - (self.device.write(data) or 0)
        except serial.SerialTimeoutException:
            self.dropped_bytes += len(data)

    def close(self):
        if self.device is not None:
            self.device.close()
            self.device = None

    @property
    def is_open(self):
        return self.device is not None


def open_output(port=None, link=None, baud=1000000):
    """A DeviceOutput for `port`, else a new pty (linked at `link` if given)."""
    return DeviceOutput(port, baud) if port else PtyOutput(link)
