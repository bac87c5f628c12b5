"""The serial port: open, read, and reopen after it vanishes (no ROS).

A USB-RS485 adapter can be unplugged, a serial-to-Ethernet converter can reboot: the
reader then closes the port, reports it once, and retries with a doubling backoff until
the port is back. Problems are reported once per distinct cause, never as a traceback.
"""
import errno
import os
import select
import time

import serial
from serial import serialposix

READ_CHUNK = 4096   # bytes per read: ~80 frames, more than a tty buffers between two reads


def describe_open_error(port, error):
    """One line that says what to do about a port that will not open."""
    code = getattr(error, "errno", None)
    if code == errno.ENOENT:
        return ("serial port %s not found: is the adapter plugged in? Prefer its "
                "/dev/serial/by-id/ name, which does not change between plugs" % port)
    if code in (errno.EACCES, errno.EPERM):
        return ("no permission to open %s: add this user to the dialout group "
                "(sudo adduser $USER dialout, then log in again)" % port)
    if code == errno.EBUSY:
        return "serial port %s is busy: another program has it open" % port
    return "cannot open serial port %s: %s" % (port, error)


def _tty_poller(port):
    """A poll object on the port's descriptor if the port is a plain local tty, whose
    bytes may be read straight from it; None for anything that reads differently
    (socket://, rfc2217://, or spy://, which subclasses the tty but logs in read())."""
    if type(port).read is not serialposix.Serial.read:
        return None
    fd = getattr(port, "fd", None)
    if not isinstance(fd, int) or fd < 0:
        return None
    poller = select.poll()   # not select(): that fails for descriptors above 1023
    poller.register(fd, select.POLLIN)
    return poller


class PortReader(object):
    """Reads chunks from a port that may come and go.

    opener(port, baud) returns an open pyserial-like object; by default pyserial's
    serial_for_url, which also takes URLs such as socket://host:port.
    """

    def __init__(self, port, baud, backoff_min_s, backoff_max_s, report,
                 opener=None, clock=time.monotonic, sleep=time.sleep):
        self.port_name = port
        self.baud = baud
        self.backoff_min_s = backoff_min_s
        self.backoff_max_s = backoff_max_s
        self.report = report                 # report(level, message), level "info"/"warn"/"error"
        self.opener = opener or (lambda name, baud: serial.serial_for_url(
            name, baudrate=baud, timeout=0.0, exclusive=True))
        self.clock = clock
        self.sleep = sleep
        self.port = None
        self.poller = None       # select.poll of a local tty's descriptor, else None
        self.backoff_s = backoff_min_s
        self.next_attempt = clock()
        self.last_problem = None
        self.opened_count = 0

    @property
    def is_open(self):
        return self.port is not None

    def _problem(self, level, message):
        if message != self.last_problem:
            self.report(level, message)
            self.last_problem = message

    def _try_open(self):
        try:
            port = self.opener(self.port_name, self.baud)
            # Bytes that queued up before we opened are old: never show them as new.
            port.reset_input_buffer()
        except (serial.SerialException, OSError, ValueError) as error:
            self._problem("error", describe_open_error(self.port_name, error))
            self.next_attempt = self.clock() + self.backoff_s
            self.backoff_s = min(2.0 * self.backoff_s, self.backoff_max_s)
            return False
        self.port = port
        self.poller = _tty_poller(port)
        self.opened_count += 1
        self.backoff_s = self.backoff_min_s
        self.last_problem = None
        self.report("info", "serial port %s open at %d bit/s" % (self.port_name, self.baud))
        return True

    def read(self, timeout):
        """Bytes received within `timeout` seconds (possibly none)."""
        if self.port is None:
            wait = self.next_attempt - self.clock()
            if wait > 0:
                self.sleep(min(wait, timeout))
                return b""
            if not self._try_open():
                return b""
        try:
            return self._read_port(timeout)
        except (serial.SerialException, OSError) as error:
            self.close()
            self._problem("warn", "serial port %s lost (%s); reopening" % (self.port_name, error))
            self.next_attempt = self.clock() + self.backoff_min_s
            return b""

    def _read_port(self, timeout):
        if self.poller is not None:
            # A local tty: one poll and one read of all that is there. pyserial's
            # read(1) + in_waiting + read(n) costs two selects, two reads and an ioctl per
            # frame (docs/performance.md).
            if not self.poller.poll(timeout * 1000.0):
                return b""
            try:
                data = os.read(self.port.fd, READ_CHUNK)
            except (BlockingIOError, InterruptedError):   # a spurious wake-up: no data yet
                return b""
            if not data:   # readable but empty: what pyserial reports for an unplugged tty
                raise serial.SerialException("device reports readiness to read but "
                                             "returned no data (device disconnected?)")
            return data
        # Other pyserial ports (socket://, rfc2217://, spy://): their own read. Setting
        # the timeout reconfigures a port, so only when it changes.
        if self.port.timeout != timeout:
            self.port.timeout = timeout
        data = self.port.read(1)          # waits up to `timeout` for the first byte
        waiting = self.port.in_waiting if data else 0
        return data + self.port.read(waiting) if waiting else data

    def close(self):
        self.poller = None
        if self.port is not None:
            try:
                self.port.close()
            except (serial.SerialException, OSError):
                pass
            self.port = None
