"""Decoder throughput: frames/s of protocol.StreamDecoder, against a byte-at-a-time
baseline (bench/naive_decoder.py) and against what an RS-485 line can carry at all.

The input is what the emulator sends: its frames for the chapter 6 motion at 500
frames/s, sensor noise included, joined into one buffer. StreamDecoder is timed on the
whole buffer in one feed() call, and fed one frame (55 bytes) per call, which is what the
node does at low rates (one read per frame); the baseline on a slice of it. Each figure is
the best of three runs; every decoder must deliver the same frames.
Line rate: a frame is 55 bytes, 10 bits per byte on the wire (8N1: start, 8 data, stop).
"""
import time

from raptor_viz.link import protocol
from raptor_viz.model import joints
from raptor_viz.sim import emulator

import common
from naive_decoder import NaiveDecoder

BAUDS = (115200, 1000000)
BITS_PER_BYTE = 10


def make_stream(count, rate=500.0):
    plan = emulator.Emulator(rate, "chapter6", joints.load())
    return b"".join(plan.frame(k).data for k in range(count))


def line_rate(baud):
    return baud / float(BITS_PER_BYTE) / (protocol.TELEMETRY_RUN + 1)


def run(frames=200000, naive_frames=20000):
    started = time.monotonic()
    data = make_stream(frames)
    size = protocol.TELEMETRY_RUN + 1
    assert len(data) == frames * size
    reference = protocol.StreamDecoder().feed(data)
    assert len(reference) == frames

    whole = common.best_rate(lambda: protocol.StreamDecoder().feed(data), frames)

    pieces = [data[i:i + size] for i in range(0, len(data), size)]

    def per_frame():
        decoder = protocol.StreamDecoder()
        for piece in pieces:
            decoder.feed(piece)
    chunked = common.best_rate(per_frame, frames)

    part = data[:naive_frames * size]
    naive_out = NaiveDecoder().feed(part)
    if naive_out != reference[:naive_frames]:
        raise AssertionError("the naive decoder disagrees with StreamDecoder")
    chunked_out = []
    decoder = protocol.StreamDecoder()
    for piece in pieces[:naive_frames]:
        chunked_out += decoder.feed(piece)
    if chunked_out != reference[:naive_frames]:
        raise AssertionError("StreamDecoder fed frame by frame disagrees with one feed")
    naive = common.best_rate(lambda: NaiveDecoder().feed(part), naive_frames)

    result = {
        "frames": frames, "bytes": len(data), "naive_frames": naive_frames,
        "stream_decoder_one_buffer_fps": whole,
        "stream_decoder_per_frame_fps": chunked,
        "naive_bytewise_fps": naive,
        "speedup_vs_naive": whole / naive,
        "line_rate_fps": {str(baud): line_rate(baud) for baud in BAUDS},
        "identical_output": True,
        "run_s": time.monotonic() - started,
    }
    common.log("decoder: %.0f frames/s (one buffer), %.0f (frame by frame), naive %.0f; "
               "line rate %.0f at 115200, %.0f at 1 Mbaud"
               % (whole, chunked, naive, line_rate(115200), line_rate(1000000)))
    return result


if __name__ == "__main__":
    import json
    print(json.dumps(run(50000, 5000), indent=1))
