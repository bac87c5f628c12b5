"""Wire protocol v1 (docs/protocol.md): golden frames, COBS and CRC, properties, pty streams."""
import itertools
import math
import os
import re
import select
import struct
import tty
import zlib

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from conftest import PACKAGE_DIR
from raptor_viz.link import protocol
from raptor_viz.link.protocol import Command, StreamDecoder, Telemetry
from sweeps import samples

#: The properties' examples: the same on every run (derandomize, as the sweeps' fixed
#: seeds; no example database, which would replay another run's), 100 for each property
#: in make test and 1,000 in make test-long (test/sweeps.py).
SWEEP = settings(derandomize=True, database=None, max_examples=samples(100, 1000))

DOC = os.path.join(PACKAGE_DIR, "docs",
                   "protocol.md")
WIRE_SIZE = 55          # 53 decoded + 1 COBS overhead + 1 delimiter
COMMAND_WIRE_SIZE = 48  # 46 decoded + 1 COBS overhead + 1 delimiter

# Worked examples of docs/protocol.md section 3, copied from there.
ZERO_POSE_WIRE = bytes.fromhex("""
    04 01 01 35 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01
    01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 01 05 b5 18 fe 94 00""")
ZERO_POSE_DECODED = bytes.fromhex("""
    01 01 35 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00
    00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 b5 18 fe 94""")
FAULT_POSE_WIRE = bytes.fromhex("""
    04 01 01 35 07 34 12 15 cd 5b 07 01 01 01 01 01 01 02 3f 01 03 40 bf 01 0b a0 3f 9a
    99 99 be cd cc 4c 3e 01 07 40 40 cd cc 4c 3d 01 01 01 02 01 01 05 db 1b cf fa 00""")
FAULT_POSE_DECODED = bytes.fromhex("""
    01 01 35 00 34 12 15 cd 5b 07 00 00 00 00 00 00 00 3f 00 00 40 bf 00 00 a0 3f 9a 99
    99 be cd cc 4c 3e 00 00 40 40 cd cc 4c 3d 00 00 00 00 01 00 00 db 1b cf fa""")
FAULT_POSE = dict(sequence=0x1234, device_time_us=123456789,
                  positions=(0.5, -0.75, 1.25, -0.3, 0.2, 3.0, 0.05),
                  status=(0, 0, 0, 0, protocol.STATUS_SENSOR_FAULT, 0, 0))
# Example 3: the master arm's command for the pose of example 2.
COMMAND_WIRE = bytes.fromhex("""
    04 01 02 2e 07 34 12 15 cd 5b 07 01 01 01 01 01 01 02 3f 01 03 40 bf 01 0b a0 3f 9a
    99 99 be cd cc 4c 3e 01 0b 40 40 cd cc 4c 3d ef d6 9e 21 00""")
COMMAND_DECODED = bytes.fromhex("""
    01 02 2e 00 34 12 15 cd 5b 07 00 00 00 00 00 00 00 3f 00 00 40 bf 00 00 a0 3f 9a 99
    99 be cd cc 4c 3e 00 00 40 40 cd cc 4c 3d ef d6 9e 21""")
COMMAND = dict(sequence=0x1234, device_time_us=123456789,
               positions=(0.5, -0.75, 1.25, -0.3, 0.2, 3.0, 0.05))

# The examples of the Wikipedia COBS article (after Cheshire & Baker 1999), delimiter removed.
COBS_VECTORS = [
    (b"", b"\x01"),
    (b"\x00", b"\x01\x01"),
    (b"\x00\x00", b"\x01\x01\x01"),
    (b"\x00\x11\x00", b"\x01\x02\x11\x01"),
    (b"\x11\x22\x00\x33", b"\x03\x11\x22\x02\x33"),
    (b"\x11\x22\x33\x44", b"\x05\x11\x22\x33\x44"),
    (b"\x11\x00\x00\x00", b"\x02\x11\x01\x01\x01"),
    (bytes(range(1, 255)), b"\xff" + bytes(range(1, 255))),
    (bytes(range(0, 255)), b"\x01\xff" + bytes(range(1, 255))),
    (bytes(range(1, 256)), b"\xff" + bytes(range(1, 255)) + b"\x02\xff"),
    (bytes(range(2, 256)) + b"\x00", b"\xff" + bytes(range(2, 256)) + b"\x01\x01"),
    (bytes(range(3, 256)) + b"\x00\x01", b"\xfe" + bytes(range(3, 256)) + b"\x02\x01"),
]

EMPTY_COUNTERS = dict.fromkeys(("frames", "commands", "skipped_bytes", "cobs_errors",
                                "length_errors", "crc_errors", "unknown_version",
                                "unknown_type", "nonfinite"), 0)


def float32(value):
    return struct.unpack("<f", struct.pack("<f", value))[0]


def telemetry(sequence=0, device_time_us=0, positions=(0.0,) * 7, status=(0,) * 7):
    """The Telemetry a frame of these values decodes to (values rounded to float32)."""
    return Telemetry(sequence, device_time_us, tuple(float32(v) for v in positions),
                     tuple(status))


def command(sequence=0, device_time_us=0, positions=(0.0,) * 7):
    """The Command a frame of these values decodes to (values rounded to float32)."""
    return Command(sequence, device_time_us, tuple(float32(v) for v in positions))


def frame_of(value):
    return protocol.encode_telemetry(*value)


def command_of(value):
    return protocol.encode_command(*value)


def payload(version=1, kind=1, length=53, body=bytes(45)):
    """Frame bytes before the CRC, with any header: for encode_frame."""
    return struct.pack("<BBH", version, kind, length) + body


def decode(data, chunk=None):
    """(frames, counters) of one fresh decoder fed data, whole or in chunks of chunk bytes."""
    decoder = StreamDecoder()
    step = chunk or max(len(data), 1)
    frames = []
    for start in range(0, len(data), step):
        frames += decoder.feed(data[start:start + step])
    return frames, dict(decoder.counters)


def with_crc_error(wire, offset=30):
    """wire with one bit of its decoded byte at offset flipped, CRC left as it was."""
    frame = bytearray(protocol.cobs_decode(wire[:-1]))
    frame[offset] ^= 0x10 if frame[offset] not in (0x00, 0x10) else 0x20
    return protocol.cobs_encode(bytes(frame)) + b"\x00"


def counters(**changed):
    return dict(EMPTY_COUNTERS, **changed)


def key(frame):
    """A Telemetry or Command as a hashable value in which NaN equals NaN."""
    return (type(frame).__name__, frame.sequence, frame.device_time_us,
            struct.pack("<7f", *frame.positions), getattr(frame, "status", None))


def accounted(decoder):
    """The bytes the decoder has accounted for: it must equal the bytes fed (docs 4)."""
    return (WIRE_SIZE * decoder.counters["frames"]
            + COMMAND_WIRE_SIZE * decoder.counters["commands"] - decoder.undelimited_frames
            + decoder.counters["skipped_bytes"] + decoder.empty_frames + decoder.buffered())


# --- Golden vectors ------------------------------------------------------------------

def test_the_zero_pose_encodes_to_the_docs_frame():
    assert protocol.encode_telemetry(0, 0, (0.0,) * 7) == ZERO_POSE_WIRE
    assert protocol.cobs_decode(ZERO_POSE_WIRE[:-1]) == ZERO_POSE_DECODED


def test_the_docs_zero_pose_frame_decodes_to_the_zero_pose():
    assert decode(ZERO_POSE_WIRE) == ([telemetry()], counters(frames=1))


def test_the_fault_pose_encodes_to_the_docs_frame():
    assert protocol.encode_telemetry(**FAULT_POSE) == FAULT_POSE_WIRE
    assert protocol.cobs_decode(FAULT_POSE_WIRE[:-1]) == FAULT_POSE_DECODED


def test_the_docs_fault_pose_frame_decodes_to_its_values():
    frames, _ = decode(FAULT_POSE_WIRE)
    assert frames == [telemetry(**FAULT_POSE)]
    assert frames[0].positions[6] == 0.05000000074505806    # the doc's float32 of 0.05 m
    assert frames[0].status[protocol.JOINT_NAMES.index("wrist_yaw")] == 1


def test_the_command_encodes_to_the_docs_frame():
    assert protocol.encode_command(**COMMAND) == COMMAND_WIRE
    assert protocol.cobs_decode(COMMAND_WIRE[:-1]) == COMMAND_DECODED
    assert len(COMMAND_DECODED) == protocol.COMMAND_SIZE == 46
    assert len(COMMAND_WIRE) == COMMAND_WIRE_SIZE == protocol.COMMAND_RUN + 1


def test_the_docs_command_frame_decodes_to_its_values():
    assert decode(COMMAND_WIRE) == ([command(**COMMAND)], counters(commands=1))
    # the same float32 bytes as the telemetry of example 2
    assert COMMAND_DECODED[14:42] == FAULT_POSE_DECODED[14:42]


def test_the_doc_shows_the_golden_frames():
    with open(DOC) as handle:
        hex_digits = re.sub(r"\s+", "", handle.read())
    for frame in (ZERO_POSE_WIRE, ZERO_POSE_DECODED, FAULT_POSE_WIRE, FAULT_POSE_DECODED,
                  COMMAND_WIRE, COMMAND_DECODED):
        assert frame.hex() in hex_digits


def test_the_command_layout_has_the_documented_offsets():
    frame = COMMAND_DECODED
    assert (frame[0], frame[1]) == (protocol.VERSION, protocol.TYPE_COMMAND) == (1, 2)
    assert struct.unpack_from("<H", frame, 2)[0] == len(frame) == protocol.COMMAND_SIZE
    assert struct.unpack_from("<HQ", frame, 4) == (0x1234, 123456789)
    assert struct.unpack_from("<7f", frame, 14) == tuple(map(float32, COMMAND["positions"]))
    assert struct.unpack_from("<I", frame, 42)[0] == zlib.crc32(frame[:42]) == 0x219ED6EF
    assert reference_crc32(frame[:42]) == 0x219ED6EF


def test_the_v1_layout_has_the_documented_offsets():
    frame = FAULT_POSE_DECODED
    assert (frame[0], frame[1]) == (protocol.VERSION, protocol.TYPE_TELEMETRY)
    assert struct.unpack_from("<H", frame, 2)[0] == len(frame) == protocol.TELEMETRY_SIZE
    assert struct.unpack_from("<HQ", frame, 4) == (0x1234, 123456789)
    assert struct.unpack_from("<7f", frame, 14)[3] == float32(-0.3)
    assert frame[42:49] == bytes(FAULT_POSE["status"])
    assert struct.unpack_from("<I", frame, 49)[0] == zlib.crc32(frame[:49])


def test_joint_order_is_the_urdfs():
    assert protocol.JOINT_NAMES == ("shoulder_azimuth", "shoulder_elevation", "elbow_pivot",
                                    "wrist_pitch", "wrist_yaw", "wrist_rotate", "jaw")


def reference_crc32(data):
    """CRC-32/ISO-HDLC bit by bit, as the standard defines it (reflected 0x04C11DB7)."""
    crc = 0xFFFFFFFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ (0xEDB88320 if crc & 1 else 0)
    return crc ^ 0xFFFFFFFF


def test_crc32_has_the_iso_hdlc_check_value():
    assert protocol.crc32(b"123456789") == 0xCBF43926 == reference_crc32(b"123456789")


def test_the_golden_crcs_are_the_standard_crc32():
    assert struct.unpack("<I", ZERO_POSE_DECODED[49:])[0] == reference_crc32(
        ZERO_POSE_DECODED[:49]) == 0x94FE18B5
    assert struct.unpack("<I", FAULT_POSE_DECODED[49:])[0] == reference_crc32(
        FAULT_POSE_DECODED[:49]) == 0xFACF1BDB


@SWEEP
@given(st.binary(max_size=300))
def test_a_frame_with_its_own_crc_has_the_crc_residue(data):
    assert zlib.crc32(data + struct.pack("<I", protocol.crc32(data))) == protocol.CRC_RESIDUE


@pytest.mark.parametrize("size", [protocol.TELEMETRY_SIZE, protocol.COMMAND_SIZE])
def test_crc32_detects_every_error_of_up_to_4_bits_in_a_frame(size):
    """Hamming distance 5 at 53 bytes and 46 bytes (docs 6). The CRC is affine, so an
    error pattern passes only if the XOR of its columns (the CRC change each bit
    causes) is zero."""
    zero = protocol.crc32(bytes(size))
    columns = []
    for bit in range(8 * size):
        unit = bytearray(size)
        unit[bit // 8] = 1 << (bit % 8)
        columns.append(protocol.crc32(bytes(unit)) ^ zero)
    singles = set(columns)
    assert 0 not in singles and len(singles) == len(columns)          # 1 and 2 bits
    pairs = [a ^ b for a, b in itertools.combinations(columns, 2)]
    assert singles.isdisjoint(pairs)                                   # 3 bits
    assert len(set(pairs)) == len(pairs)                               # 4 bits


@pytest.mark.parametrize("data, encoded", COBS_VECTORS)
def test_cobs_matches_the_published_examples(data, encoded):
    assert protocol.cobs_encode(data) == encoded
    assert protocol.cobs_decode(encoded) == data


@pytest.mark.parametrize("data, encoded", COBS_VECTORS)
def test_the_stream_decoder_undoes_the_published_cobs_examples(data, encoded):
    """The in-place decoder of the hot path, as against cobs_decode."""
    assert protocol._cobs_decode_run(encoded) == data


@pytest.mark.parametrize("bad", [b"\x05\x11\x22", b"\x02", b"\x03\x11\x00\x22", b"\x00",
                                 b"\x02\x11\x04\x22"])
def test_cobs_decode_refuses_code_bytes_past_the_end_and_zeros(bad):
    with pytest.raises(protocol.CobsError):
        protocol.cobs_decode(bad)
    assert issubclass(protocol.CobsError, ValueError)


@SWEEP
@given(st.binary(max_size=1000))
def test_cobs_round_trips_any_bytes_without_zeros_on_the_wire(data):
    encoded = protocol.cobs_encode(data)
    assert 0 not in encoded
    assert len(encoded) <= len(data) + 1 + len(data) // 254
    assert protocol.cobs_decode(encoded) == data
    assert bytes(protocol._cobs_decode_run(encoded)) == data


@SWEEP
@given(st.binary(min_size=1, max_size=300).map(lambda b: b.replace(b"\x00", b"\x01")))
def test_the_in_place_cobs_decoder_agrees_with_cobs_decode_on_any_run(run):
    try:
        expected = protocol.cobs_decode(run)
    except protocol.CobsError:
        expected = None
    found = protocol._cobs_decode_run(run)
    assert (found if found is None else bytes(found)) == expected


def test_a_254_byte_frame_has_one_byte_of_cobs_overhead():
    assert len(protocol.cobs_encode(bytes(range(1, 255)))) == protocol.MAX_ENCODED
    assert len(protocol.cobs_encode(bytes(254))) == protocol.MAX_ENCODED


# --- Encoder ---------------------------------------------------------------------------

@pytest.mark.parametrize("arguments", [
    (65536, 0, (0.0,) * 7), (-1, 0, (0.0,) * 7), (0, 2 ** 64, (0.0,) * 7),
    (0, -1, (0.0,) * 7), (0, 0, (0.0,) * 6), (0, 0, (0.0,) * 8), (0, 0, (1e39,) + (0.0,) * 6),
    (0, 0, ("1",) + (0.0,) * 6), (0, 0, (0.0,) * 7, (256,) + (0,) * 6),
    (0, 0, (0.0,) * 7, (-1,) + (0,) * 6), (0, 0, (0.0,) * 7, (0,) * 6), (1.0, 0, (0.0,) * 7),
    (True, 0, (0.0,) * 7)])
def test_encode_telemetry_refuses_values_that_do_not_fit(arguments):
    with pytest.raises(ValueError):
        protocol.encode_telemetry(*arguments)


def test_encode_telemetry_accepts_numpy_numbers():
    frame = protocol.encode_telemetry(np.uint16(0x1234), np.int64(123456789),
                                      np.array(FAULT_POSE["positions"]),
                                      np.array(FAULT_POSE["status"], dtype=np.uint8))
    assert frame == FAULT_POSE_WIRE


def test_encode_telemetry_accepts_the_extremes():
    frame = protocol.encode_telemetry(65535, 2 ** 64 - 1, (3.4028234e38, -math.pi, 0.0, 1e-45,
                                                            math.nan, math.inf, -math.inf),
                                      (255,) * 7)
    assert len(frame) == WIRE_SIZE


@pytest.mark.parametrize("arguments", [
    (65536, 0, (0.0,) * 7), (-1, 0, (0.0,) * 7), (0, 2 ** 64, (0.0,) * 7), (0, -1, (0.0,) * 7),
    (0, 0, (0.0,) * 6), (0, 0, (0.0,) * 8), (0, 0, (1e39,) + (0.0,) * 6),
    (0, 0, ("1",) + (0.0,) * 6), (1.0, 0, (0.0,) * 7), (True, 0, (0.0,) * 7)])
def test_encode_command_refuses_values_that_do_not_fit(arguments):
    with pytest.raises(ValueError):
        protocol.encode_command(*arguments)


def test_encode_command_accepts_numpy_numbers_and_the_extremes():
    assert protocol.encode_command(np.uint16(0x1234), np.int64(123456789),
                                   np.array(COMMAND["positions"])) == COMMAND_WIRE
    frame = protocol.encode_command(65535, 2 ** 64 - 1, (3.4028234e38, -math.pi, 0.0, 1e-45,
                                                         math.nan, math.inf, -math.inf))
    assert len(frame) == COMMAND_WIRE_SIZE


def test_encode_frame_refuses_frames_longer_than_max_decoded():
    assert len(protocol.encode_frame(bytes(protocol.MAX_DECODED - 4))) == \
        protocol.MAX_ENCODED + 1
    with pytest.raises(ValueError):
        protocol.encode_frame(bytes(protocol.MAX_DECODED - 3))


# --- Decoder: one test per counter ------------------------------------------------------

def test_counters_have_exactly_the_documented_keys():
    decoder = StreamDecoder()
    assert set(decoder.counters) == set(EMPTY_COUNTERS)
    assert all(type(value) is int for value in decoder.counters.values())
    assert decoder.buffered() == 0 and decoder.empty_frames == 0


@pytest.mark.parametrize("wire, rejected_by", [
    (b"\x05\x11\x22\x00", "cobs_errors"),
    (protocol.encode_frame(b"\x01\x01\x07"), "length_errors"),
    (protocol.encode_frame(payload(length=52)), "length_errors"),
    (with_crc_error(ZERO_POSE_WIRE), "crc_errors"),
    (protocol.encode_frame(payload(version=2)), "unknown_version"),
    (protocol.encode_frame(payload(kind=3)), "unknown_type"),
])
def test_a_rejected_run_checks_to_no_frame_and_the_counter_it_fails(wire, rejected_by):
    """_check's pair, which the decoder branches on: (None, a counter's name)."""
    assert rejected_by in protocol.COUNTER_NAMES
    assert protocol._check(wire[:-1]) == (None, rejected_by)


def test_a_valid_run_checks_to_its_frame_and_no_counter():
    assert protocol._check(ZERO_POSE_WIRE[:-1]) == (telemetry(), None)
    command, rejected_by = protocol._check(COMMAND_WIRE[:-1])
    assert command.__class__ is Command and rejected_by is None


def test_a_run_that_is_not_cobs_is_a_cobs_error():
    assert decode(b"\x05\x11\x22\x00" + ZERO_POSE_WIRE) == (
        [telemetry()], counters(frames=1, cobs_errors=1, skipped_bytes=4))


def test_a_frame_shorter_than_the_minimum_is_a_length_error():
    short = protocol.encode_frame(b"\x01\x01\x07")      # 7 bytes decoded, CRC included
    assert decode(short + b"\x01\x00") == (
        [], counters(length_errors=2, skipped_bytes=len(short) + 2))


def test_a_short_frame_is_a_length_error_even_if_it_looks_consistent():
    """7 bytes, valid CRC 0x36bd8100: its first byte doubles as the length's high byte,
    so version 1, type 6, length 7 all seem to fit."""
    short = protocol.encode_frame(b"\x01\x06\x07")
    assert protocol.cobs_decode(short[:-1]) == bytes.fromhex("01 06 07 00 81 bd 36")
    assert decode(short)[1] == counters(length_errors=1, skipped_bytes=len(short))


def test_a_length_field_other_than_the_decoded_length_is_a_length_error():
    for length in (52, 54, 0, 0xFFFF):
        frame = protocol.encode_frame(payload(length=length))
        assert decode(frame) == ([], counters(length_errors=1, skipped_bytes=WIRE_SIZE))


def test_a_v1_telemetry_frame_of_the_wrong_size_is_a_length_error():
    longer = protocol.encode_frame(payload(length=54, body=bytes(46)))
    assert decode(longer) == ([], counters(length_errors=1, skipped_bytes=len(longer)))


def test_a_v1_command_frame_of_the_wrong_size_is_a_length_error():
    """Consistent length fields, but not the 46 bytes a command has: the telemetry's 53,
    one byte more or less."""
    for size in (45, 47, 53):
        frame = protocol.encode_frame(payload(kind=2, length=size, body=bytes(size - 8)))
        assert decode(frame) == ([], counters(length_errors=1, skipped_bytes=len(frame)))


def test_a_wrong_length_field_is_a_length_error_whatever_the_type():
    frame = protocol.encode_frame(payload(kind=9, length=20))
    assert decode(frame) == ([], counters(length_errors=1, skipped_bytes=WIRE_SIZE))


def test_a_frame_with_a_wrong_crc_is_a_crc_error():
    for offset in (0, 4, 13, 14, 41, 42, 48, 49, 52):
        assert decode(with_crc_error(FAULT_POSE_WIRE, offset))[1] == counters(
            crc_errors=1, skipped_bytes=WIRE_SIZE)
    assert decode(with_crc_error(FAULT_POSE_WIRE) + ZERO_POSE_WIRE) == (
        [telemetry()], counters(frames=1, crc_errors=1, skipped_bytes=WIRE_SIZE))


def test_an_unknown_version_is_counted_and_never_interpreted():
    # Its type and length fields would be errors in v1: they are not looked at.
    for frame in (protocol.encode_frame(payload(version=2)),
                  protocol.encode_frame(payload(version=0, kind=77, length=3)),
                  protocol.encode_frame(b"\x02" + bytes(200))):
        assert decode(frame) == ([], counters(unknown_version=1, skipped_bytes=len(frame)))


def test_the_crc_is_checked_before_the_version():
    wire = with_crc_error(protocol.encode_frame(payload(version=2)))
    assert decode(wire)[1] == counters(crc_errors=1, skipped_bytes=WIRE_SIZE)


def test_an_unknown_type_is_counted_and_dropped():
    for kind in (0, 3, 255):
        frame = protocol.encode_frame(payload(kind=kind))
        assert decode(frame + ZERO_POSE_WIRE) == (
            [telemetry()], counters(frames=1, unknown_type=1, skipped_bytes=WIRE_SIZE))
    other_size = protocol.encode_frame(payload(kind=3, length=12, body=bytes(4)))
    assert decode(other_size)[1] == counters(unknown_type=1, skipped_bytes=len(other_size))
    # The size of a command frame does not make another type a command.
    command_size = protocol.encode_frame(payload(kind=3, length=46, body=bytes(38)))
    assert decode(command_size)[1] == counters(unknown_type=1, skipped_bytes=48)


def test_a_command_with_a_nan_is_delivered_and_not_counted_as_nonfinite_telemetry():
    positions = (0.5, math.nan, 0.0, math.inf, 0.0, 0.0, 0.0)
    frames, found = decode(protocol.encode_command(7, 70, positions))
    assert found == counters(commands=1)
    assert math.isnan(frames[0].positions[1]) and frames[0].positions[3] == math.inf


def test_a_command_between_telemetry_frames_arrives_in_stream_order():
    stream = (ZERO_POSE_WIRE + COMMAND_WIRE + FAULT_POSE_WIRE + COMMAND_WIRE
              + protocol.encode_command(0x1235, 123466789, (0.0,) * 7))
    expected = [telemetry(), command(**COMMAND), telemetry(**FAULT_POSE),
                command(**COMMAND), command(0x1235, 123466789)]
    for chunk in (None, 1, 7, 48, 55):
        frames, found = decode(stream, chunk)
        assert frames == expected, chunk
        assert [type(f) for f in frames] == [Telemetry, Command, Telemetry, Command, Command]
        assert found == counters(frames=2, commands=3), chunk


def test_a_command_that_lost_the_delimiter_before_it_is_delivered():
    """After garbage without a 0x00, a truncated frame, or a delimiter hit by noise, the
    run's last 47 bytes are the command frame."""
    for garbage in (b"\x01\x02\x03", b"\x09" * 7, b"\x09" * 200, FAULT_POSE_WIRE[:30],
                    COMMAND_WIRE[:20], b"\x09" * 5000):
        for chunk in (None, 1, 47, 100):
            decoder = StreamDecoder()
            frames = []
            stream = garbage + COMMAND_WIRE + ZERO_POSE_WIRE
            for start in range(0, len(stream), chunk or len(stream)):
                frames += decoder.feed(stream[start:start + (chunk or len(stream))])
            assert frames == [command(**COMMAND), telemetry()], (len(garbage), chunk)
            assert decoder.counters["skipped_bytes"] == len(garbage), (len(garbage), chunk)
            assert accounted(decoder) == len(stream)
    joined = bytearray(FAULT_POSE_WIRE + COMMAND_WIRE + COMMAND_WIRE + ZERO_POSE_WIRE)
    joined[WIRE_SIZE + COMMAND_WIRE_SIZE - 1] = 0x42     # the first command's delimiter
    decoder = StreamDecoder()
    assert decoder.feed(bytes(joined)) == [telemetry(**FAULT_POSE), command(**COMMAND),
                                           telemetry()]
    assert decoder.counters == counters(frames=2, commands=1, cobs_errors=1,
                                        skipped_bytes=COMMAND_WIRE_SIZE)


def test_frames_of_both_types_that_lost_every_delimiter_but_the_last_all_arrive():
    frames = [protocol.encode_telemetry(0, 0, (0.0,) * 7),
              protocol.encode_command(1, 1, (0.1,) * 7),
              protocol.encode_command(2, 2, (0.2,) * 7),
              protocol.encode_telemetry(3, 3, (0.3,) * 7)]
    joined = b"\x07\x07" + b"".join(f[:-1] for f in frames) + b"\x00"
    decoder = StreamDecoder()
    found = decoder.feed(joined)
    assert [(type(f), f.sequence) for f in found] == [(Telemetry, 0), (Command, 1),
                                                      (Command, 2), (Telemetry, 3)]
    assert decoder.counters == counters(frames=2, commands=2, cobs_errors=1, skipped_bytes=2)
    assert decoder.undelimited_frames == 3 and accounted(decoder) == len(joined)


def test_an_oversized_run_that_ends_in_a_command_delivers_it():
    decoder = StreamDecoder()
    decoder.feed(b"\x01" * 300)
    assert decoder.feed(COMMAND_WIRE) == [command(**COMMAND)]
    assert decoder.counters == counters(commands=1, length_errors=1, skipped_bytes=300)
    assert accounted(decoder) == 300 + COMMAND_WIRE_SIZE


def test_every_single_byte_change_of_a_command_frame_is_rejected():
    """All 255 other values at each of the 48 positions of example 3, between telemetry
    frames and between command frames: the changed frame never yields a frame, and both
    neighbours still arrive."""
    for before, after in ((ZERO_POSE_WIRE, FAULT_POSE_WIRE),
                          (protocol.encode_command(1, 2, (0.25,) * 7), COMMAND_WIRE)):
        expected = decode(before + after)[0]
        for position, old in enumerate(COMMAND_WIRE):
            for new in range(256):
                if new == old:
                    continue
                changed = bytearray(COMMAND_WIRE)
                changed[position] = new
                stream = before + bytes(changed) + after
                decoder = StreamDecoder()
                assert decoder.feed(stream) == expected, (position, old, new)
                assert accounted(decoder) == len(stream)


def test_non_finite_values_are_delivered_and_counted():
    values = [(math.nan,) + (0.0,) * 6, (0.0,) * 6 + (math.inf,), (-math.inf,) * 7,
              (math.inf, -math.inf) + (0.0,) * 5]
    wire = b"".join(protocol.encode_telemetry(i, i, v) for i, v in enumerate(values))
    frames, found = decode(wire + ZERO_POSE_WIRE)
    assert found == counters(frames=5, nonfinite=4)
    assert [key(f) for f in frames] == [key(telemetry(i, i, v)) for i, v in enumerate(values)] \
        + [key(telemetry())]
    assert math.isnan(frames[0].positions[0]) and frames[1].positions[6] == math.inf


def test_the_largest_finite_float32_values_are_not_non_finite():
    extremes = (3.4028234663852886e38,) * 7      # their sum overflows float32, not float64
    assert decode(protocol.encode_telemetry(0, 0, extremes))[1] == counters(frames=1)


def test_reserved_status_bits_are_passed_on():
    status = (0xFE, 0xFF, 0x80, 0x02, 0x01, 0x00, 0x7F)
    frames, _ = decode(protocol.encode_telemetry(1, 2, (0.0,) * 7, status))
    assert frames[0].status == status


def test_empty_frames_are_idle_line_not_errors():
    decoder = StreamDecoder()
    assert decoder.feed(b"\x00\x00" + ZERO_POSE_WIRE + b"\x00" + FAULT_POSE_WIRE) == [
        telemetry(), telemetry(**FAULT_POSE)]
    assert decoder.counters == counters(frames=2)
    assert decoder.empty_frames == 3


def test_a_run_longer_than_max_encoded_is_one_length_error():
    for garbage in (b"\x01" * (protocol.MAX_ENCODED + 1), b"\x07" * 10000):
        for chunk in (None, 1, 100):
            frames, found = decode(garbage + b"\x00" + ZERO_POSE_WIRE, chunk)
            assert frames == [telemetry()], chunk
            assert found == counters(frames=1, length_errors=1,
                                     skipped_bytes=len(garbage) + 1), chunk


def test_a_run_of_max_encoded_bytes_is_decoded():
    frame = protocol.encode_frame(payload(kind=3, length=protocol.MAX_DECODED,
                                          body=b"\x01" * (protocol.MAX_DECODED - 8)))
    assert len(frame) == protocol.MAX_ENCODED + 1
    for chunk in (None, 1, 254, 255):
        assert decode(frame, chunk)[1] == counters(unknown_type=1, skipped_bytes=len(frame))


def test_an_oversized_run_counts_its_bytes_as_they_are_dropped():
    """All but its last 54 bytes, which are kept in case they are a frame."""
    decoder = StreamDecoder()
    decoder.feed(b"\x01" * 300)
    assert decoder.counters == counters(length_errors=1, skipped_bytes=300 - 54)
    assert decoder.buffered() == 54
    decoder.feed(b"\x01" * 50)
    assert decoder.counters == counters(length_errors=1, skipped_bytes=350 - 54)
    assert decoder.feed(b"\x00" + ZERO_POSE_WIRE) == [telemetry()]
    assert decoder.counters == counters(frames=1, length_errors=1, skipped_bytes=351)
    assert decoder.buffered() == 0


def test_a_truncated_frame_costs_only_itself():
    """The sender reset mid-frame and went on: the next frame lost its leading 0x00, so
    the cut frame and it form one run. The run's last 54 bytes are still the frame."""
    truncated = FAULT_POSE_WIRE[:30]        # its code byte 0x0b points past the cut
    for chunk in (None, 1, 7):
        assert decode(ZERO_POSE_WIRE + truncated + ZERO_POSE_WIRE, chunk) == (
            [telemetry(), telemetry()], counters(frames=2, cobs_errors=1, skipped_bytes=30))


def test_a_lost_delimiter_costs_only_the_frame_before_it():
    joined = bytearray(FAULT_POSE_WIRE + ZERO_POSE_WIRE + FAULT_POSE_WIRE)
    joined[WIRE_SIZE - 1] = 0x42            # the first frame's delimiter, hit by noise
    # The first frame and 0x42 (55 bytes) are left over: 0x42 is read as a code byte.
    assert decode(bytes(joined)) == ([telemetry(), telemetry(**FAULT_POSE)],
                                     counters(frames=2, cobs_errors=1, skipped_bytes=55))


def test_frames_that_lost_every_delimiter_but_the_last_all_arrive():
    frames = [protocol.encode_telemetry(i, i, (0.0,) * 7) for i in range(4)]
    joined = b"\x07\x07" + b"".join(f[:-1] for f in frames) + b"\x00"    # 2 + 4 * 54 bytes
    decoder = StreamDecoder()
    assert [f.sequence for f in decoder.feed(joined)] == [0, 1, 2, 3]
    assert decoder.counters == counters(frames=4, cobs_errors=1, skipped_bytes=2)
    assert decoder.undelimited_frames == 3 and accounted(decoder) == len(joined)


def test_garbage_without_a_delimiter_before_a_frame_costs_only_itself():
    for garbage in (b"\x01\x02\x03", b"\x09" * 200, b"\x09" * 201, b"\x09" * 5000):
        for chunk in (None, 1, 54, 100):
            frames, found = decode(garbage + FAULT_POSE_WIRE, chunk)
            assert frames == [telemetry(**FAULT_POSE)], (len(garbage), chunk)
            assert found["skipped_bytes"] == len(garbage), (len(garbage), chunk)
            assert found["frames"] == 1 and sum(found.values()) == len(garbage) + 2


def test_an_unfinished_frame_waits_in_the_buffer():
    decoder = StreamDecoder()
    assert decoder.feed(FAULT_POSE_WIRE[:-1]) == []
    assert decoder.buffered() == WIRE_SIZE - 1 and decoder.counters == counters()
    assert decoder.feed(b"\x00") == [telemetry(**FAULT_POSE)]
    assert decoder.buffered() == 0


def test_feed_accepts_bytearray_and_memoryview():
    decoder = StreamDecoder()
    assert decoder.feed(bytearray(ZERO_POSE_WIRE)) == [telemetry()]
    assert decoder.feed(memoryview(ZERO_POSE_WIRE)) == [telemetry()]
    assert decoder.feed(b"") == []


# --- Properties --------------------------------------------------------------------------

finite_float32 = st.floats(width=32, allow_nan=False, allow_infinity=False)
telemetry_values = st.tuples(st.integers(0, 65535), st.integers(0, 2 ** 64 - 1),
                             st.tuples(*[finite_float32] * 7),
                             st.tuples(*[st.integers(0, 255)] * 7))


@SWEEP
@given(telemetry_values)
def test_any_valid_telemetry_round_trips_in_55_bytes(value):
    wire = frame_of(value)
    assert len(wire) == WIRE_SIZE and wire.index(0) == WIRE_SIZE - 1
    assert decode(wire) == ([Telemetry(*value)], counters(frames=1))


command_values = st.tuples(st.integers(0, 65535), st.integers(0, 2 ** 64 - 1),
                           st.tuples(*[finite_float32] * 7))


@SWEEP
@given(command_values)
def test_any_valid_command_round_trips_in_48_bytes(value):
    wire = command_of(value)
    assert len(wire) == COMMAND_WIRE_SIZE and wire.index(0) == COMMAND_WIRE_SIZE - 1
    assert decode(wire) == ([Command(*value)], counters(commands=1))


@settings(SWEEP, suppress_health_check=[HealthCheck.too_slow], deadline=None)
@given(command_values, st.lists(st.integers(0, 255), min_size=3, max_size=3))
def test_no_single_byte_change_of_a_command_yields_a_frame(value, replacements):
    """As for telemetry (below), with a command frame between a telemetry frame and a
    command frame."""
    before, after = telemetry(1, 2, (0.25,) * 7), command(3, 4, (-0.5,) * 7)
    original = command_of(value)
    for position, old in enumerate(original):
        for new in {0x00, old ^ 0xFF, old ^ 0x01, old ^ 0x80, *replacements} - {old}:
            changed = bytearray(original)
            changed[position] = new
            stream = frame_of(before) + bytes(changed) + command_of(after)
            decoder = StreamDecoder()
            assert decoder.feed(stream) == [before, after], (position, old, new)
            assert accounted(decoder) == len(stream)


@settings(SWEEP, suppress_health_check=[HealthCheck.too_slow], deadline=None)
@given(telemetry_values, st.lists(st.integers(0, 255), min_size=3, max_size=3))
def test_no_single_byte_change_yields_a_frame(value, replacements):
    """Every position, replaced by 0x00, by its complement, with its low and high bit
    flipped, and by a few drawn values: the changed frame never yields a Telemetry, and
    both its neighbours still arrive. A changed delimiter joins the frame to the next one
    in one run, whose last 54 bytes are the next frame. A 0x00 inside splits the frame
    into two bad runs, neither of which yields a Telemetry either."""
    before, after = telemetry(1, 2, (0.25,) * 7), telemetry(3, 4, (-0.5,) * 7)
    original = frame_of(value)
    for position, old in enumerate(original):
        for new in {0x00, old ^ 0xFF, old ^ 0x01, old ^ 0x80, *replacements} - {old}:
            changed = bytearray(original)
            changed[position] = new
            stream = frame_of(before) + bytes(changed) + frame_of(after)
            decoder = StreamDecoder()
            frames = decoder.feed(stream)
            assert frames == [before, after], (position, old, new)
            assert accounted(decoder) == len(stream)


def untimed(sequence, value):
    """The wire bytes and the decoded frame of an untimed value: (time, positions, status)
    is telemetry, (time, positions) a command."""
    if len(value) == 3:
        return protocol.encode_telemetry(sequence, *value), telemetry(sequence, *value)
    return protocol.encode_command(sequence, *value), command(sequence, *value)


def build_stream(values, insertions):
    """Frames (seq = index; telemetry or command, see untimed) with garbage inserted:
    (stream, indices of untouched frames).

    An insertion at offset k goes before byte k. It touches the frame if it lands after
    the frame's first byte and before or on its delimiter. Garbage right before a frame's
    first byte does not touch it: the decoder finds the frame at the end of the run."""
    frames = [untimed(i, value)[0] for i, value in enumerate(values)]
    starts = list(itertools.accumulate([0] + [len(f) for f in frames]))
    total = starts[-1]
    touched = set()
    pieces = []
    cut = 0
    for fraction, garbage in sorted(insertions):
        offset = int(fraction * total)
        for index, start in enumerate(starts[:-1]):
            if start < offset < starts[index + 1]:
                touched.add(index)
        pieces.append(b"".join(frames)[cut:offset])
        pieces.append(garbage)
        cut = offset
    pieces.append(b"".join(frames)[cut:])
    return b"".join(pieces), set(range(len(frames))) - touched


untimed_values = st.tuples(st.integers(0, 2 ** 64 - 1), st.tuples(*[finite_float32] * 7),
                           st.tuples(*[st.integers(0, 255)] * 7))
untimed_commands = st.tuples(st.integers(0, 2 ** 64 - 1), st.tuples(*[finite_float32] * 7))
garbage_bytes = st.one_of(st.binary(min_size=1, max_size=80),
                          st.binary(min_size=250, max_size=600),
                          st.sampled_from([b"\x00", b"\x00\x00", b"\x01", b"\xff" * 300]))


@settings(SWEEP, suppress_health_check=[HealthCheck.too_slow], deadline=None)
@given(st.lists(st.one_of(untimed_values, untimed_commands), min_size=1, max_size=12),
       st.lists(st.tuples(st.floats(0, 1, exclude_max=True), garbage_bytes), max_size=6),
       st.lists(st.integers(1, 120), min_size=1, max_size=20))
def test_garbage_costs_at_most_the_frames_it_touches(values, insertions, chunk_sizes):
    stream, untouched = build_stream(values, insertions)
    decoder = StreamDecoder()
    frames = []
    position = 0
    for size in itertools.cycle(chunk_sizes):
        if position >= len(stream):
            break
        frames += decoder.feed(stream[position:position + size])
        position += size
        assert decoder.buffered() <= protocol.MAX_ENCODED
    sequences = [f.sequence for f in frames]
    assert sequences == sorted(set(sequences))               # in order, no duplicates
    for frame in frames:
        assert frame == untimed(frame.sequence, values[frame.sequence])[1]
    assert untouched <= set(sequences)
    assert accounted(decoder) == len(stream)


@settings(SWEEP, deadline=None)
@given(st.lists(st.one_of(st.binary(max_size=400), st.builds(frame_of, telemetry_values),
                          st.builds(lambda v: frame_of(v)[:-1], telemetry_values),
                          st.builds(command_of, command_values),
                          st.builds(lambda v: command_of(v)[:-1], command_values),
                          st.sampled_from([b"\x00", ZERO_POSE_WIRE[:20], ZERO_POSE_WIRE[20:],
                                           COMMAND_WIRE[:20], COMMAND_WIRE[20:]])),
                max_size=10),
       st.integers(1, 64))
def test_chunking_changes_neither_frames_nor_counters(pieces, chunk):
    stream = b"".join(pieces)
    whole, split = StreamDecoder(), StreamDecoder()
    frames_whole = whole.feed(stream)
    frames_split = []
    for start in range(0, len(stream), chunk):
        frames_split += split.feed(stream[start:start + chunk])
        assert split.buffered() <= protocol.MAX_ENCODED
    assert [key(f) for f in frames_split] == [key(f) for f in frames_whole]
    assert split.counters == whole.counters
    assert (split.buffered(), split.empty_frames, split.undelimited_frames) == (
        whole.buffered(), whole.empty_frames, whole.undelimited_frames)
    assert accounted(whole) == len(stream)


# --- Streams through a pseudo-terminal --------------------------------------------------

class PtyLink:
    """A serial line stand-in: bytes written on a pty's master end arrive on its slave
    end, in raw mode, in the reads the kernel makes of them."""

    PIECE = 1024    # below the tty's 4 kB input buffer, so a write never blocks

    def __init__(self):
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)
        self.decoder = StreamDecoder()
        self.reads = []
        self.max_buffered = 0

    def close(self):
        os.close(self.master)
        os.close(self.slave)

    def send(self, data):
        """Writes data, reads it back and decodes it: the Telemetry it completes."""
        frames = []
        for start in range(0, len(data), self.PIECE):
            piece = data[start:start + self.PIECE]
            written = 0
            while written < len(piece):
                written += os.write(self.master, piece[written:])
            frames += self.receive(len(piece))
        return frames

    def receive(self, count):
        frames = []
        while count > 0:
            ready, _, _ = select.select([self.slave], [], [], 5.0)
            assert ready, "the pty delivered too few bytes"
            chunk = os.read(self.slave, 4096)
            self.reads.append(len(chunk))
            count -= len(chunk)
            frames += self.decoder.feed(chunk)
            self.max_buffered = max(self.max_buffered, self.decoder.buffered())
        assert count == 0, "the pty delivered more bytes than were written"
        return frames


@pytest.fixture
def link():
    link = PtyLink()
    yield link
    link.close()


def test_the_pty_carries_every_byte_value_unchanged(link):
    """The test harness itself: raw mode, no newline or flow-control translation."""
    data = bytes(range(256)) * 3
    os.write(link.master, data)
    received = b""
    while len(received) < len(data):
        assert select.select([link.slave], [], [], 5.0)[0]
        received += os.read(link.slave, 4096)
    assert received == data


def test_a_frame_split_across_reads_arrives_whole(link):
    assert link.send(FAULT_POSE_WIRE[:20]) == []
    assert link.decoder.buffered() == 20
    assert link.send(FAULT_POSE_WIRE[20:40]) == []
    assert link.send(FAULT_POSE_WIRE[40:] + ZERO_POSE_WIRE[:1]) == [telemetry(**FAULT_POSE)]
    assert link.send(ZERO_POSE_WIRE[1:]) == [telemetry()]
    assert len(link.reads) >= 4
    assert link.decoder.counters == counters(frames=2)


def test_a_bad_crc_frame_between_good_ones_costs_only_itself(link):
    stream = ZERO_POSE_WIRE + with_crc_error(FAULT_POSE_WIRE) + FAULT_POSE_WIRE
    assert link.send(stream) == [telemetry(), telemetry(**FAULT_POSE)]
    assert link.decoder.counters == counters(frames=2, crc_errors=1, skipped_bytes=WIRE_SIZE)


def test_a_frame_cut_before_its_delimiter_costs_only_itself(link):
    """The sender stops mid-frame (a reset); after a pause it goes on with whole frames.
    Its last 5 bytes are cut, so the code byte 0x05 before the CRC points past the end."""
    assert link.send(ZERO_POSE_WIRE + FAULT_POSE_WIRE[:-5]) == [telemetry()]
    assert link.decoder.buffered() == WIRE_SIZE - 5
    assert link.send(ZERO_POSE_WIRE + FAULT_POSE_WIRE) == [telemetry(), telemetry(**FAULT_POSE)]
    assert link.decoder.counters == counters(frames=3, cobs_errors=1, skipped_bytes=50)
    assert accounted(link.decoder) == 4 * WIRE_SIZE - 5


def test_a_cut_frame_ended_by_a_delimiter_costs_only_itself(link):
    assert link.send(FAULT_POSE_WIRE[:-5] + b"\x00" + ZERO_POSE_WIRE) == [telemetry()]
    assert link.decoder.counters == counters(frames=1, cobs_errors=1, skipped_bytes=51)


def test_ten_kilobytes_without_a_delimiter_keep_the_buffer_bounded(link):
    garbage = bytes((7 * i) % 255 + 1 for i in range(10000))    # no 0x00 in it
    good = [protocol.encode_telemetry(i, 1000 * i, (0.1 * i,) * 7) for i in range(20)]
    assert link.send(garbage) == []
    assert link.max_buffered <= protocol.MAX_ENCODED and link.decoder.buffered() == 54
    assert link.decoder.counters == counters(length_errors=1, skipped_bytes=10000 - 54)
    frames = link.send(b"\x00" + b"".join(good))
    assert [f.sequence for f in frames] == list(range(20))
    assert link.decoder.counters == counters(frames=20, length_errors=1, skipped_bytes=10001)
    assert link.max_buffered <= protocol.MAX_ENCODED


def test_ten_kilobytes_then_frames_without_a_delimiter_lose_no_frame(link):
    garbage = bytes((7 * i) % 255 + 1 for i in range(10000))
    good = [protocol.encode_telemetry(i, 1000 * i, (0.1 * i,) * 7) for i in range(20)]
    frames = link.send(garbage + b"".join(good))
    assert [f.sequence for f in frames] == list(range(20))
    assert link.decoder.counters == counters(frames=20, length_errors=1, skipped_bytes=10000)
    assert link.max_buffered <= protocol.MAX_ENCODED


def test_garbage_then_good_frames_then_garbage_through_the_pty(link):
    good = [protocol.encode_telemetry(i, i, (0.0,) * 7) for i in range(100)]
    stream = b"\x13" * 300 + b"\x00" + b"".join(good[:50]) + b"\x05\x02\x03\x00" + \
        b"".join(good[50:]) + b"\x05" * 40
    frames = link.send(stream)
    assert [f.sequence for f in frames] == list(range(100))
    assert link.decoder.counters == counters(frames=100, length_errors=1, cobs_errors=1,
                                             skipped_bytes=301 + 4)
    assert link.decoder.buffered() == 40
    assert accounted(link.decoder) == len(stream)
