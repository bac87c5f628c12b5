"""Pixel checks for the offscreen rendering tests (numpy arrays H x W x 3, uint8)."""
import numpy as np


def mask_of(image, rgb, tolerance=12):
    """Pixels within `tolerance` (per channel) of the colour rgb."""
    return np.all(np.abs(image.astype(int) - np.array(rgb)) <= tolerance, axis=-1)


def dominant_color(image):
    """The most frequent colour: the 3D view's background. Each pixel packed into one
    number first: np.unique of rows took 1.2 s for a 1280x800 picture, and the render
    checks ask for every picture they take; packed, the order (and so a tie's winner)
    is the rows' own."""
    flat = image.reshape(-1, 3).astype(np.uint32)
    packed = (flat[:, 0] << 16) | (flat[:, 1] << 8) | flat[:, 2]
    values, counts = np.unique(packed, return_counts=True)
    value = int(values[counts.argmax()])
    return (value >> 16) & 255, (value >> 8) & 255, value & 255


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
