"""raptor_viz_dev/offscreen.py: an Xvfb of the test's own, and its pictures taken by one
long-lived grabber (tools/screenshot --serve)."""
import os

import pytest

from raptor_viz_dev import offscreen


def png_size(path):
    with open(path, "rb") as stream:
        head = stream.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", path
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def test_the_screen_s_pictures_come_from_one_grabber_and_a_bad_path_is_said(tmp_path):
    with offscreen.Xvfb(320, 200) as screen:
        first = screen.screenshot(str(tmp_path / "a.png"))
        grabber = screen.grabber
        second = screen.screenshot(str(tmp_path / "b.png"))
        assert screen.grabber is grabber                  # not a new Python a picture
        assert png_size(first) == png_size(second) == (320, 200)
        with pytest.raises(RuntimeError, match="could not write"):
            screen.screenshot(str(tmp_path / "no such folder" / "c.png"))
        assert screen.screenshot(str(tmp_path / "d.png"))  # and it goes on
    assert grabber.poll() is not None                     # stopped with the screen
    assert os.path.getsize(tmp_path / "d.png") > 0
