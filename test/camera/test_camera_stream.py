"""When a camera source is stale and when it is reopened: config/camera/stream.yaml's
numbers, the doubling backoff and the once-per-spell reports."""
import pytest

from raptor_viz.camera import stream
from raptor_viz.model.data_errors import DataFileError


def test_the_shipped_settings_read():
    settings = stream.settings()
    assert settings.read_timeout_s > settings.stale_after_s      # stale is said first
    assert settings.reopen_first_s <= settings.reopen_max_s


def test_reopening_waits_double_each_time_up_to_the_cap_and_starts_again_after_a_frame():
    backoff = stream.Backoff(0.5, 8.0, 2.0)
    assert [backoff.delay() for _ in range(7)] == [0.5, 1.0, 2.0, 4.0, 8.0, 8.0, 8.0]
    backoff.reset()
    assert backoff.delay() == 0.5


def test_a_source_is_stale_after_stale_after_without_a_frame_and_said_once():
    fresh = stream.Freshness(1.0, start=100.0)
    assert not fresh.stale(100.9) and fresh.age(100.9) is None
    assert fresh.stale(101.1) and fresh.newly_stale(101.1)          # none yet: stale too
    assert not fresh.newly_stale(101.5)                            # said once
    assert fresh.frame(102.0) == pytest.approx(2.0)                # back, after 2 s
    assert not fresh.stale(102.5) and fresh.age(102.5) == pytest.approx(0.5)
    assert fresh.frame(102.6) is None                              # was not stale
    assert not fresh.newly_stale(103.5) and fresh.newly_stale(103.7)
    assert fresh.frame(105.6) == pytest.approx(3.0)


def test_network_sources_are_told_from_devices_and_files():
    for url in ("rtsp://10.0.0.5:554/main", "http://cam.local/video.mjpg", "udp://@:5000"):
        assert stream.is_network(url)
    for source in ("/dev/video0", "0", "/data/dive.avi", "file:///data/dive.avi"):
        assert not stream.is_network(source)


@pytest.mark.parametrize("text, message", [
    ("stream: {stale_after_s: 0, read_timeout_s: 2, open_timeout_s: 3, reopen_first_s: 0.5, "
     "reopen_max_s: 8, reopen_factor: 2}", "stream.stale_after_s must be positive, not 0 (s)"),
    ("stream: {stale_after_s: 1, read_timeout_s: 2, open_timeout_s: 3, reopen_first_s: 0.5, "
     "reopen_max_s: 0.25, reopen_factor: 2}",
     "stream.reopen_max_s must be at least reopen_first_s (0.5 s), not 0.25"),
    ("stream: {stale_after_s: 1, read_timeout_s: 2, open_timeout_s: 3, reopen_first_s: 0.5, "
     "reopen_max_s: 8, reopen_factor: 0.5}", "stream.reopen_factor must be at least 1, not 0.5"),
    ("stream: {stale_after_s: 1, read_timeout_s: 2, reopen_first_s: 0.5, "
     "reopen_max_s: 8, reopen_factor: 2}", "stream.open_timeout_s is missing"),
])
def test_a_bad_settings_file_is_one_line(tmp_path, text, message):
    path = tmp_path / "stream.yaml"
    path.write_text(text + "\n")
    with pytest.raises(DataFileError) as error:
        stream.settings(str(path))
    assert str(error.value) == "%s: %s" % (path, message)
