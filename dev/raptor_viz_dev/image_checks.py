"""Pixel checks for the offscreen rendering tests (numpy arrays H x W x 3, uint8)."""
import numpy as np


def mask_of(image, rgb, tolerance=12):
    """Pixels within `tolerance` (per channel) of the colour rgb."""
    return np.all(np.abs(image.astype(int) - np.array(rgb)) <= tolerance, axis=-1)


def dominant_color(image):
    """The most frequent colour: the 3D view's background."""
    flat = image.reshape(-1, 3)
    colors, counts = np.unique(flat, axis=0, return_counts=True)
    return tuple(int(v) for v in colors[counts.argmax()])


def bounding_box(mask):
    """(top, left, bottom, right) of the True pixels, bottom/right exclusive; None if none."""
    rows, cols = np.any(mask, axis=1), np.any(mask, axis=0)
    if not rows.any():
        return None
    top, bottom = np.argmax(rows), len(rows) - np.argmax(rows[::-1])
    left, right = np.argmax(cols), len(cols) - np.argmax(cols[::-1])
    return int(top), int(left), int(bottom), int(right)


def centroid(mask):
    """(row, column) mean of the True pixels."""
    rows, cols = np.nonzero(mask)
    return float(rows.mean()), float(cols.mean())


def reddish(image, min_red=120, max_ratio=0.3):
    """Pixels that read as the warning red: red, with green and blue under max_ratio of
    it. The arm's orange (green about half its red) is not red."""
    r, g, b = (image[..., i].astype(float) for i in range(3))
    return (r >= min_red) & (g <= max_ratio * r) & (b <= max_ratio * r)
