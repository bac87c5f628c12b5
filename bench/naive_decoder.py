"""The decoder benchmark's baseline: a byte-at-a-time parser, the way a first version of
a serial reader is usually written (and the way the thesis's C++ node read its port).

One Python step per received byte: append to the frame until the 0x00 delimiter, then
COBS-decode the frame byte by byte, check its CRC-32 with zlib.crc32, and unpack the
fields with struct. It accepts the same frames as protocol.StreamDecoder, without the
recovery rules and counters.
"""
import struct
import zlib

from raptor_viz.link import protocol

_TELEMETRY = struct.Struct("<BBHHQ7f7B")
_CRC = struct.Struct("<I")


def cobs_decode_bytewise(encoded):
    """COBS decode with one loop step per byte; None if malformed."""
    out = bytearray()
    code = 0
    remaining = 0
    for byte in encoded:
        if remaining == 0:
            if code and code != 0xFF:
                out.append(0)
            code = byte
            remaining = byte - 1
            if code == 0:
                return None
        else:
            out.append(byte)
            remaining -= 1
    if remaining:
        return None
    return bytes(out)


class NaiveDecoder(object):
    """feed(chunk) -> list of protocol.Telemetry, one Python step per byte."""

    def __init__(self):
        self.frame = bytearray()
        self.errors = 0

    def feed(self, chunk):
        delivered = []
        for byte in chunk:
            if byte != 0:
                self.frame.append(byte)
                continue
            decoded = cobs_decode_bytewise(self.frame)
            self.frame = bytearray()
            if decoded is None or len(decoded) != protocol.TELEMETRY_SIZE:
                self.errors += 1
                continue
            payload, (crc,) = decoded[:-4], _CRC.unpack(decoded[-4:])
            if zlib.crc32(payload) & 0xFFFFFFFF != crc:
                self.errors += 1
                continue
            fields = _TELEMETRY.unpack(payload)
            if fields[0] != protocol.VERSION or fields[1] != protocol.TYPE_TELEMETRY:
                self.errors += 1
                continue
            delivered.append(protocol.Telemetry(fields[3], fields[4], fields[5:12],
                                                fields[12:]))
        return delivered
