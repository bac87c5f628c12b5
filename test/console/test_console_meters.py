"""console/meters.py's PartTimes: the time each part of the console's update takes,
per update, for the self-report (what each panel costs)."""
import pytest

from raptor_viz.console.meters import PartTimes


class Clock(object):
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


def test_each_part_is_summed_and_given_per_update_in_ms():
    clock = Clock()
    times = PartTimes(clock)
    for _ in range(4):
        with times.part("joint plots"):
            clock.now += 0.003
        with times.part("camera"):
            clock.now += 0.001
        clock.now += 0.5                        # between updates: in no part
    with times.part("joint plots"):             # a part timed twice in one update
        clock.now += 0.002
    assert times.mean_ms(4) == pytest.approx({"joint plots": 3.5, "camera": 1.0})
    assert list(times.mean_ms(4)) == ["joint plots", "camera"]


def test_a_part_that_raises_is_still_counted_and_nothing_before_the_first_update():
    clock = Clock()
    times = PartTimes(clock)
    assert times.mean_ms(0) == {}
    try:
        with times.part("preview"):
            clock.now += 0.002
            raise ValueError("a bad verdict")
    except ValueError:
        pass
    assert times.mean_ms(1) == pytest.approx({"preview": 2.0})
