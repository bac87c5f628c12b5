"""When a camera or a network stream is stale, and when to try to reopen it. No ROS.

A network camera (rtsp://, http:// through OpenCV's FFmpeg backend) that stops
delivering does not say so: a read just waits. raptor_camera therefore bounds each read
(read_timeout_s), calls a source stale when its last frame is older than stale_after_s,
and reopens it after a delay that doubles from reopen_first_s up to reopen_max_s, so that
a camera that is gone for minutes is not hammered with connections, and one that is back
is picked up within reopen_max_s. A stale picture is never shown as live: the node
publishes nothing until a new frame comes (each frame is published once, stamped when it
was read), and says how old the last one is on /diagnostics.

The numbers live in config/camera/stream.yaml (with why), read by settings().
"""
import collections

from raptor_viz.model import data_files, schema

Settings = collections.namedtuple(
    "Settings", "stale_after_s read_timeout_s open_timeout_s reopen_first_s reopen_max_s "
                "reopen_factor")

SCHEMA = schema.Section([
    ("stream", schema.Section([
        ("stale_after_s", schema.Number(unit="s", positive=True)),
        ("read_timeout_s", schema.Number(unit="s", positive=True)),
        ("open_timeout_s", schema.Number(unit="s", positive=True)),
        ("reopen_first_s", schema.Number(unit="s", positive=True)),
        ("reopen_max_s", schema.Number(unit="s", positive=True)),
        ("reopen_factor", schema.Number(minimum=1)),
    ], rules=[lambda value, path, context: _ordered(value, path, context)])),
])


def _ordered(value, path, context):
    if value["reopen_max_s"] < value["reopen_first_s"]:
        context.fail(path + ["reopen_max_s"], "must be at least reopen_first_s (%r s), not %r"
                     % (value["reopen_first_s"], value["reopen_max_s"]))


def settings(path=None):
    """config/camera/stream.yaml's Settings (or another file's); DataFileError if bad."""
    path = data_files.config_path("stream.yaml", "camera") if path is None else path
    where = data_files.shown_path(path)
    document = data_files.read_yaml(path, where)
    SCHEMA.check(document, [], schema.Context(where))
    return Settings(**dict((k, float(v)) for k, v in document["stream"].items()))


def is_network(source):
    """A URL for FFmpeg (rtsp://, http://, https://, udp://...), not a device or file."""
    return "://" in source and not source.startswith("file://")


class Backoff(object):
    """Delays before each reopening: first, first*factor, ... capped at maximum; reset()
    after a frame, so the next loss starts at `first` again."""

    def __init__(self, first, maximum, factor):
        self.first, self.maximum, self.factor = first, maximum, factor
        self.next_delay = first

    def delay(self):
        """The delay to wait before this attempt; the next one will be longer."""
        delay = self.next_delay
        self.next_delay = min(self.maximum, self.next_delay * self.factor)
        return delay

    def reset(self):
        self.next_delay = self.first


class Freshness(object):
    """How old the last frame is, and whether the source is stale (no frame for longer
    than stale_after, or none yet since `start`). Times are seconds on one clock."""

    def __init__(self, stale_after, start):
        self.stale_after = stale_after
        self.start = start
        self.last_frame = None
        self.reported_stale = False

    def frame(self, now):
        """A frame came at `now`. Returns the age it ended (s) if the source was
        reported stale, else None: the caller says once that it is back."""
        back = None
        if self.reported_stale:
            back = now - (self.last_frame if self.last_frame is not None else self.start)
        self.last_frame = now
        self.reported_stale = False
        return back

    def age(self, now):
        """Seconds since the last frame (None: no frame yet)."""
        return None if self.last_frame is None else now - self.last_frame

    def stale(self, now):
        since = self.last_frame if self.last_frame is not None else self.start
        return now - since > self.stale_after

    def newly_stale(self, now):
        """True once per stale spell, when it starts: the caller logs one line."""
        if self.stale(now) and not self.reported_stale:
            self.reported_stale = True
            return True
        return False
