"""Health checks: limits flagged not clamped, frozen and jumping joints, NaN, drops, stale."""
import math

import pytest

from raptor_viz.link import health
from raptor_viz.model import data_files, joints
from continuous_limits import continuous_registry

JOINTS = joints.load().names   # in frame order
OK = (0,) * 7
RATE = 100.0  # Hz


@pytest.fixture
def thresholds():
    return health.thresholds_from_yaml(data_files.load_yaml("health.yaml"))


def sensors(at_rest="dithers"):
    """The package's sensor models, with every joint's behaviour at rest set."""
    models = health.sensors_from_yaml(data_files.load_yaml("sensors.yaml"), joints.load())
    return {name: model._replace(at_rest=at_rest) for name, model in models.items()}


@pytest.fixture
def monitor(thresholds):
    return health.HealthMonitor(joints.load(), thresholds, sensors())


def pose(t):
    """A slow motion within the limits: every joint changes every frame."""
    return [0.1 * math.sin(t), -0.5 + 0.1 * math.sin(t), 1.0 + 0.1 * math.sin(t),
            0.1 * math.cos(t), 0.05 * math.sin(t), 0.2 * math.sin(t), 0.05 + 0.01 * math.sin(t)]


def run(monitor, seconds, start=0.0, edit=None, status=OK, sequence_start=0):
    """Feeds frames at RATE; edit(t, q) may change a frame. Returns the last host time."""
    count = int(round(seconds * RATE))
    t = start
    for i in range(count):
        t = start + i / RATE
        q = pose(t)
        if edit is not None:
            edit(t, q)
        monitor.update(t, (sequence_start + i) % 65536, int(round(t * 1e6)), q, status)
    return t


def flags_of(monitor, now, joint):
    return monitor.joint_flags(now)[JOINTS.index(joint)]


def test_clean_motion_raises_no_flag(monitor):
    now = run(monitor, 3.0)
    assert monitor.joint_flags(now) == [0] * 7
    assert monitor.link_state(now) == health.LINK_OK
    assert monitor.frame_rate(now) == pytest.approx(RATE, rel=0.02)


def test_a_value_outside_its_limit_is_flagged_and_kept_as_measured(monitor):
    def beyond_elbow_limit(t, q):
        q[2] = math.radians(125.0)        # the elbow stops at 120 deg
    now = run(monitor, 0.5, edit=beyond_elbow_limit)
    assert flags_of(monitor, now, "elbow_pivot") & health.FLAG_OUT_OF_LIMITS
    joint = monitor.snapshot(now).joints[2]
    assert joint.position == math.radians(125.0)
    assert joint.margin == pytest.approx(-math.radians(5.0))


def test_a_value_just_inside_the_tolerance_is_not_flagged(monitor, thresholds):
    def at_the_stop(t, q):
        q[2] = math.radians(120.0) + 0.5 * thresholds.limit_tolerance_rad
    now = run(monitor, 0.5, edit=at_the_stop)
    assert not flags_of(monitor, now, "elbow_pivot") & health.FLAG_OUT_OF_LIMITS


def test_a_jaw_opened_past_100_mm_is_flagged(monitor):
    def wide(t, q):
        q[6] = 0.120
    assert flags_of(monitor, run(monitor, 0.5, edit=wide), "jaw") & health.FLAG_OUT_OF_LIMITS


def test_a_joint_stuck_while_others_move_is_frozen(monitor, thresholds):
    def stuck_wrist(t, q):
        q[3] = 0.25
    now = run(monitor, thresholds.frozen_after_s + 0.5, edit=stuck_wrist)
    assert flags_of(monitor, now, "wrist_pitch") & health.FLAG_FROZEN
    assert not flags_of(monitor, now, "elbow_pivot") & health.FLAG_FROZEN


def test_a_short_standstill_is_not_frozen(monitor, thresholds):
    def brief(t, q):
        q[3] = 0.25
    now = run(monitor, 0.5 * thresholds.frozen_after_s, edit=brief)
    assert not flags_of(monitor, now, "wrist_pitch") & health.FLAG_FROZEN


def test_an_arm_held_still_with_holding_sensors_is_not_frozen(thresholds):
    holding = health.HealthMonitor(joints.load(), thresholds, sensors("holds"))

    def still(t, q):
        q[:] = pose(0.0)
    now = run(holding, thresholds.frozen_after_s * 3, edit=still)
    assert holding.joint_flags(now) == [0] * 7


def test_a_holding_sensor_at_rest_while_another_joint_moves_is_not_frozen(thresholds):
    """The rule before issue 13 (unchanged while another joint moved) called this frozen:
    66 false alarms a minute on a healthy arm with filtered sensors."""
    holding = health.HealthMonitor(joints.load(), thresholds, sensors("holds"))

    def wrist_at_rest(t, q):
        q[3] = 0.25
    now = run(holding, thresholds.frozen_after_s * 3, edit=wrist_at_rest)
    assert not flags_of(holding, now, "wrist_pitch") & health.FLAG_FROZEN


def test_a_dithering_sensor_frozen_on_the_only_moving_joint_is_caught(monitor, thresholds):
    """The old rule needed another joint to move: a frozen sensor on the only joint that
    moves was never caught."""
    def only_the_elbow_moves_and_its_sensor_froze(t, q):
        q[:] = pose(0.0)
        q[2] = 1.0 + (0.1 * math.sin(t) if t < 0.3 else 0.1 * math.sin(0.3))
    now = run(monitor, 0.3 + thresholds.frozen_after_s + 0.05,
              edit=only_the_elbow_moves_and_its_sensor_froze)
    assert flags_of(monitor, now, "elbow_pivot") & health.FLAG_FROZEN


def test_a_holding_sensor_commanded_to_move_that_does_not_is_frozen(thresholds):
    holding = health.HealthMonitor(joints.load(), thresholds, sensors("holds"))
    registry = joints.load()
    elbow = registry.index("elbow_pivot")
    t = 0.0
    for i in range(int(1.5 * RATE)):
        t = i / RATE
        q = pose(0.0)                          # the reading does not move
        holding.update(t, i, int(t * 1e6), q, OK)
        command = list(q)
        command[elbow] += 0.2 * t              # 0.2 rad/s commanded
        holding.command(t, command)
    assert flags_of(holding, t, "elbow_pivot") & health.FLAG_FROZEN
    assert not flags_of(holding, t, "wrist_pitch") & health.FLAG_FROZEN   # not commanded
    assert holding.snapshot(t).joints[elbow].tracking_error == pytest.approx(0.3, abs=0.01)
    # commands that stopped arriving say nothing about the joint
    later = t + thresholds.command_timeout_s + 0.01
    assert not flags_of(holding, later, "elbow_pivot") & health.FLAG_FROZEN
    assert math.isnan(holding.snapshot(later).joints[elbow].tracking_error)


def test_a_frozen_joint_recovers_when_it_moves_again(monitor, thresholds):
    def stuck(t, q):
        q[3] = 0.25
    now = run(monitor, thresholds.frozen_after_s + 0.5, edit=stuck)
    now = run(monitor, 0.1, start=now + 1 / RATE, sequence_start=1000)
    assert not flags_of(monitor, now, "wrist_pitch") & health.FLAG_FROZEN


def test_the_device_sensor_fault_bit_is_flagged(monitor):
    status = (0, 0, 0, 0, 1, 0, 0)
    now = run(monitor, 0.2, status=status)
    assert flags_of(monitor, now, "wrist_yaw") & health.FLAG_SENSOR_FAULT
    assert not flags_of(monitor, now, "wrist_pitch") & health.FLAG_SENSOR_FAULT


def test_a_step_faster_than_the_velocity_limit_is_a_jump_held_for_a_while(monitor, thresholds):
    def step(t, q):
        if t >= 0.5:
            q[0] += 0.5                   # 0.5 rad in 10 ms = 50 rad/s against 1 rad/s
    now = run(monitor, 0.6, edit=step)
    assert flags_of(monitor, now, "shoulder_azimuth") & health.FLAG_JUMP
    assert not flags_of(monitor, now, "elbow_pivot") & health.FLAG_JUMP
    later = run(monitor, thresholds.flag_hold_s + 0.2, start=now + 1 / RATE, edit=step,
                sequence_start=60)
    assert not flags_of(monitor, later, "shoulder_azimuth") & health.FLAG_JUMP


def test_jump_speed_uses_device_time_not_host_arrival(monitor):
    """Two frames that arrive together over the host but are 10 ms apart on the device
    are a normal motion, not a jump."""
    q = pose(0.0)
    monitor.update(1.000, 0, 0, q, OK)
    q2 = list(q)
    q2[0] += 0.005                        # 0.5 rad/s over 10 ms of device time
    monitor.update(1.0001, 1, 10000, q2, OK)
    assert not flags_of(monitor, 1.0001, "shoulder_azimuth") & health.FLAG_JUMP


def test_a_non_finite_value_is_flagged_and_only_that_joint_is_not_usable(monitor):
    run(monitor, 0.5)
    q = pose(0.5)
    q[1] = float("nan")
    usable = monitor.update(0.5, 50, 500000, q, OK)
    assert usable == (True, False, True, True, True, True, True)
    flags = flags_of(monitor, 0.5, "shoulder_elevation")
    assert flags & health.FLAG_NOT_FINITE and flags & health.FLAG_NOT_MEASURED
    assert not flags_of(monitor, 0.5, "elbow_pivot")
    assert math.isnan(monitor.snapshot(0.5).joints[1].margin)
    assert math.isnan(monitor.snapshot(0.5).joints[1].position)


def _one_joint_nan(index, seconds, monitor, start):
    t = start
    for i in range(int(seconds * RATE)):
        t = start + (i + 1) / RATE
        q = pose(t)
        q[index] = float("nan")
        usable = monitor.update(t, 50 + i, int(t * 1e6), q, OK)
        assert sum(usable) == 6 and not usable[index]
    return t


def test_one_nan_joint_for_30_s_leaves_the_link_ok_and_the_others_measured(monitor):
    """Issue 19: one failed sensor must not blind the arm. The link is not stale (frames
    arrive), the joint is not measured for as long as it fails, the others are clean."""
    last = run(monitor, 0.5)
    t = _one_joint_nan(4, 30.0, monitor, last)
    assert monitor.link_state(t) == health.LINK_OK
    snapshot = monitor.snapshot(t)
    yaw = snapshot.joints[4]
    assert yaw.flags & health.FLAG_NOT_MEASURED and not yaw.flags & health.FLAG_STALE
    assert yaw.measured_age == pytest.approx(30.0, abs=0.02)
    assert [j.flags for i, j in enumerate(snapshot.joints) if i != 4] == [0] * 6
    assert all(j.measured_age == 0.0 for i, j in enumerate(snapshot.joints) if i != 4)


def test_a_value_after_a_spell_without_one_is_measured_again_and_no_jump(monitor,
                                                                         thresholds):
    """After 2 s of NaN the first value is 2 s of motion away from the last: judged over
    the device time since the joint's last value, no jump; the cause stays flagged for
    the hold, "not measured" ends at once."""
    last = run(monitor, 0.5)
    t = _one_joint_nan(2, 2.0, monitor, last)
    t += 1 / RATE
    usable = monitor.update(t, 500, int(t * 1e6), pose(t), OK)
    assert all(usable)
    flags = flags_of(monitor, t, "elbow_pivot")
    assert not flags & (health.FLAG_NOT_MEASURED | health.FLAG_JUMP)
    assert flags & health.FLAG_NOT_FINITE          # held flag_hold_s after the last NaN
    after = run(monitor, thresholds.flag_hold_s + 0.1, start=t + 1 / RATE,
                sequence_start=501)
    assert flags_of(monitor, after, "elbow_pivot") == 0


def test_frames_with_every_joint_nan_let_the_link_go_stale(monitor):
    last = run(monitor, 0.5)
    t = last
    for i in range(10):
        t = last + (i + 1) / RATE
        usable = monitor.update(t, 50 + i, int(t * 1e6), [float("nan")] * 7, OK)
        assert not any(usable)
    assert monitor.link_state(t) == health.LINK_STALE


def test_a_sensor_fault_bit_makes_only_that_joint_not_measured(monitor):
    last = run(monitor, 0.5)
    t = last + 1 / RATE
    usable = monitor.update(t, 50, int(t * 1e6), pose(t), (0, 0, 0, 0, 0, 1, 0))
    assert usable == (True, True, True, True, True, False, True)
    flags = flags_of(monitor, t, "wrist_rotate")
    assert flags & health.FLAG_SENSOR_FAULT and flags & health.FLAG_NOT_MEASURED


def test_sequence_gaps_count_dropped_frames_across_the_wrap(monitor):
    for sequence in (65533, 65534, 2, 3, 7):
        monitor.update(0.0, sequence, 0, pose(0.0), OK)
    assert monitor.dropped == 3 + 3


def test_an_interface_that_starts_again_is_a_restart_not_64000_lost_frames(monitor):
    """The emulator started again (or the arm's electronics rebooted): sequence and
    device time begin anew. The fault gallery once showed "64304 dropped" for that."""
    for k in range(1230, 1240):
        monitor.update(k / RATE, k, int(k / RATE * 1e6), pose(k / RATE), OK)
    for k in range(0, 5):
        monitor.update(13.0 + k / RATE, k, int(k / RATE * 1e6), pose(k / RATE), OK)
    assert (monitor.dropped, monitor.restarts) == (0, 1)
    monitor.update(13.1, 7, int(7 / RATE * 1e6), pose(0.07), OK)
    assert monitor.dropped == 2


def test_the_link_is_stale_after_three_periods_not_before(thresholds):
    """At 20 frames/s (a slow line) three periods, 150 ms, are above the floor."""
    slow = health.HealthMonitor(joints.load(), thresholds, sensors())
    period = 1 / 20.0
    assert 3 * period > thresholds.stale_min_s
    for i in range(40):
        slow.update(i * period, i, int(i * period * 1e6), pose(i * period), OK)
    last = 39 * period
    assert slow.period() == pytest.approx(period)
    assert slow.link_state(last + 2.9 * period) == health.LINK_OK
    assert slow.link_state(last + 3.1 * period) == health.LINK_STALE
    assert flags_of(slow, last + 3.1 * period, "jaw") & health.FLAG_STALE


def test_at_100_frames_s_the_floor_decides(monitor, thresholds):
    last = run(monitor, 1.0)
    assert monitor.link_state(last + 0.9 * thresholds.stale_min_s) == health.LINK_OK
    assert monitor.link_state(last + 1.1 * thresholds.stale_min_s) == health.LINK_STALE


def test_a_fast_link_is_not_stale_within_the_jitter_floor(thresholds):
    fast = health.HealthMonitor(joints.load(), thresholds, sensors())
    for i in range(200):
        fast.update(i / 500.0, i, i * 2000, pose(i / 500.0), OK)
    last = 199 / 500.0
    assert fast.link_state(last + 0.9 * thresholds.stale_min_s) == health.LINK_OK
    assert fast.link_state(last + 1.1 * thresholds.stale_min_s) == health.LINK_STALE


def test_no_data_then_ok_then_no_port(monitor):
    assert monitor.link_state(0.0) == health.LINK_NO_DATA
    now = run(monitor, 0.2)
    assert monitor.link_state(now) == health.LINK_OK
    monitor.port_open = False
    assert monitor.link_state(now) == health.LINK_NO_PORT
    assert all(flags & health.FLAG_STALE for flags in monitor.joint_flags(now))


def test_flags_have_readable_names():
    assert health.describe_flags(0) == "ok"
    assert health.describe_flags(health.FLAG_FROZEN | health.FLAG_STALE) == "frozen, stale"


def test_the_cheap_state_follows_the_snapshot_through_a_fault_and_staleness(monitor):
    """The serial node publishes a status message when state() changes; it must change
    exactly when the snapshot's link state or flags do."""
    def beyond_elbow_limit(t, q):
        if t >= 0.5:
            q[2] = math.radians(125.0)
    now = run(monitor, 1.0, edit=beyond_elbow_limit)
    for t in (now, now + 0.02, now + 0.5):
        snapshot = monitor.snapshot(t)
        assert monitor.state(t) == (snapshot.link_state,
                                    tuple(j.flags for j in snapshot.joints))
    assert monitor.state(now)[1][2] & health.FLAG_OUT_OF_LIMITS
    assert monitor.state(now) != monitor.state(now + 0.5)   # stale by then


def test_the_snapshot_is_typed_records_one_per_joint_in_frame_order(monitor):
    """What raptor_serial_node reads by attribute: before any frame NaN says "none yet";
    after frames, the link's counts and every joint's values as measured."""
    before = monitor.snapshot(0.0)
    assert isinstance(before, health.LinkSnapshot)
    assert before.link_state == health.LINK_NO_DATA and before.frames == 0
    assert math.isnan(before.last_frame_age)
    assert [joint.name for joint in before.joints] == list(JOINTS)
    assert all(isinstance(joint, health.JointSnapshot) for joint in before.joints)
    assert all(math.isnan(joint.position) and math.isnan(joint.measured_age)
               for joint in before.joints)
    now = run(monitor, 0.5)
    after = monitor.snapshot(now + 0.01)
    assert (after.link_state, after.frames, after.dropped, after.restarts) == (
        health.LINK_OK, 50, 0, 0)
    assert after.last_frame_age == pytest.approx(0.01)
    assert after.stale_after == monitor.stale_after()
    assert [joint.position for joint in after.joints] == pose(now)
    assert all(joint.flags == 0 and joint.events == 0 for joint in after.joints)
    assert all(math.isnan(joint.tracking_error) for joint in after.joints)   # no command


def test_one_nan_frame_between_good_ones_stays_flagged_for_the_hold(monitor, thresholds):
    """Before issue 13 a NaN frame followed by a good one in the same read was gone
    before the node looked: the flag described the last frame only."""
    last = run(monitor, 0.5)
    q = pose(last)
    q[4] = float("nan")
    t = last + 1 / RATE
    monitor.update(t, 50, int(t * 1e6), q, OK)
    monitor.update(t, 51, int((t + 0.01) * 1e6), pose(t + 0.01), OK)   # same read
    assert flags_of(monitor, t, "wrist_yaw") & health.FLAG_NOT_FINITE
    assert flags_of(monitor, t + 0.9 * thresholds.flag_hold_s, "wrist_yaw") & \
        health.FLAG_NOT_FINITE
    assert not flags_of(monitor, t + 1.1 * thresholds.flag_hold_s, "wrist_yaw") & \
        health.FLAG_NOT_FINITE


def test_a_50_ms_sensor_fault_bit_stays_flagged_for_the_hold(monitor, thresholds):
    def fault_for_50_ms(t, q):
        pass
    now = run(monitor, 0.5)
    status = (0, 0, 0, 0, 1, 0, 0)
    for i in range(5):
        t = now + (i + 1) / RATE
        monitor.update(t, 60 + i, int(t * 1e6), pose(t), status)
    end = run(monitor, 0.2, start=t + 1 / RATE, sequence_start=65)
    assert flags_of(monitor, end, "wrist_yaw") & health.FLAG_SENSOR_FAULT
    assert not flags_of(monitor, t + thresholds.flag_hold_s + 0.01, "wrist_yaw") & \
        health.FLAG_SENSOR_FAULT


def test_a_jump_that_stays_is_flagged_until_acknowledged(monitor, thresholds):
    def offset(t, q):
        if t >= 0.5:
            q[3] += math.radians(20.0)
    now = run(monitor, 0.5 + thresholds.flag_hold_s + 1.0, edit=offset)
    flags = flags_of(monitor, now, "wrist_pitch")
    assert flags & health.FLAG_OFFSET and not flags & health.FLAG_JUMP   # the event is old
    assert monitor.acknowledge() == ["wrist_pitch"]
    assert not flags_of(monitor, now, "wrist_pitch") & health.FLAG_OFFSET


def test_a_one_frame_spike_is_a_jump_but_no_offset(monitor, thresholds):
    def spike(t, q):
        if abs(t - 0.5) < 0.001:
            q[0] += 0.3
    now = run(monitor, 1.0, edit=spike)
    flags = flags_of(monitor, now, "shoulder_azimuth")
    assert flags & health.FLAG_JUMP and not flags & health.FLAG_OFFSET


def test_sensor_noise_at_500_frames_s_is_no_jump(thresholds):
    """12-bit readings with +-1 LSB of noise: steps of up to 3 LSB between two frames 2 ms
    apart reach 1.7 times the velocity limit, which the old rule (2.0, no allowance for
    noise) left little room; the allowance for the sensor makes them plausible."""
    registry = joints.load()
    models = sensors()
    noisy = health.HealthMonitor(registry, thresholds, models)
    lsb = [models[name].lsb for name in registry]
    for i in range(2000):
        t = i / 500.0
        sign = 1 if i % 2 else -1                  # worst case: +1 LSB, -1 LSB, ...
        q = [0.1 + sign * 1.5 * step for step in lsb]
        noisy.update(t, i, int(t * 1e6), q, OK)
    assert not any(f & health.FLAG_JUMP for f in noisy.joint_flags(t))


def test_bursts_of_frames_are_not_a_stale_link(thresholds):
    """Frames handed over 4 at a time (an FTDI adapter's 16 ms latency timer, or a
    serial-to-Ethernet converter): the old rule (gaps between frames, 30 ms floor) called
    this stale thousands of times a minute at 100 frames/s."""
    bursty = health.HealthMonitor(joints.load(), thresholds, sensors())
    stale = 0
    for i in range(2000):
        device = i / RATE
        arrival = (i // 4 + 1) * 4 / RATE            # delivered with the 4th frame
        bursty.update(arrival, i, int(device * 1e6), pose(device), OK)
        if i % 4 == 3:
            for k in range(8):                       # the node looks every 5 ms
                stale += bursty.link_state(arrival + k * 0.005) == health.LINK_STALE
    assert stale == 0
    assert bursty.period() == pytest.approx(1 / RATE)
    assert bursty.link_state(arrival + 0.2) == health.LINK_STALE


def test_diagnostics_get_the_worst_since_their_last_look(monitor):
    now = run(monitor, 0.5)
    monitor.take_worst_link(now)
    assert monitor.link_state(now + 0.2) == health.LINK_STALE         # a short silence
    later = run(monitor, 0.2, start=now + 0.21, sequence_start=50)
    assert monitor.link_state(later) == health.LINK_OK
    assert monitor.take_worst_link(later) == health.LINK_STALE
    assert monitor.take_worst_link(later) == health.LINK_OK


def test_flags_raised_are_counted_per_joint(monitor):
    def two_spikes(t, q):
        if abs(t - 0.2) < 0.001 or abs(t - 2.5) < 0.001:
            q[0] += 0.3
    now = 0.0
    for chunk in range(30):
        now = run(monitor, 0.1, start=chunk * 0.1, edit=two_spikes, sequence_start=chunk * 10)
        monitor.joint_flags(now)
    assert monitor.snapshot(now).joints[0].events == 2
    assert monitor.snapshot(now).joints[1].events == 0


@pytest.mark.parametrize("key, value, message", [
    ("stale_periods", float("nan"), "stale_periods must be finite, not nan"),
    ("stale_min_s", -0.1, "stale_min_s must be at least 0, not -0.1 (s)"),
    ("nominal_rate_hz", 0, "nominal_rate_hz must be positive, not 0 (Hz)"),
    ("jump_factor", "2", "jump_factor must be a number, not '2'"),
])
def test_bad_thresholds_are_named(key, value, message):
    document = data_files.load_yaml("health.yaml")
    document["health"][key] = value
    with pytest.raises(health.ConfigError) as error:
        health.thresholds_from_yaml(document)
    assert str(error.value) == "config/raptor/health.yaml: health." + message


def test_a_missing_threshold_is_named():
    document = data_files.load_yaml("health.yaml")
    del document["health"]["flag_hold_s"]
    with pytest.raises(health.ConfigError, match="health.flag_hold_s is missing$"):
        health.thresholds_from_yaml(document, where="my_health.yaml")


def test_bad_sensor_entries_are_named():
    registry = joints.load()
    document = data_files.load_yaml("sensors.yaml")
    document["sensors"]["elbow_pivot"]["at_rest"] = "sleeps"
    with pytest.raises(health.ConfigError, match="sensors.elbow_pivot.at_rest must be one of "
                                                 "dithers, holds, not 'sleeps'"):
        health.sensors_from_yaml(document, registry)
    document = data_files.load_yaml("sensors.yaml")
    del document["sensors"]["jaw"]
    with pytest.raises(health.ConfigError, match="sensors.jaw is missing"):
        health.sensors_from_yaml(document, registry)


def test_a_continuous_wrist_rotate_at_400_deg_is_not_out_of_limits(thresholds):
    def beyond_a_turn(t, q):
        q[5] = math.radians(400.0)
    monitor = health.HealthMonitor(continuous_registry(), thresholds, sensors())
    now = run(monitor, 0.5, edit=beyond_a_turn)
    assert flags_of(monitor, now, "wrist_rotate") == 0
    assert monitor.snapshot(now).joints[5].position == math.radians(400.0)
    # the same reading in slaved mode (the package's file) is out of its -170..170 deg
    slaved = health.HealthMonitor(joints.load(), thresholds, sensors())
    assert flags_of(slaved, run(slaved, 0.5, edit=beyond_a_turn), "wrist_rotate") \
        & health.FLAG_OUT_OF_LIMITS


def test_a_continuous_reading_that_wraps_at_pi_is_no_jump(thresholds):
    """Turning at 1 rad/s through +-180 deg: a reading that wraps steps by -2 pi + 0.01 rad
    between two frames, which is 0.01 rad of motion."""
    def turning(t, q):
        q[5] = math.remainder(math.pi - 0.25 + 1.0 * t, 2.0 * math.pi)
    monitor = health.HealthMonitor(continuous_registry(), thresholds, sensors())
    now = run(monitor, 0.5, edit=turning)
    assert flags_of(monitor, now, "wrist_rotate") == 0
    # a real jump is still one

    def jumped(t, q):
        turning(t, q)
        if t >= 0.7:
            q[5] = math.remainder(q[5] + 1.0, 2.0 * math.pi)
    monitor = health.HealthMonitor(continuous_registry(), thresholds, sensors())
    now = run(monitor, 1.0, edit=jumped)
    assert flags_of(monitor, now, "wrist_rotate") & health.FLAG_JUMP
