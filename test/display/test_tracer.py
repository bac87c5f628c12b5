"""display/tracer.py: a tip that is not finite is not traced (test/fuzz_topics.test)."""
import math

import pytest

from raptor_viz.display import tracer


@pytest.mark.parametrize("t, point", [
    (1.0, (math.inf, 0.0, 0.0)), (1.0, (0.0, -math.inf, 0.0)), (1.0, (0.0, 0.0, math.nan)),
    (math.nan, (0.5, 0.0, 0.0)), (math.inf, (0.5, 0.0, 0.0)),
])
def test_a_tip_that_is_not_finite_is_not_traced_and_ends_the_stretch(t, point):
    trace = tracer.Trace(window_s=10.0, min_step_m=0.001)
    assert trace.add(0.0, (0.0, 0.0, 0.0)) and trace.add(0.5, (0.1, 0.0, 0.0))
    assert not trace.add(t, point)
    assert trace.add(1.5, (0.2, 0.0, 0.0))
    assert trace.points() == [(0.0, 0.0, 0.0), (0.1, 0.0, 0.0), (0.2, 0.0, 0.0)]
    assert trace.segments() == [((0.0, 0.0, 0.0), (0.1, 0.0, 0.0))]    # no line over it
    assert all(math.isfinite(v) for segment in trace.segments() for p in segment for v in p)


def test_the_first_tip_may_not_be_finite_either():
    trace = tracer.Trace()
    assert not trace.add(0.0, (math.nan, 0.0, 0.0))
    assert trace.points() == [] and trace.segments() == []
    assert trace.add(0.1, (0.3, 0.0, 0.0)) and trace.points() == [(0.3, 0.0, 0.0)]
