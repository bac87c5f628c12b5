"""Paces a recorded raw serial stream (raptor_serial_node ~record_raw) for replay. No ROS.

The recording is the bytes exactly as received, garbage included. Replay sends them
unchanged; each frame goes out when its device timestamp says, relative to the first
frame, so the replayed link has the recorded rate, gaps and bursts. Bytes that are not
a valid frame go out with the next frame, in their place in the stream.
"""
from raptor_viz.link import protocol


def paced_chunks(data, speed=1.0):
    """Yields (seconds after the start, bytes); the bytes add up to `data` exactly."""
    if speed <= 0:
        raise ValueError("speed must be positive")
    decoder = protocol.StreamDecoder()
    first_us = None
    pending = bytearray()
    start = 0
    while start < len(data):
        end = data.find(protocol.DELIMITER, start)
        end = len(data) if end < 0 else end + 1
        segment = data[start:end]
        start = end
        pending += segment
        frames = decoder.feed(segment)
        if frames:
            device_us = frames[-1].device_time_us
            if first_us is None:
                first_us = device_us
            yield max(0.0, (device_us - first_us) * 1e-6 / speed), bytes(pending)
            pending.clear()
    if pending:
        yield None, bytes(pending)   # trailing bytes: send them after the last frame
