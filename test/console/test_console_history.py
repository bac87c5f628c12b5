"""The console's scroll-back: bounded ring buffers and the min/max decimated view."""
import numpy as np
import pytest

from raptor_viz.console import history
from raptor_viz.console.history import JointHistory, RingBuffer, decimate

RATE = 500.0  # Hz, the arm's fastest


def feed(buffer, seconds, rate=RATE, start=0.0, chunk=1000, signal=np.sin):
    """Appends seconds of samples in chunks, as the console's timer does."""
    times = start + np.arange(int(round(seconds * rate))) / rate
    for first in range(0, times.size, chunk):
        part = times[first:first + chunk]
        buffer.extend(part, signal(part))
    return times


def test_the_qt_and_ros_free_module_imports_neither():
    source = open(history.__file__, encoding="utf-8").read()
    for forbidden in ("rospy", "python_qt_binding", "PyQt", "pyqtgraph"):
        assert forbidden not in source


def test_default_capacity_holds_ten_minutes_at_500_hz():
    assert history.DEFAULT_CAPACITY >= 10 * 60 * RATE
    buffer = RingBuffer()
    times = feed(buffer, 11 * 60.0, chunk=20000)
    oldest, newest = buffer.span()
    assert newest == times[-1]
    assert newest - oldest >= 600.0
    assert len(buffer) == buffer.capacity


def test_memory_is_bounded_and_allocated_once():
    buffer = RingBuffer(5000)
    before = buffer.nbytes
    assert before == 2 * 8 * 5000
    feed(buffer, 60.0)                       # 30 000 samples into 5 000 slots
    assert buffer.nbytes == before
    assert len(buffer) == 5000
    assert buffer.total == 30000
    console = JointHistory(["a", "b"])
    assert console.nbytes == 2 * 2 * 8 * history.DEFAULT_CAPACITY
    assert console.nbytes < 20e6             # per two joints: ~10 MB


@pytest.mark.parametrize("chunk", [1, 7, 999, 1000, 4999, 5001, 12000])
def test_wraps_keeping_the_newest_samples_in_order(chunk):
    buffer = RingBuffer(1000)
    times = feed(buffer, 10.0, chunk=chunk, signal=lambda t: t * 2.0)
    stored_t, stored_v = buffer.arrays()
    np.testing.assert_array_equal(stored_t, times[-1000:])
    np.testing.assert_array_equal(stored_v, times[-1000:] * 2.0)
    assert buffer.latest() == (times[-1], times[-1] * 2.0)


def test_append_one_at_a_time_equals_extend():
    one, many = RingBuffer(64), RingBuffer(64)
    times = np.arange(200) * 0.01
    for t in times:
        one.append(t, t + 1)
    many.extend(times, times + 1)
    np.testing.assert_array_equal(one.arrays()[0], many.arrays()[0])
    np.testing.assert_array_equal(one.arrays()[1], many.arrays()[1])


def test_window_returns_exactly_the_samples_in_the_interval_also_across_the_wrap():
    buffer = RingBuffer(1000)
    times = feed(buffer, 3.0, chunk=333, signal=lambda t: t)   # wrapped: oldest is t=1.0
    assert buffer.span() == (times[-1000], times[-1])
    t, v = buffer.window(1.5, 2.5)
    expected = times[(times >= 1.5) & (times <= 2.5)]
    np.testing.assert_array_equal(t, expected)
    np.testing.assert_array_equal(v, expected)
    # with one sample more on each side, for lines that reach the view's edges
    t, _ = buffer.window(1.5, 2.5, pad=1)
    assert t[0] < 1.5 and t[-1] > 2.5 and t.size == expected.size + 2
    # before the oldest kept sample, after the newest, and an empty interval
    assert buffer.window(0.0, 0.5)[0].size == 0
    assert buffer.window(10.0, 20.0)[0].size == 0
    assert buffer.window(2.0, 1.0)[0].size == 0
    t, _ = buffer.window(-100.0, 100.0)
    assert t.size == 1000


def test_times_never_go_backwards_and_a_restarted_clock_restarts_the_history():
    buffer = RingBuffer(100)
    buffer.extend([1.0, 2.0, 1.999, 3.0], [0, 0, 0, 0])     # jitter: clamped
    assert list(buffer.arrays()[0]) == [1.0, 2.0, 2.0, 3.0]
    buffer.extend([0.0, 0.1], [5, 6])                        # a replay started again
    assert buffer.restarts == 1
    assert list(buffer.arrays()[0]) == [0.0, 0.1]
    assert list(buffer.arrays()[1]) == [5, 6]


def spike_signal(count, where, height=50.0):
    values = np.sin(np.linspace(0, 6, count))
    values[where] = height
    return values


@pytest.mark.parametrize("bins", [10, 333, 1000])
def test_decimation_keeps_the_min_max_envelope_and_a_one_sample_spike(bins):
    count = 300000
    times = np.arange(count) / RATE
    values = spike_signal(count, 123457)
    values[200001] = -80.0
    out_t, out_v = decimate(times, values, bins)
    assert out_t.size <= 2 * bins + 6
    assert out_v.max() == 50.0 and out_t[out_v.argmax()] == times[123457]
    assert out_v.min() == -80.0 and out_t[out_v.argmin()] == times[200001]
    assert np.all(np.diff(out_t) >= 0)
    # every drawn point is a real sample
    index = np.searchsorted(times, out_t)
    np.testing.assert_array_equal(values[index], out_v)
    # within each run the envelope equals the run's true min and max
    per_bin = -(-count // bins)                  # ceil: runs of equal length from the start
    for b in (0, bins // 2, count // per_bin - 1):
        run = values[b * per_bin:(b + 1) * per_bin]
        inside = (out_t >= times[b * per_bin]) & (out_t <= times[(b + 1) * per_bin - 1])
        assert out_v[inside].min() == run.min() and out_v[inside].max() == run.max()


@pytest.mark.parametrize("count", [1201, 1647, 1799, 5000, 300001])
def test_the_first_and_newest_samples_are_always_drawn(count):
    # a constant joint (an elbow held beyond its limit): min and max are the run's first
    # sample, so without this the line would stop up to a run short of the newest value
    times = np.arange(count) / 100.0
    out_t, out_v = decimate(times, np.full(count, 2.27), 590)
    assert out_t[0] == times[0] and out_t[-1] == times[-1]
    assert out_t.size <= 2 * 590 + 6


def test_runs_stay_put_while_the_view_slides_along_new_data():
    buffer = RingBuffer(100000)
    rng = np.random.default_rng(7)
    times = np.arange(60000) / 500.0
    buffer.extend(times, rng.normal(size=times.size))
    before = buffer.view(20.0, 80.0, 300)
    buffer.extend(60000 / 500.0 + np.arange(37) / 500.0, rng.normal(size=37))
    after = buffer.view(20.0 + 37 / 500.0, 80.0 + 37 / 500.0, 300)
    # away from the edges the same points are drawn: no shimmer while following
    inner = (before[0] > 25.0) & (before[0] < 75.0)
    moved = (after[0] > 25.0) & (after[0] < 75.0)
    np.testing.assert_array_equal(before[0][inner], after[0][moved])
    np.testing.assert_array_equal(before[1][inner], after[1][moved])


def test_small_inputs_are_not_decimated():
    times = np.arange(100.0)
    out_t, out_v = decimate(times, times * 3, 50)
    np.testing.assert_array_equal(out_t, times)
    np.testing.assert_array_equal(out_v, times * 3)
    assert decimate(np.zeros(0), np.zeros(0), 10)[0].size == 0


def test_gaps_break_the_line_and_nan_runs_stay_gaps():
    times = np.concatenate([np.arange(0, 10, 0.01), np.arange(20, 30, 0.01)])  # 10 s gap
    values = np.ones_like(times)
    out_t, out_v = decimate(times, values, 100, gap=0.5)
    gaps = np.nonzero(np.isnan(out_v))[0]
    assert gaps.size == 1
    assert out_t[gaps[0] - 1] < 10 and out_t[gaps[0] + 1] >= 20
    values[500:900] = np.nan                     # whole runs of NaN
    values[100] = np.nan                         # one NaN inside a run: skipped
    out_t, out_v = decimate(times, values, 100)
    assert np.isnan(out_v).any()
    assert np.nanmax(out_v) == 1.0


def test_view_of_a_time_window_at_a_few_hundred_bins_is_small_and_reaches_the_edges():
    buffer = RingBuffer()
    feed(buffer, 600.0, chunk=50000)
    out_t, out_v = buffer.view(100.0, 400.0, 500, gap=0.5)
    assert out_t.size <= 2 * 500 + 4
    assert out_t[0] <= 100.0 and out_t[-1] >= 400.0
    assert not np.isnan(out_v).any()
    assert out_v.max() == pytest.approx(1.0, abs=1e-4)
    assert out_v.min() == pytest.approx(-1.0, abs=1e-4)


def test_joint_history_sorts_samples_into_their_joints_ignoring_unknown_names():
    joints = JointHistory(["a", "b"], capacity=10)
    joints.add([1.0, 2.0], [("a", "b", "x"), ("b", "a")], [(1.0, 2.0, 9.0), (20.0, 10.0)])
    assert list(joints.buffers["a"].arrays()[1]) == [1.0, 10.0]
    assert list(joints.buffers["b"].arrays()[1]) == [2.0, 20.0]
    joints.add([3.0], ("a", "b"), [(3.0, 30.0)])
    assert joints.buffers["b"].latest() == (3.0, 30.0)
    assert joints.earliest_time() == 1.0 and joints.latest_time() == 3.0


def test_the_thinner_passes_100_hz_whole_and_cuts_500_hz_to_its_rate():
    interval = 1.0 / history.COMMAND_RATE_HZ
    jitter = np.random.default_rng(3).uniform(-0.00099, 0.00099, 1000)
    thinner = history.Thinner(interval)
    stamps = 100.0 + np.arange(1000) / 100.0 + jitter     # 10 s at 100 Hz, jittery
    assert all(thinner.keep(s) for s in stamps)
    thinner = history.Thinner(interval)
    stamps = 200.0 + np.arange(5000) / 500.0              # 10 s of commands at 500 Hz
    kept = [s for s in stamps if thinner.keep(s)]
    assert len(kept) == pytest.approx(10 * history.COMMAND_RATE_HZ, abs=2)
    assert thinner.kept == len(kept) and thinner.skipped == stamps.size - len(kept)
    assert np.diff(kept).max() < 1.5 * interval          # evenly: no hole in the curve
    assert thinner.keep(150.0)                            # the clock went back: kept
    assert not thinner.keep(150.0 + interval / 2)
    assert not thinner.keep(float("nan"))
    with pytest.raises(ValueError):
        history.Thinner(0.0)


def test_the_command_history_covers_as_long_as_the_joints():
    assert history.COMMAND_CAPACITY / history.COMMAND_RATE_HZ == history.HISTORY_SECONDS
    commands = JointHistory(["a"], capacity=history.COMMAND_CAPACITY)
    assert commands.nbytes <= history.DEFAULT_CAPACITY * 16 / 4     # a quarter of a joint's
