"""Replay sends a recording unchanged, paced by its frames' device clock."""
import pytest

from raptor_viz.model import joints
from raptor_viz.sim import emulator, replay


def recording():
    emu = emulator.Emulator(50, "code_5_7", joints.load(),
                            [emulator.parse_fault("garbage@0.1"),
                             emulator.parse_fault("drop@0.2+0.09")])
    return b"".join(emu.frame(k).data for k in range(30)) + b"\x01\x02partial"


def test_replay_sends_every_byte_in_order():
    data = recording()
    assert b"".join(chunk for _, chunk in replay.paced_chunks(data)) == data


def test_frames_go_out_at_their_device_times():
    times = [at for at, _ in replay.paced_chunks(recording()) if at is not None]
    expected = [k / 50 for k in range(30) if not 10 <= k < 15]   # 0.2 .. 0.3 s dropped
    assert times == pytest.approx(expected)


def test_speed_scales_the_times():
    fast = [at for at, _ in replay.paced_chunks(recording(), speed=2.0) if at is not None]
    assert fast[-1] == pytest.approx(29 / 50 / 2)


def test_trailing_bytes_are_sent_last():
    assert list(replay.paced_chunks(recording()))[-1] == (None, b"\x01\x02partial")
