"""Wire protocol, version 1, between the arm's interface electronics and the topside.

The Raptor's own RS-485 protocol (thesis 5.3.2) is not public, so the electronics that
read the arm's position sensors send ours (docs/protocol.md): one telemetry frame per
pose of the slave arm and, where the electronics can read it, one command frame per
pose the master arm commands; each COBS-encoded, ended by one 0x00, with a CRC-32 over
the decoded frame.

The node depends only on the decoder's interface, so another format can be added as
another class with the same three members:

  feed(chunk) -> list of Telemetry and Command   any chunk size, frames in stream order
  counters                           dict of int: what was received and dropped, and why
  buffered() -> int                  bytes of the unfinished frame held (bounded)

Pure Python, stdlib only: the hot path is bytes.find, slices, zlib.crc32 and struct,
with no per-byte Python loop; its only loop is one step per zero byte of a frame.
"""
import collections
import math
import struct
import zlib

from raptor_viz.model import joints

VERSION = 1
TYPE_TELEMETRY = 1      # the slave arm's joint values, as its sensors read them
TYPE_COMMAND = 2        # the master arm's commanded joint values, same units

#: Joint order on the wire: the registry's (config/raptor/joints.yaml), base to tool:
#: the six arm joints (radians), then the jaw (m).
JOINT_NAMES = joints.load().names

#: Status bit 0; bits 1-7 are reserved: sent as 0, passed on unchanged by receivers.
STATUS_SENSOR_FAULT = 0x01

TELEMETRY_SIZE = 53     # decoded bytes, CRC included
TELEMETRY_RUN = 54      # its COBS encoding, always: one code byte more, no 0xFF codes
COMMAND_SIZE = 46       # decoded bytes of a command frame, CRC included
COMMAND_RUN = 47        # its COBS encoding, always
MAX_DECODED = 254       # the largest frame COBS encodes with a single code-byte overhead
MAX_ENCODED = 255       # MAX_DECODED + 1, the longest run between two delimiters
MIN_SIZE = 8            # version, type, length and CRC: what every version has
DELIMITER = b"\x00"

#: Decoded frame size required by each known (version, type).
FRAME_SIZES = {(VERSION, TYPE_TELEMETRY): TELEMETRY_SIZE, (VERSION, TYPE_COMMAND): COMMAND_SIZE}
#: The COBS runs of the known frames, longest first: the sizes a frame that lost the
#: delimiter before it is looked for at the end of a longer run.
FRAME_RUNS = (TELEMETRY_RUN, COMMAND_RUN)
#: The longest of them: what the decoder keeps of an oversized run.
LONGEST_RUN = max(FRAME_RUNS)

#: The counters' keys, in the order a diagnostics display lists them.
COUNTER_NAMES = ("frames", "commands", "skipped_bytes", "cobs_errors", "length_errors",
                 "crc_errors", "unknown_version", "unknown_type", "nonfinite")
#: The counters of frames delivered (the others count what was thrown away).
DELIVERED_COUNTERS = ("frames", "commands", "nonfinite")

Telemetry = collections.namedtuple("Telemetry", "sequence device_time_us positions status")
Telemetry.__doc__ = """One arm pose: sequence (uint16), device_time_us (uint64, since
device start), positions (7 floats in JOINT_NAMES order; NaN/inf as sent) and status
(7 ints, bit 0 = STATUS_SENSOR_FAULT, reserved bits as sent)."""

Command = collections.namedtuple("Command", "sequence device_time_us positions")
Command.__doc__ = """One pose the master arm commands: sequence (uint16, the command
frames' own), device_time_us (uint64, the same device clock as Telemetry's) and
positions (7 floats in JOINT_NAMES order, in the telemetry's raw units, so they take the
same calibration; NaN/inf as sent)."""

#: What the decoder delivers: one wire size per class (COBS run and delimiter).
WIRE_SIZES = {Telemetry: TELEMETRY_RUN + 1, Command: COMMAND_RUN + 1}

_HEADER = struct.Struct("<BBH")                  # version, type, length
_TELEMETRY = struct.Struct("<BBHHQ7f7B")         # everything before the CRC
_COMMAND = struct.Struct("<BBHHQ7f")             # everything before the CRC
_CRC = struct.Struct("<I")
_POSITIONS = struct.Struct("<7f")

#: zlib.crc32 of a frame that ends in its own little-endian CRC-32 is this constant (the
#: CRC's residue), so one call over the whole frame checks it without slicing.
CRC_RESIDUE = 0x2144DF1C


class CobsError(ValueError):
    """The bytes are not a COBS encoding (a code byte points past the end, or a 0x00)."""


def crc32(data):
    """CRC-32/ISO-HDLC (zlib, Ethernet): check value 0xCBF43926 for b"123456789"."""
    return zlib.crc32(data) & 0xFFFFFFFF


def cobs_encode(data):
    """COBS (Cheshire & Baker 1999) of data, without the trailing delimiter."""
    out = bytearray()
    pieces = bytes(data).split(DELIMITER)
    last = len(pieces) - 1
    for index, piece in enumerate(pieces):
        start = 0
        # A run of 254 non-zero bytes is a 0xFF block, which implies no zero after it.
        while len(piece) - start >= 254:
            out.append(0xFF)
            out += piece[start:start + 254]
            start += 254
        if index == last and piece and start == len(piece):
            break   # the data ends with a full block: no empty group to close it
        out.append(len(piece) - start + 1)
        out += piece[start:]
    return bytes(out)


def _cobs_decode_blocks(data):
    """COBS decode by slices, any code bytes; data holds no 0x00. None if malformed."""
    out = []
    size = len(data)
    i = 0
    while i < size:
        code = data[i]
        end = i + code
        if end > size:
            return None
        out.append(data[i + 1:end])
        if code != 0xFF and end < size:
            out.append(DELIMITER)
        i = end
    return b"".join(out)


def _cobs_decode_run(run):
    """COBS decode of one run between delimiters (no 0x00 in it). None if malformed.

    Without 0xFF codes, every code byte after the first stands where the decoded frame
    has a 0x00: zero them in place and drop the first, one step per zero of the frame.
    """
    frame = bytearray(run)
    size = len(frame)
    i = 0
    while i < size:
        code = frame[i]
        if code == 0xFF:
            return _cobs_decode_blocks(run)
        frame[i] = 0
        i += code
    if i != size:
        return None
    del frame[0]
    return frame


def cobs_decode(data):
    """Inverse of cobs_encode (input without the delimiter). Raises CobsError."""
    data = bytes(data)
    if DELIMITER in data:
        raise CobsError("COBS data contains 0x00 at %d" % data.index(DELIMITER))
    frame = _cobs_decode_blocks(data)
    if frame is None:
        raise CobsError("a COBS code byte points past the end of %d bytes" % len(data))
    return frame


def encode_frame(payload):
    """Wire bytes of any frame: payload (all fields before the CRC), CRC-32, COBS, 0x00.

    No check of version, type or length field, so tests and the emulator can build
    frames of other versions and types, and malformed ones.
    """
    payload = bytes(payload)
    if len(payload) + 4 > MAX_DECODED:
        raise ValueError("frame of %d bytes exceeds MAX_DECODED = %d"
                         % (len(payload) + 4, MAX_DECODED))
    return cobs_encode(payload + _CRC.pack(crc32(payload))) + DELIMITER


def _unsigned(name, value, bits):
    """value as an int if it is an integer (numpy's too, not bool) that fits in bits."""
    index = getattr(value, "__index__", None)
    if index is None or isinstance(value, bool) or not 0 <= index() < 1 << bits:
        raise ValueError("%s must be an integer in 0..%d, got %r" % (name, (1 << bits) - 1,
                                                                     value))
    return index()


def _positions(positions):
    """positions as a tuple of 7 numbers that float32 can carry; ValueError otherwise."""
    positions = tuple(positions)
    if len(positions) != len(JOINT_NAMES):
        raise ValueError("need %d positions, got %d" % (len(JOINT_NAMES), len(positions)))
    try:
        _POSITIONS.pack(*positions)
    except (struct.error, OverflowError, TypeError) as error:
        raise ValueError("positions must be float32 numbers: %s" % error) from None
    return positions


def encode_telemetry(sequence, device_time_us, positions, status=(0,) * 7):
    """Wire bytes (delimiter included) of one v1 telemetry frame.

    positions are rounded to float32; NaN and inf are allowed (a device may send them),
    finite values beyond float32's range are not. Raises ValueError on anything else
    that does not fit its field.
    """
    sequence = _unsigned("sequence", sequence, 16)
    device_time_us = _unsigned("device_time_us", device_time_us, 64)
    positions, status = tuple(positions), tuple(status)
    if len(positions) != len(JOINT_NAMES) or len(status) != len(JOINT_NAMES):
        raise ValueError("need %d positions and %d status values, got %d and %d"
                         % (len(JOINT_NAMES), len(JOINT_NAMES), len(positions), len(status)))
    status = tuple(_unsigned("status of %s" % name, value, 8)
                   for name, value in zip(JOINT_NAMES, status))
    positions = _positions(positions)
    payload = _TELEMETRY.pack(VERSION, TYPE_TELEMETRY, TELEMETRY_SIZE, sequence,
                              device_time_us, *(positions + status))
    return encode_frame(payload)


def encode_command(sequence, device_time_us, positions):
    """Wire bytes (delimiter included) of one v1 command frame: the master arm's
    commanded joint values, in the telemetry's raw units and order.

    The same rules as encode_telemetry: float32, NaN and inf allowed, ValueError on
    anything that does not fit its field. sequence is the command frames' own.
    """
    sequence = _unsigned("sequence", sequence, 16)
    device_time_us = _unsigned("device_time_us", device_time_us, 64)
    positions = _positions(positions)
    payload = _COMMAND.pack(VERSION, TYPE_COMMAND, COMMAND_SIZE, sequence, device_time_us,
                            *positions)
    return encode_frame(payload)


def _check(run):
    """(frame, rejected_by) of one run between delimiters: (its Telemetry or Command,
    None) when it is a valid frame, else (None, the name of the counter it fails).

    A plain pair, not a result class: this runs once per frame, and a namedtuple built
    per frame made the decoder 6 to 10 % slower, where the pair costs nothing measurable
    (and each rejection is a constant tuple, built once when the module is compiled).
    """
    frame = _cobs_decode_run(run)
    if frame is None:
        return None, "cobs_errors"
    if len(frame) < MIN_SIZE:
        return None, "length_errors"
    if zlib.crc32(frame) != CRC_RESIDUE:
        return None, "crc_errors"
    if frame[0] != VERSION:
        return None, "unknown_version"    # never interpreted further
    version, kind, length = _HEADER.unpack_from(frame)
    required = FRAME_SIZES.get((version, kind))
    if length != len(frame) or (required is not None and length != required):
        return None, "length_errors"
    if required is None:
        return None, "unknown_type"
    if kind == TYPE_TELEMETRY:
        fields = _TELEMETRY.unpack_from(frame)
        return Telemetry(fields[3], fields[4], fields[5:12], fields[12:]), None
    fields = _COMMAND.unpack_from(frame)
    return Command(fields[3], fields[4], fields[5:12]), None


#: What the decoder's loop has for a run it does not check (empty or longer than
#: MAX_ENCODED): _run tells those apart itself.
_UNCHECKED = (None, None)


def _found_at_end(run, whole_too=False):
    """(size, frame) of a valid frame that makes up the last bytes of a failed run (the
    frame had lost the delimiter before it), or None; whole_too: the frame may also be
    the whole run (the end an oversized run kept). A valid 54-byte telemetry run and a
    valid 47-byte command run at the same end would need a CRC to pass by chance."""
    size = len(run) + (1 if whole_too else 0)
    for frame_run in FRAME_RUNS:
        if size > frame_run:
            last, _ = _check(run[-frame_run:])
            if last is not None:
                return frame_run, last
    return None


class StreamDecoder:
    """Splits a byte stream at 0x00 and turns each valid v1 frame into a Telemetry (the
    slave arm's values) or a Command (the master arm's), in stream order.

    Any frame whose wire bytes (55 for telemetry, 48 for a command) arrive intact is
    delivered, whatever came before it: a run that fails but ends in a valid 54-byte
    telemetry run or 47-byte command run (the frame after a truncated one, after garbage
    without a 0x00, or after a lost delimiter) still delivers that frame, and the bytes
    before it are checked on their own. Counting (docs/protocol.md, "Receiver"):

    - frames: Telemetry delivered, including those with non-finite values;
    - commands: Command delivered, including those with non-finite values;
    - skipped_bytes: every byte of a rejected run, its delimiter included; bytes still
      held in the buffer are not counted until they are rejected;
    - a run longer than MAX_ENCODED counts one length_error when it overflows; its bytes
      count as skipped as they are dropped, except its last 54 (LONGEST_RUN), which are
      kept in case they end in a frame;
    - an empty run (0x00 after 0x00) is idle line, not an error: it counts in
      empty_frames only, not in skipped_bytes;
    - undelimited_frames: delivered frames of either type that had lost the 0x00 after
      them (found at the front of a longer run), so they took one byte less.

    So bytes fed == 55 * frames + 48 * commands - undelimited_frames + skipped_bytes
    + empty_frames + buffered().
    """

    def __init__(self):
        self.counters = collections.OrderedDict((name, 0) for name in COUNTER_NAMES)
        self.empty_frames = 0
        self.undelimited_frames = 0
        self._pending = b""         # the unfinished run, at most MAX_ENCODED bytes
        self._overflowed = False    # the unfinished run is oversized: _pending is its end

    def buffered(self):
        """Bytes of the unfinished frame held (never more than MAX_ENCODED)."""
        return len(self._pending)

    def feed(self, chunk):
        """Decodes the frames that chunk completes: a list of Telemetry and Command, in
        the order they were sent."""
        if not isinstance(chunk, bytes):
            chunk = bytes(chunk)
        delivered = []
        end = chunk.find(DELIMITER)
        if end < 0:
            self._hold(chunk)
            return delivered
        start = 0
        if self._pending or self._overflowed:
            # The first delimiter ends the run that earlier chunks began.
            run = self._pending + chunk[:end]
            self._pending = b""
            if self._overflowed:
                self._overflowed = False
                self._oversized_end(run, delivered, 1)
            else:
                self._run(run, delivered)
            start = end + 1
            end = chunk.find(DELIMITER, start)
        deliver, run = self._deliver, self._run
        while end >= 0:
            # The hot path, a run that is one good frame; anything else goes to _run.
            frame, rejected_by = (_check(chunk[start:end]) if 0 < end - start <= MAX_ENCODED
                                  else _UNCHECKED)
            if frame is not None:
                deliver(frame, delivered)
            else:
                run(chunk[start:end], delivered, rejected_by)
            start = end + 1
            end = chunk.find(DELIMITER, start)
        if start < len(chunk):
            self._hold(chunk[start:])
        return delivered

    def _hold(self, tail):
        """Keeps the unfinished run; past MAX_ENCODED, keeps only its last LONGEST_RUN
        bytes."""
        pending = self._pending + tail
        if len(pending) > MAX_ENCODED and not self._overflowed:
            self.counters["length_errors"] += 1
            self._overflowed = True
        if self._overflowed:
            self.counters["skipped_bytes"] += len(pending) - LONGEST_RUN
            pending = pending[-LONGEST_RUN:]
        self._pending = pending

    def _deliver(self, frame, delivered):
        if frame.__class__ is Telemetry:
            self.counters["frames"] += 1
            # float32 values sum without overflow in float64, so the sum is finite
            # exactly when every value is.
            if not math.isfinite(sum(frame.positions)):
                self.counters["nonfinite"] += 1
        else:
            self.counters["commands"] += 1
        delivered.append(frame)

    def _run(self, run, delivered, rejected_by=None, delimited=1):
        """A complete run (delimiter not included; delimited: whether it had one);
        rejected_by: the counter _check named for it, None if it was not checked."""
        size = len(run)
        if size == 0:
            if delimited:
                self.empty_frames += 1
            return
        if size > MAX_ENCODED:
            self.counters["length_errors"] += 1
            self._oversized_end(run, delivered, delimited)
            return
        if rejected_by is None:
            frame, rejected_by = _check(run)
            if frame is not None:
                self._deliver(frame, delivered)
                self.undelimited_frames += 1 - delimited
                return
        found = _found_at_end(run)
        if found is not None:
            # The bytes before it are a run without a delimiter of their own.
            frame_run, last = found
            self._run(run[:-frame_run], delivered, None, 0)
            self._deliver(last, delivered)
            self.undelimited_frames += 1 - delimited
            return
        self.counters[rejected_by] += 1
        self.counters["skipped_bytes"] += size + delimited

    def _oversized_end(self, run, delivered, delimited):
        """The rest of an oversized run, its length_error counted: its last bytes may
        still be a frame that lost the delimiter before it."""
        found = _found_at_end(run, whole_too=True)
        if found is not None:
            frame_run, last = found
            self.counters["skipped_bytes"] += len(run) - frame_run
            self._deliver(last, delivered)
            self.undelimited_frames += 1 - delimited
            return
        self.counters["skipped_bytes"] += len(run) + delimited
