"""The emulator sends what it says it commanded, and its faults do what they are named."""
import math

import pytest

from raptor_viz.link import protocol
from raptor_viz.model import joints
from raptor_viz.sim import emulator

RATE = 100.0


def plan(*faults, noise=True):
    return emulator.Emulator(RATE, "code_5_7", joints.load(),
                             [emulator.parse_fault(f) for f in faults], seed=1, noise=noise)


def decode(data):
    return protocol.StreamDecoder().feed(data)


def test_each_frame_decodes_to_its_logged_command():
    emu = plan()
    for k in range(0, 300, 7):
        out = emu.frame(k)
        (frame,) = decode(out.data)
        assert frame.sequence == k == out.command.sequence
        assert frame.device_time_us == out.command.device_time_us == round(k * 1e6 / RATE)
        assert list(frame.positions) == out.command.positions


def test_noise_keeps_a_resting_joint_changing():
    emu = plan()
    rotate = [emu.frame(k).command.positions[5] for k in range(50)]   # commanded 0
    assert len(set(rotate)) > 40
    assert max(abs(v) for v in rotate) < 1e-3


@pytest.mark.parametrize("text, expected", [
    ("freeze@2.5+1:wrist_pitch", emulator.Fault("freeze", 2.5, 1.0, "wrist_pitch")),
    ("garbage@3", emulator.Fault("garbage", 3.0, 0.0, None)),
    ("close@1+0.5", emulator.Fault("close", 1.0, 0.5, None)),
])
def test_faults_parse(text, expected):
    assert emulator.parse_fault(text) == expected


@pytest.mark.parametrize("text", ["freeze@2+1", "close@1+1:jaw", "melt@1+1", "nan@1:jaw",
                                  "nan@1+1:knee", "drop@x+1"])
def test_bad_faults_are_refused_with_a_reason(text):
    with pytest.raises(ValueError):
        emulator.parse_fault(text)


def test_freeze_holds_the_joint_bit_identical():
    emu = plan("freeze@1+1:elbow_pivot")
    values = {emu.frame(k).command.positions[2] for k in range(110, 190)}
    assert len(values) == 1


def test_limit_puts_the_joint_10_degrees_beyond_its_upper_limit():
    emu = plan("limit@1+1:elbow_pivot")
    (frame,) = decode(emu.frame(150).data)
    assert frame.positions[2] == pytest.approx(math.radians(130.0), abs=1e-6)


def test_nan_and_sensor_fault_reach_the_wire():
    emu = plan("nan@1+1:wrist_yaw", "sensor@1+1:jaw")
    (frame,) = decode(emu.frame(150).data)
    assert math.isnan(frame.positions[4])
    assert frame.status[6] & protocol.STATUS_SENSOR_FAULT


def test_dropped_frames_use_up_their_sequence_numbers():
    emu = plan("drop@1+0.1")
    assert emu.frame(105).data == b"" and not emu.frame(105).command.sent
    assert decode(emu.frame(111).data)[0].sequence == 111


def test_bad_crc_frames_are_rejected_and_the_next_is_fine():
    emu = plan("badcrc@1+0.1")
    decoder = protocol.StreamDecoder()
    assert decoder.feed(emu.frame(105).data) == []
    assert decoder.counters["crc_errors"] == 1
    assert len(decoder.feed(emu.frame(120).data)) == 1


def test_a_garbage_burst_costs_no_frame():
    emu = plan("garbage@1")
    decoder = protocol.StreamDecoder()
    frames = decoder.feed(b"".join(emu.frame(k).data for k in range(95, 106)))
    assert [f.sequence for f in frames] == list(range(95, 106))
    assert decoder.counters["skipped_bytes"] >= emulator.GARBAGE_BURST_BYTES


def test_close_holds_the_port_closed_for_its_duration():
    emu = plan("close@1+0.5")
    assert not emu.port_closed(0.99) and emu.port_closed(1.0) and emu.port_closed(1.49)
    assert not emu.port_closed(1.5)
    assert emu.frame(120).data == b""
