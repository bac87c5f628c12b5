"""Meters for the self-report: a widget's paint count, and a counter's rate.

Qt (python_qt_binding) for PaintCounter (an event filter); RateMeter is plain Python.
"""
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
