"""Replay sends a recording unchanged, paced by its frames' device clock; a file of two
sessions (two launches, with or without session headers) replays both, one after the
other, with every frame; and every frame it cannot use is counted, by reason."""
import calendar
import os
import threading
import time

import pytest

from conftest import PACKAGE_DIR

from raptor_viz.link import port_reader, port_writer, protocol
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


# -- sessions and the frames replay cannot use -----------------------------------------

POSE = [0.1, -0.5, 1.0, 0.2, 0.1, 0.0, 0.05]


def launch(frames, rate=200.0, start_s=0.0):
    """What one launch of raptor_serial_node received: `frames` telemetry frames at
    `rate`, the device clock starting at start_s (a device that started with the node)."""
    return b"".join(protocol.encode_telemetry(k, int(round((start_s + k / rate) * 1e6)), POSE)
                    for k in range(frames))


def two_launches(headers, first=200, second=400, rate=200.0):
    """A file appended to by two launches, each device clock from 0; with the session
    header each launch writes now, or without (a recording from before the headers)."""
    header = port_writer.session_header
    return ((header(1000.0) if headers else b"") + launch(first, rate)
            + (header(2000.0) if headers else b"") + launch(second, rate))


@pytest.mark.parametrize("headers", [True, False], ids=["headers", "no headers"])
def test_a_second_session_is_paced_after_the_first_never_in_one_burst(headers):
    report = replay.Report()
    times = [at for at, _ in replay.paced_chunks(two_launches(headers), report=report)]
    assert times[:200] == pytest.approx([k / 200 for k in range(200)])
    second = times[199] + replay.SESSION_GAP_S
    assert times[200:] == pytest.approx([second + k / 200 for k in range(400)])
    assert report.sessions == 2 and report.frames == 600 and report.unusable() == 0
    assert (report.headers, report.clock_restarts) == ((2, 0) if headers else (0, 1))


def test_the_session_headers_are_not_sent_and_nothing_else_is_left_out():
    data = two_launches(headers=True)
    sent = b"".join(chunk for _, chunk in replay.paced_chunks(data))
    assert sent == b"\x00" + launch(200) + b"\x00" + launch(400)   # the headers' 0x00 stay
    assert protocol.StreamDecoder().feed(sent) and b"raptor_viz raw" not in sent


def test_every_frame_it_cannot_use_is_counted_with_its_reason():
    good = launch(10)
    bad_crc = bytearray(protocol.encode_telemetry(10, 50000, POSE))
    bad_crc[20] ^= 0x40
    short = protocol.encode_frame(b"\x01\x01\x05")             # 7 bytes: below the minimum
    future = protocol.encode_frame(b"\x02\x01\x08\x00")        # version 2: not ours
    half = protocol.encode_telemetry(11, 55000, POSE)[:30]     # the node stopped mid-frame
    data = (port_writer.session_header(1.0) + good + bytes(bad_crc) + short + future + half
            + port_writer.session_header(2.0) + launch(5) + launch(1)[:12])
    report = replay.Report()
    list(replay.paced_chunks(data, report=report))
    assert dict(report.unused) == {replay.GARBLED: 1, replay.WRONG_LENGTH: 1,
                                   replay.UNKNOWN: 1, replay.CUT: 2}
    assert report.frames == 15 and report.sessions == 2
    assert report.describe() == (
        "2 sessions (2 with a header), 15 frames, 0 commands; not usable: 1 garbled, "
        "1 wrong length, 1 unknown version or type, 2 cut at a session boundary")


def test_a_half_frame_before_a_clock_restart_is_cut_at_the_boundary():
    data = launch(20) + protocol.encode_telemetry(20, 100000, POSE)[:25] + b"\x00" + launch(20)
    report = replay.inspect(data)
    assert report.clock_restarts == 1 and dict(report.unused)[replay.CUT] == 1
    assert report.unusable() == 1 and report.frames == 40


def test_a_clean_recording_says_every_frame_is_usable():
    assert replay.inspect(launch(30)).describe() == (
        "1 session, 30 frames, 0 commands; every frame usable")


class PtyCounter(object):
    """raptor_serial_node's reading side of a replay: the frames that arrive on the pty."""

    def __init__(self, link):
        self.reader = port_reader.PortReader(link, 1000000, 0.01, 0.05, lambda *a: None)
        self.decoder = protocol.StreamDecoder()
        self.frames = 0
        self.running = True
        self.reader.read(0.001)
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        while self.running:
            self.frames += len(self.decoder.feed(self.reader.read(0.005)))
            time.sleep(0.002)      # a node publishes what it read before it reads again

    def stop(self):
        time.sleep(0.2)
        self.running = False
        self.thread.join(1.0)
        self.reader.close()


@pytest.mark.parametrize("headers", [True, False], ids=["headers", "no headers"])
def test_a_file_appended_to_by_two_launches_replays_every_frame(tmp_path, headers):
    """Sent as raptor_replay sends it (paced, into a pty): every frame arrives. The second
    launch's 1000 frames, timed before the end of the first and so sent at once, were
    more than a pty holds (before: 300-500 of 2000 lost here)."""
    output = port_writer.PtyOutput(str(tmp_path / "replay"))
    counter = PtyCounter(output.link)
    start = time.monotonic()
    recording = two_launches(headers, first=1000, second=1000, rate=500.0)
    for at, chunk in replay.paced_chunks(recording, speed=2.0, session_gap_s=0.1):
        # the wait read once, as raptor_replay does: the clock moves between two reads
        wait = None if at is None else start + at - time.monotonic()
        if wait is not None and wait > 0:
            time.sleep(wait)
        output.write(chunk)
    counter.stop()
    output.close()
    assert (counter.frames, output.dropped_bytes) == (2000, 0)


def test_the_protocol_page_shows_the_session_header_byte_for_byte():
    """docs/protocol.md §9's example: a session begun at 2026-12-13 20:30:00 UTC."""
    page = open(os.path.join(PACKAGE_DIR, "docs", "protocol.md"), encoding="utf-8").read()
    shown = page[page.index("## 9. The raw recording file"):]
    shown = shown[shown.index("as it is in the file:"):].split("\n\n")[1]
    assert bytes.fromhex(shown.replace("\n", " ")) == port_writer.session_header(
        calendar.timegm((2026, 12, 13, 20, 30, 0)))
    assert port_writer.read_session_header(
        port_writer.session_header(1797193800.0)[1:-1]) == 1797193800.0
