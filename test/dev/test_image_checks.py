"""The pixel checks used by the rendering tests, on pictures whose answer is known."""
import numpy as np

from raptor_viz_dev import image_checks

BACKGROUND = (38, 52, 64)


def picture():
    image = np.zeros((100, 200, 3), np.uint8) + np.array(BACKGROUND, np.uint8)
    image[20:40, 150:170] = (230, 120, 30)      # an orange part
    image[60:70, 10:30] = (240, 30, 30)         # a red warning
    return image


def test_background_is_the_dominant_colour():
    assert image_checks.dominant_color(picture()) == BACKGROUND


def test_foreground_box_and_centroid():
    foreground = ~image_checks.mask_of(picture(), BACKGROUND)
    assert image_checks.bounding_box(foreground) == (20, 10, 70, 170)
    orange = image_checks.mask_of(picture(), (230, 120, 30))
    assert image_checks.centroid(orange) == (29.5, 159.5)


def test_only_warning_red_reads_as_red():
    red = image_checks.reddish(picture())
    assert red.sum() == 200 and red[60:70, 10:30].all()


def test_an_empty_mask_has_no_box():
    assert image_checks.bounding_box(np.zeros((5, 5), bool)) is None


def test_the_dominant_colour_is_the_rows_most_frequent_one_ties_to_the_first():
    """As np.unique over the rows (the slow way it replaced) says, ties included."""
    rng = np.random.default_rng(5)
    for _ in range(20):
        image = rng.integers(0, 4, size=(30, 40, 3), dtype=np.uint8) * 60
        colors, counts = np.unique(image.reshape(-1, 3), axis=0, return_counts=True)
        assert image_checks.dominant_color(image) == tuple(int(v) for v in
                                                           colors[counts.argmax()])
