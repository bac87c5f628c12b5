"""Fuzz: random and mutated chunks never crash the decoder or forge a frame.

Deterministic (one seeded random.Random). 200,000 chunks in make test: every mutation
kind comes thousands of times and every decoder counter moves (asserted below), which is
what a broken resynchronisation or length check trips on; make test-long feeds two
million (test/sweeps.py), for rarer coincidences. Every Telemetry and Command delivered must be
one that was encoded. A mutated frame that passes the CRC-32 and the length checks has a chance of
about 2**-32, so with this seed none does. The buffer stays bounded throughout, and each
decoder accounts for every byte it was fed (docs/protocol.md, section 4).
"""
import math
import random
import struct
import time

from raptor_viz.link import protocol
from sweeps import samples

SEED = 20140607
CHUNKS = samples(200000, 2000000)
POOL = 600              # distinct valid telemetry frames
COMMAND_POOL = 300      # distinct valid command frames
FRESH_EVERY = 20000     # chunks before the long-lived decoder is checked and replaced
WIRE_SIZE = 55
COMMAND_WIRE_SIZE = 48


def key(frame):
    """A Telemetry or Command as a hashable value in which NaN equals NaN."""
    return (type(frame).__name__, frame.sequence, frame.device_time_us,
            struct.pack("<7f", *frame.positions), getattr(frame, "status", None))


def random_value(rng, index):
    positions = [rng.uniform(-math.pi, math.pi) for _ in range(6)] + [rng.uniform(0, 0.1)]
    if rng.random() < 0.05:
        positions[rng.randrange(7)] = rng.choice((math.nan, math.inf, -math.inf))
    status = [0] * 7
    if rng.random() < 0.2:
        status[rng.randrange(7)] = rng.choice((protocol.STATUS_SENSOR_FAULT, 0xFF, 0x80))
    return index, rng.randrange(2 ** 64), positions, status


def random_bytes(rng, count):
    """rng.randbytes(count), which Python 3.8 (Noetic's) lacks: the same bytes, as 3.9
    defines it (3.8's getrandbits refuses 0 bits; 3.9's draws nothing for them)."""
    return rng.getrandbits(count * 8).to_bytes(count, "little") if count else b""


def build_pool(rng):
    """(wire frames, keys of the Telemetry and Command they decode to). Besides telemetry
    and commands, the pool holds CRC-valid frames of other versions, other types and
    wrong length fields, so that mutations of those are fuzzed too; none of them may
    ever be delivered."""
    frames, keys = [], set()
    for index in range(POOL):
        value = random_value(rng, index)
        frame = protocol.encode_telemetry(*value)
        frames.append(frame)
        keys.add(key(protocol.StreamDecoder().feed(frame)[0]))
    for index in range(COMMAND_POOL):
        sequence, device_time_us, positions, _ = random_value(rng, index)
        frame = protocol.encode_command(sequence, device_time_us, positions)
        frames.append(frame)
        keys.add(key(protocol.StreamDecoder().feed(frame)[0]))
    for _ in range(POOL // 10):
        body = random_bytes(rng, rng.randrange(4, 60))
        version, kind = rng.choice([(2, 1), (0, 1), (255, 7), (1, 2), (1, 3), (1, 0), (1, 1)])
        length = len(body) + 8 if rng.random() < 0.7 else rng.randrange(65536)
        size = protocol.FRAME_SIZES.get((version, kind))
        if size is not None:    # a known type: never of its size, so never delivered
            length = size + rng.choice((-1, 1))
        frames.append(protocol.encode_frame(struct.pack("<BBH", version, kind, length) + body))
    return frames, keys


def mutate(rng, frame):
    """One frame with one to three random mutations of the kinds noise and a broken
    sender make."""
    data = bytearray(frame)
    for _ in range(rng.choice((1, 1, 1, 2, 3))):
        if not data:
            break
        kind = rng.randrange(7)
        i = rng.randrange(len(data))
        if kind == 0:       # bit flip
            data[i] ^= 1 << rng.randrange(8)
        elif kind == 1:     # byte replaced, often by 0x00
            data[i] = 0 if rng.random() < 0.3 else rng.randrange(256)
        elif kind == 2:     # deletion of 1-4 bytes
            del data[i:i + rng.randrange(1, 5)]
        elif kind == 3:     # insertion
            data[i:i] = random_bytes(rng, rng.randrange(1, 4))
        elif kind == 4:     # duplication of a slice
            j = min(len(data), i + rng.randrange(1, 30))
            data[i:i] = data[i:j]
        elif kind == 5:     # truncation: the rest never comes
            del data[i:]
        else:               # swap of two bytes
            j = rng.randrange(len(data))
            data[i], data[j] = data[j], data[i]
    return bytes(data)


def pieces(rng, frames):
    """An endless mix of the byte strings a serial line might deliver."""
    while True:
        roll = rng.random()
        if roll < 0.30:
            yield rng.choice(frames)
        elif roll < 0.60:
            yield mutate(rng, rng.choice(frames))
        elif roll < 0.70:
            yield b"".join(rng.choice(frames) for _ in range(rng.randrange(2, 6)))
        elif roll < 0.80:
            yield random_bytes(rng, rng.randrange(0, 64))
        elif roll < 0.85:
            # Long runs without a delimiter, to overflow the buffer.
            yield random_bytes(rng, rng.randrange(200, 700)).replace(b"\x00", b"\x01")
        elif roll < 0.90:
            yield bytes(rng.choice((0, 1, 0xFF)) for _ in range(rng.randrange(1, 8)))
        else:
            # Splices: the start of one frame and the end of another.
            a, b = rng.choice(frames), rng.choice(frames)
            yield a[:rng.randrange(len(a))] + b[rng.randrange(len(b)):]


class Checked:
    """A decoder and the bytes it was fed, checked after every chunk."""

    def __init__(self, keys):
        self.decoder = protocol.StreamDecoder()
        self.keys = keys
        self.fed = 0

    def feed(self, chunk):
        self.fed += len(chunk)
        frames = self.decoder.feed(chunk)
        for frame in frames:
            assert key(frame) in self.keys, frame
        assert self.decoder.buffered() <= protocol.MAX_ENCODED
        return len(frames)

    def check_accounts(self):
        counters = self.decoder.counters
        assert (WIRE_SIZE * counters["frames"] + COMMAND_WIRE_SIZE * counters["commands"]
                + counters["skipped_bytes"]
                - self.decoder.undelimited_frames + self.decoder.empty_frames
                + self.decoder.buffered()) == self.fed


def test_random_and_mutated_chunks_yield_only_frames_that_were_sent():
    rng = random.Random(SEED)
    frames, keys = build_pool(rng)
    source = pieces(rng, frames)
    started = time.perf_counter()
    totals = dict.fromkeys(protocol.COUNTER_NAMES, 0)
    delivered = chunks = 0
    next_fresh = FRESH_EVERY
    checked = Checked(keys)

    def retire(decoder):
        decoder.check_accounts()
        for name, value in decoder.decoder.counters.items():
            totals[name] += value

    while chunks < CHUNKS:
        piece = next(source)
        if rng.random() < 0.02:
            # A fresh decoder that sees only this piece.
            fresh = Checked(keys)
            delivered += fresh.feed(piece)
            retire(fresh)
            chunks += 1
            continue
        # Into the long-lived decoder: whole, cut at one or two random places, or now and
        # then one byte at a time.
        if rng.random() < 0.01:
            cuts = list(range(1, len(piece)))
        else:
            cuts = sorted(rng.randrange(len(piece) + 1) for _ in range(rng.randrange(3)))
        for start, end in zip([0] + cuts, cuts + [len(piece)]):
            delivered += checked.feed(piece[start:end])
            chunks += 1
        if chunks >= next_fresh:
            retire(checked)
            checked = Checked(keys)
            next_fresh += FRESH_EVERY
    retire(checked)
    elapsed = time.perf_counter() - started

    # The run exercised every path: each counter moved, and many frames got through.
    assert all(totals[name] > 0 for name in protocol.COUNTER_NAMES), totals
    assert delivered == totals["frames"] + totals["commands"] > CHUNKS // 10
    assert totals["commands"] > CHUNKS // 50
    print("\n%d chunks, %d frames delivered, %.1f s; %s" % (chunks, delivered, elapsed,
                                                            totals))
