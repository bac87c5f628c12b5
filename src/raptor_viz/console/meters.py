"""Meters for the self-report: a widget's paint count, a counter's rate, and the time
each part of the console's update takes.

Qt (python_qt_binding) for PaintCounter (an event filter); RateMeter and PartTimes are
plain Python.
"""
import contextlib
import time

from python_qt_binding.QtCore import QEvent, QObject


class PaintCounter(QObject):
    """Counts paint events of a widget (the plots' viewport): the console's frame rate."""

    def __init__(self, widget):
        super(PaintCounter, self).__init__(widget)
        self.count = 0
        widget.installEventFilter(self)

    def eventFilter(self, watched, event):
        if event.type() == QEvent.Paint:
            self.count += 1
        return False


class RateMeter(object):
    """Events per second over the last `window` seconds of a growing counter."""

    def __init__(self, window=3.0):
        self.window = window
        self.samples = []

    def update(self, count, now):
        self.samples.append((now, count))
        while len(self.samples) > 2 and self.samples[0][0] < now - self.window:
            self.samples.pop(0)

    def rate(self):
        if len(self.samples) < 2:
            return 0.0
        (t0, c0), (t1, c1) = self.samples[0], self.samples[-1]
        return (c1 - c0) / (t1 - t0) if t1 > t0 else 0.0


class PartTimes(object):
    """Seconds spent in each named part of the console's update, summed since start:
    what each panel's update costs (issue 21: the update rose from 2.6 to 7.8 ms, and
    its mean alone could not say which panel took it). About 1 us per part timed."""

    def __init__(self, clock=time.perf_counter):
        self.clock = clock
        self.seconds = {}      # part -> s, in the order first timed

    @contextlib.contextmanager
    def part(self, name):
        started = self.clock()
        try:
            yield
        finally:
            self.seconds[name] = self.seconds.get(name, 0.0) + self.clock() - started

    def mean_ms(self, ticks):
        """part -> ms per update over `ticks` updates ({} before the first)."""
        if not ticks:
            return {}
        return {name: 1000.0 * seconds / ticks for name, seconds in self.seconds.items()}
