"""link/newest.py: the newest item at most rate_hz times a second, never held back
longer than one period (raptor/latest; the node's side is in test_serial_node.py)."""
import pytest

from raptor_viz.link import newest


def test_a_throttle_sends_the_first_item_and_then_the_newest_once_its_period_is_up():
    throttle = newest.NewestThrottle(10.0)
    assert throttle.offer("a", 0.0) == "a"
    assert throttle.offer("b", 0.03) is None
    assert throttle.offer("c", 0.06) is None
    assert throttle.due(0.09) is None
    assert throttle.due(0.1) == "c"          # b was replaced, never sent
    assert throttle.due(0.5) is None         # nothing held
    assert throttle.offer("d", 0.5) == "d"   # after a quiet period: at once


@pytest.mark.parametrize("rate", [0, -1.0, float("nan"), float("inf"), "10"])
def test_a_rate_that_is_not_a_positive_number_is_refused(rate):
    with pytest.raises(ValueError, match="rate_hz"):
        newest.NewestThrottle(rate)


def test_wait_s_says_when_the_held_item_is_due_so_that_the_caller_can_wake_then():
    throttle = newest.NewestThrottle(100.0)
    assert throttle.wait_s(0.0) == float("inf")          # nothing held
    throttle.offer("a", 0.0)
    assert throttle.wait_s(0.001) == float("inf")
    throttle.offer("b", 0.0099)                           # 0.1 ms early: held
    assert throttle.wait_s(0.0099) == pytest.approx(0.0001)
    assert throttle.wait_s(0.02) == 0.0                   # overdue: at once
    assert throttle.due(0.01) == "b"
