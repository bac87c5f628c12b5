"""Scroll-back of the joint values: bounded ring buffers and a decimated view for plotting.

Pure numpy, no Qt, no ROS. One RingBuffer per joint holds (time, value) pairs, time in
seconds (any clock, non-decreasing) and value as plotted. Its memory is allocated once:
the newest sample overwrites the oldest when it is full.

Plotting 300 000 points per joint 25 times a second is too slow, so the console draws
decimate()'s min/max envelope: for each of about one bin per pixel it keeps the bin's
smallest and largest value, in time order. A one-sample spike therefore survives any
zoom level, which a plain every-n-th-sample view would drop.

The master arm's commands (raptor/command) get a JointHistory of their own, thinned on
arrival by a Thinner to at most COMMAND_RATE_HZ: they are drawn as a reference curve,
and the master arm is moved by hand.
"""
import math

import numpy as np

#: The console keeps this much history at the highest rate the arm sends (thesis 7.2,
#: "go back in the log"): 11 minutes, so that a full 10 minutes is always there.
HISTORY_SECONDS = 660.0
MAX_RATE_HZ = 500.0
DEFAULT_CAPACITY = int(HISTORY_SECONDS * MAX_RATE_HZ)

#: Commands are kept at up to this rate (a Thinner of 8 ms), for as long as the joints:
#: 100 commands/s pass whole while their stamps jitter by less than 1 ms, 500/s are cut
#: to 125/s. One pixel of a plot is ~45 ms at the default 30 s span.
COMMAND_RATE_HZ = 125.0
COMMAND_CAPACITY = int(HISTORY_SECONDS * COMMAND_RATE_HZ)

#: A sample this much older than the newest one means the clock went back (a replay
#: restarted, a new ROS time source): the history starts again instead of mixing runs.
RESTART_BACKWARDS_S = 1.0


class RingBuffer(object):
    """(time, value) samples with a fixed capacity; times kept non-decreasing."""

    def __init__(self, capacity=DEFAULT_CAPACITY):
        if capacity < 1:
            raise ValueError("capacity must be positive")
        self.capacity = int(capacity)
        self._t = np.zeros(self.capacity, dtype=np.float64)
        self._v = np.zeros(self.capacity, dtype=np.float64)
        self._start = 0          # physical index of the oldest sample
        self._count = 0
        self.total = 0           # samples ever added (also those overwritten since)
        self.restarts = 0        # times the history started again (clock went back)

    def __len__(self):
        return self._count

    @property
    def nbytes(self):
        return self._t.nbytes + self._v.nbytes

    def clear(self):
        self._start = 0
        self._count = 0

    # -- adding -----------------------------------------------------------------------

    def append(self, time, value):
        self.extend(np.array([time], dtype=np.float64), np.array([value], dtype=np.float64))

    def extend(self, times, values):
        times = np.asarray(times, dtype=np.float64).ravel()
        values = np.asarray(values, dtype=np.float64).ravel()
        if times.shape != values.shape:
            raise ValueError("times and values differ in length")
        if times.size == 0:
            return
        times = self._monotonic(times)
        if times is None:
            return
        values = values[-times.size:]
        self.total += times.size
        if times.size >= self.capacity:
            self._t[:] = times[-self.capacity:]
            self._v[:] = values[-self.capacity:]
            self._start, self._count = 0, self.capacity
            return
        end = (self._start + self._count) % self.capacity
        first = min(times.size, self.capacity - end)
        self._t[end:end + first] = times[:first]
        self._v[end:end + first] = values[:first]
        rest = times.size - first
        if rest:
            self._t[:rest] = times[first:]
            self._v[:rest] = values[first:]
        overflow = self._count + times.size - self.capacity
        if overflow > 0:
            self._start = (self._start + overflow) % self.capacity
            self._count = self.capacity
        else:
            self._count += times.size

    def _monotonic(self, times):
        """The new times made non-decreasing (jitter clamped). A big step back restarts
        the history: only what follows the last such step is kept."""
        previous = self.latest_time()
        while True:
            base = -np.inf if previous is None else previous
            running = np.maximum.accumulate(np.concatenate(([base], times)))[1:]
            back = np.nonzero(times < running - RESTART_BACKWARDS_S)[0]
            if not back.size:
                return running
            self.clear()
            self.restarts += 1
            previous = None
            times = times[back[0]:]

    # -- reading ----------------------------------------------------------------------

    def latest_time(self):
        if not self._count:
            return None
        return float(self._t[(self._start + self._count - 1) % self.capacity])

    def latest(self):
        """(time, value) of the newest sample, or None."""
        if not self._count:
            return None
        index = (self._start + self._count - 1) % self.capacity
        return float(self._t[index]), float(self._v[index])

    def span(self):
        """(oldest time, newest time), or None when empty."""
        if not self._count:
            return None
        return float(self._t[self._start]), self.latest_time()

    def _segments(self):
        """The stored samples as one or two physical slices, oldest first."""
        end = self._start + self._count
        if end <= self.capacity:
            return [slice(self._start, end)]
        return [slice(self._start, self.capacity), slice(0, end - self.capacity)]

    def arrays(self):
        """Copies of all (times, values), oldest first."""
        parts = self._segments()
        return (np.concatenate([self._t[s] for s in parts]),
                np.concatenate([self._v[s] for s in parts]))

    def _logical_index(self, time, side):
        """Where `time` would go in the oldest-first order (as numpy.searchsorted)."""
        position = 0
        for part in self._segments():
            found = int(np.searchsorted(self._t[part], time, side=side))
            position += found
            if found < part.stop - part.start:
                break
        return position

    def _take(self, first, stop, copy=True):
        """Logical samples first..stop-1; copy=False: views where they are contiguous."""
        begin, end = self._start + first, self._start + stop
        if end <= self.capacity or begin >= self.capacity:
            shift = self.capacity if begin >= self.capacity else 0
            part = slice(begin - shift, end - shift)
            if not copy:
                return self._t[part], self._v[part]
            return self._t[part].copy(), self._v[part].copy()
        head, tail = slice(begin, self.capacity), slice(0, end - self.capacity)
        return (np.concatenate((self._t[head], self._t[tail])),
                np.concatenate((self._v[head], self._v[tail])))

    def _bounds(self, t0, t1, pad):
        """Logical (first, stop) of the samples in [t0, t1] and pad more each side."""
        if not self._count or t1 < t0:
            return 0, 0
        first = max(self._logical_index(t0, "left") - pad, 0)
        stop = min(self._logical_index(t1, "right") + pad, self._count)
        return first, max(stop, first)

    def window(self, t0, t1, pad=0, copy=True):
        """The samples with t0 <= time <= t1, oldest first; pad: that many more samples on
        each side (so that a drawn line reaches the edges of a view). copy=False may
        return views of the buffer, valid only until the next extend()."""
        first, stop = self._bounds(t0, t1, pad)
        if stop == first:
            return np.zeros(0), np.zeros(0)
        return self._take(first, stop, copy)

    def view(self, t0, t1, bins, gap=None):
        """What to draw for [t0, t1] at `bins` columns: decimate()'s envelope of the
        samples there (one more on each side), its runs anchored to the sample count so
        that they stay put while the view follows new data, with a NaN point in every gap
        longer than `gap` seconds so the line breaks where no data arrived."""
        first, stop = self._bounds(t0, t1, 1)
        times, values = self.window(t0, t1, pad=1, copy=False)
        anchor = self.total - self._count + first   # samples ever added before times[0]
        return decimate(times, values, bins, gap, anchor)   # new arrays (fancy indexing)


def decimate(times, values, bins, gap=None, anchor=0):
    """About 2 * bins points (at most 2 * bins + 6) keeping every run's min and max.

    The samples are cut into runs of n = ceil(count / bins) samples; each run gives its
    smallest and largest value at their own times, in time order, and the first and the
    last sample are always kept (a line reaches the view's edges and the newest value).
    anchor: the number of samples before times[0] in the whole record; runs start at
    multiples of n from there, so a view that slides along the data keeps its runs and
    its drawn points do not shimmer. With 2 * bins samples or fewer everything is
    returned. NaN values are skipped unless a whole run is NaN (a gap).
    gap: insert a (time, NaN) point wherever consecutive samples are further apart.
    """
    times = np.asarray(times, dtype=np.float64)
    values = np.asarray(values, dtype=np.float64)
    count = times.size
    bins = int(bins)
    if bins < 1 or count <= 2 * bins:
        indices = np.arange(count)
    else:
        per_bin = -(-count // bins)
        head = (-int(anchor)) % per_bin
        body = (count - head) // per_bin * per_bin
        parts = [np.array([0, count - 1])]
        if head:
            parts.append(_envelope_indices(values[:head].reshape(1, -1)))
        parts.append(head + _envelope_indices(values[head:head + body].reshape(-1, per_bin)))
        if head + body < count:
            parts.append(head + body + _envelope_indices(values[head + body:].reshape(1, -1)))
        indices = np.unique(np.concatenate(parts))
    out_t, out_v = times[indices], values[indices]
    if gap is not None and count > 1:
        out_t, out_v = _break_gaps(times, indices, out_t, out_v, gap)
    return out_t, out_v


def _envelope_indices(blocks):
    """Flat indices of each row's min and max, the earlier first."""
    rows, width = blocks.shape
    if np.isnan(blocks).any():
        missing = np.isnan(blocks)
        low = np.where(missing, np.inf, blocks).argmin(axis=1)
        high = np.where(missing, -np.inf, blocks).argmax(axis=1)
    else:
        low, high = blocks.argmin(axis=1), blocks.argmax(axis=1)
    base = np.arange(rows) * width
    out = np.empty(2 * rows, dtype=np.int64)
    out[0::2] = base + np.minimum(low, high)
    out[1::2] = base + np.maximum(low, high)
    return out


def _break_gaps(times, indices, out_t, out_v, gap):
    jumps = np.nonzero(np.diff(times) > gap)[0]    # a gap between sample j and j + 1
    if not jumps.size:
        return out_t, out_v
    where = np.searchsorted(indices, jumps, side="right")
    # only gaps between two drawn points (not ones inside a run's own span of points)
    keep = (where > 0) & (where < indices.size)
    where, jumps = where[keep], jumps[keep]
    return (np.insert(out_t, where, times[jumps]),
            np.insert(out_v, where, np.nan))


class Thinner(object):
    """Keeps a sample only if its stamp is at least `interval` seconds after the last one
    kept (or before it: a clock that went back loses nothing), so at most 1 / interval
    samples a second. A rate below that passes whole, however its stamps jitter within
    the difference; a rate above it is cut to a whole fraction of itself."""

    #: Stamps this much closer than the interval still count as far enough (rounding,
    #: and ROS stamps in whole nanoseconds).
    EPSILON_S = 1e-6

    def __init__(self, interval):
        if not interval > 0:
            raise ValueError("interval must be positive")
        self.interval = float(interval)
        self.kept = 0
        self.skipped = 0
        self._last = None

    def keep(self, stamp):
        """True if the sample stamped `stamp` (s) is to be kept."""
        if not math.isfinite(stamp) or (
                self._last is not None
                and 0.0 <= stamp - self._last < self.interval - self.EPSILON_S):
            self.skipped += 1
            return False
        self._last = stamp
        self.kept += 1
        return True


class JointHistory(object):
    """One RingBuffer per joint, fed with whole JointState-like samples."""

    def __init__(self, names, capacity=DEFAULT_CAPACITY):
        self.names = list(names)
        self.buffers = {name: RingBuffer(capacity) for name in self.names}

    def add(self, times, names, positions):
        """times: (n,) stamps; names: the n samples' joint names (one tuple for all, or a
        list of n tuples); positions: (n, len(names)) values. Unknown names are ignored."""
        times = np.asarray(times, dtype=np.float64).ravel()
        if not times.size:
            return
        if names and isinstance(names[0], str):
            groups = {tuple(names): np.arange(times.size)}
        else:
            groups = {}
            for index, sample_names in enumerate(names):
                groups.setdefault(tuple(sample_names), []).append(index)
        for sample_names, rows in groups.items():
            rows = np.asarray(rows)
            block = np.asarray([positions[r] for r in rows], dtype=np.float64)
            if block.ndim != 2:
                continue
            for column, name in enumerate(sample_names):
                buffer = self.buffers.get(name)
                if buffer is not None and column < block.shape[1]:
                    buffer.extend(times[rows], block[:, column])

    @property
    def nbytes(self):
        return sum(buffer.nbytes for buffer in self.buffers.values())

    def latest_time(self):
        stamps = [b.latest_time() for b in self.buffers.values() if len(b)]
        return max(stamps) if stamps else None

    def earliest_time(self):
        spans = [b.span()[0] for b in self.buffers.values() if len(b)]
        return min(spans) if spans else None
