"""Where bytes are written: the emulator's and the replay tool's output (a pty pair they
create, or a real serial device, for a loop-back cable to another machine's adapter), and
raptor_serial_node's raw recording (RawRecording). No ROS.

A pty's slave end behaves like a serial port for pyserial. Writes never block: like a real
line with nobody listening, bytes that do not fit the kernel's buffer are dropped and
counted, so the sender's timing does not depend on the reader.

The raw recording (docs/protocol.md, "The raw recording file") is the received bytes
unchanged, after a session header each time a node starts writing to the file, so that
a file appended to by two launches (or by a respawned node) replays as two sessions.
A write error stops the recording, never the node that records.
"""
import errno
import os
import stat
import struct
import time
import tty

import serial

from raptor_viz.link import protocol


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
        # only our own link: another emulator may have put its pty there since
        if self.link and os.path.islink(self.link) and os.readlink(self.link) == self.path:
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


# -- the raw recording ----------------------------------------------------------------

#: The session header's message type: a v1 frame that only recording files hold, never
#: the line (types 0xF0-0xFF are reserved for such markers, docs/protocol.md). Receivers
#: that do not know it count it as unknown_type and drop it, so old tools still read
#: every frame of a recording that has headers.
TYPE_SESSION = 0xF0
RECORDING_FORMAT = 1
#: Spelled out in every header so that a person reading a hex dump knows the file.
SESSION_MAGIC = b"raptor_viz raw recording"
# version, type, length, recording format, host wall time (us since 1970, UTC), magic
_SESSION = struct.Struct("<BBHHQ%ds" % len(SESSION_MAGIC))
SESSION_SIZE = _SESSION.size + 4                      # decoded, CRC included
SESSION_RUN = SESSION_SIZE + 1                        # its COBS run: one byte more
#: How many bytes at the start of a file show whether it begins with a session header.
SESSION_HEAD_BYTES = 1 + SESSION_RUN + 1


def session_header(wall_time_s):
    """The bytes written before each session: a 0x00 that ends whatever half frame the
    previous session left, then the header frame (with its own 0x00)."""
    payload = _SESSION.pack(protocol.VERSION, TYPE_SESSION, SESSION_SIZE, RECORDING_FORMAT,
                            int(round(wall_time_s * 1e6)), SESSION_MAGIC)
    return protocol.DELIMITER + protocol.encode_frame(payload)


def read_session_header(run):
    """The host wall time (s since 1970) of a session header, given its run between two
    delimiters; None if the run is anything else."""
    if len(run) != SESSION_RUN:
        return None
    try:
        frame = protocol.cobs_decode(run)
    except protocol.CobsError:
        return None
    if len(frame) != SESSION_SIZE or protocol.crc32(frame) != protocol.CRC_RESIDUE:
        return None
    version, kind, length, _, wall_us, magic = _SESSION.unpack_from(frame)
    if (version, kind, length, magic) != (protocol.VERSION, TYPE_SESSION, SESSION_SIZE,
                                          SESSION_MAGIC):
        return None
    return wall_us * 1e-6


def starts_with_session_header(head):
    """Whether the first bytes of a file (SESSION_HEAD_BYTES of them) are a header."""
    return (len(head) == SESSION_HEAD_BYTES and head[:1] == protocol.DELIMITER
            and head[-1:] == protocol.DELIMITER
            and read_session_header(head[1:-1]) is not None)


class RawRecording(object):
    """raptor_serial_node's ~record_raw: the received bytes appended to `path` as they
    come, after a session header.

    An existing regular file is appended to only if it starts with a session header
    (a recording of this format); anything else is left untouched and the recording
    does not start. Any OSError at open, write or close (ENOSPC, EROFS, EACCES, EIO ...)
    stops the recording: `problem` then says why, in one line, report(level, message)
    has said it once, and writes are ignored. Nothing here ever raises into the node.

    stream: an open binary file object to write to instead of opening `path` (tests).
    Writes are unbuffered (os.write, or the stream's own write): what was received is on
    disk even if the node is killed.
    """

    def __init__(self, path, report, stream=None, wall_clock=time.time):
        self.path = path
        self.report = report
        self.problem = None
        self.bytes_written = 0
        self.appended = False      # the file held earlier sessions
        self._fd = None
        self._stream = stream
        try:
            if stream is None:
                self._fd = self._open()
            self._write(session_header(wall_clock()))
        except OSError as error:
            self._stop(error)
            return
        self.report("info", "recording the raw serial bytes to %s%s" % (
            path, " (appended as a new session)" if self.appended else ""))

    @property
    def is_recording(self):
        return self.problem is None

    def _open(self):
        """The file's descriptor, opened to append; refuses a file that is not ours: only
        a new path (created, never through a link) or a regular file that starts with a
        session header (an earlier recording) is written to; a symbolic link, a FIFO, a
        device, a directory or an empty file is left untouched."""
        flags = os.O_WRONLY | os.O_APPEND | os.O_CLOEXEC | os.O_NOFOLLOW
        try:
            info = os.lstat(self.path)
        except FileNotFoundError:
            # O_EXCL: a file (or link) planted between the look and the open is refused
            return os.open(self.path, flags | os.O_CREAT | os.O_EXCL, 0o644)
        if stat.S_ISLNK(info.st_mode):
            raise OSError(errno.EEXIST, "is a symbolic link: left untouched; give "
                          "record_raw a new file or an earlier recording itself")
        if not stat.S_ISREG(info.st_mode):
            raise OSError(errno.EEXIST, "is not a regular file (a FIFO, a device or a "
                          "directory): left untouched; give record_raw a new file")
        fd = os.open(self.path, os.O_RDONLY | os.O_CLOEXEC | os.O_NOFOLLOW)
        try:
            opened = os.fstat(fd)
            head = os.read(fd, SESSION_HEAD_BYTES)
        finally:
            os.close(fd)
        if (opened.st_dev, opened.st_ino) != (info.st_dev, info.st_ino) \
                or not starts_with_session_header(head):
            raise OSError(errno.EEXIST, "already exists and does not start with a "
                          "raptor_viz session header (not a recording of this format): "
                          "left untouched; give record_raw a new file")
        fd = os.open(self.path, flags)
        if (os.fstat(fd).st_dev, os.fstat(fd).st_ino) != (info.st_dev, info.st_ino):
            os.close(fd)
            raise OSError(errno.EEXIST, "was replaced while it was opened: left untouched")
        self.appended = True
        return fd

    def _write(self, data):
        if self._stream is not None:
            self._stream.write(data)
        else:
            written = os.write(self._fd, data)
            while written < len(data):   # a nearly full disk may take part, then refuse
                written += os.write(self._fd, data[written:])
        self.bytes_written += len(data)

    def write(self, data):
        """Appends data; after a write error, does nothing (the recording has stopped)."""
        if self.problem is not None:
            return
        try:
            self._write(data)
        except OSError as error:
            self._stop(error)

    def mark_reopen(self):
        """The port was reopened: a 0x00 ends the half frame the old port left, so the
        recording decodes as the live stream did (an empty run is idle line)."""
        self.write(protocol.DELIMITER)

    def _stop(self, error):
        what = "recording stopped" if self.bytes_written else "recording not started"
        self.problem = "%s: %s: %s" % (what, self.path, error.strerror or error)
        self._close_quietly()
        self.report("error", "%s; the display goes on without it" % self.problem)

    def _close_quietly(self):
        fd, stream, self._fd, self._stream = self._fd, self._stream, None, None
        try:
            if stream is not None:
                stream.close()
            if fd is not None:
                os.close(fd)
        except OSError:
            pass

    def close(self):
        """Closes the file; an error there (EIO of a network file system) is reported
        like a write error."""
        fd, stream, self._fd, self._stream = self._fd, self._stream, None, None
        try:
            if stream is not None:
                stream.close()
            if fd is not None:
                os.close(fd)
        except OSError as error:
            if self.problem is None:
                self._stop(error)
