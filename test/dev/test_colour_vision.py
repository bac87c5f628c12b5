"""The colour-vision maths (dev/raptor_viz_dev/colour_vision.py) on values whose answer is
published, and the target on the colours the package is configured with: the measured
arm's neutral greys against the warning colours (severity.RGB as the 3D view draws them),
for normal vision, deuteranopia and protanopia (docs/health.md, "Colours and colour
vision")."""
import os
import subprocess

import numpy as np
import pytest

from raptor_viz_dev import colour_vision as cv

PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Sharma, Wu & Dalal (2005), "The CIEDE2000 color-difference formula: implementation
# notes, supplementary test data, and mathematical observations", Color Res. Appl.
# 30(1), Table 1: pairs 1, 7, 14 (hue angle wrap), 16, 17, 19, 25, 34.
SHARMA_2005 = [
    ((50.0, 2.6772, -79.7751), (50.0, 0.0, -82.7485), 2.0425),
    ((50.0, 0.0, 0.0), (50.0, -1.0, 2.0), 2.3669),
    ((50.0, -0.001, 2.49), (50.0, 0.0009, -2.49), 4.8045),
    ((50.0, 2.5, 0.0), (50.0, 0.0, -2.5), 4.3065),
    ((50.0, 2.5, 0.0), (73.0, 25.0, -18.0), 27.1492),
    ((50.0, 2.5, 0.0), (56.0, -27.0, -3.0), 31.9030),
    ((60.2574, -34.0099, 36.2677), (60.4626, -34.1751, 39.4387), 1.2644),
    ((2.0776, 0.0795, -1.1350), (0.9033, -0.0636, -0.5514), 0.9082),
]


@pytest.mark.parametrize("lab1, lab2, expected", SHARMA_2005)
def test_ciede2000_gives_sharma_s_published_differences_both_ways(lab1, lab2, expected):
    assert cv.delta_e_2000(lab1, lab2) == pytest.approx(expected, abs=1e-4)
    assert cv.delta_e_2000(lab2, lab1) == pytest.approx(expected, abs=1e-4)


def test_ciede2000_takes_arrays_of_pairs():
    first, second, expected = (np.array(column) for column in zip(*SHARMA_2005))
    assert cv.delta_e_2000(first, second) == pytest.approx(expected, abs=1e-4)


def test_srgb_decoding_is_iec_61966_2_1():
    assert cv.srgb_to_linear(0.5) == pytest.approx(0.214041, abs=1e-6)
    assert cv.srgb_to_linear(0.04) == pytest.approx(0.04 / 12.92)
    values = np.linspace(0, 1, 11)
    assert cv.linear_to_srgb(cv.srgb_to_linear(values)) == pytest.approx(values)


def test_cielab_of_srgb_red_and_white():
    # sRGB (1, 0, 0) under D65: L* 53.24, a* 80.09, b* 67.20 (e.g. Lindbloom's calculator)
    assert cv.srgb_to_lab((1.0, 0.0, 0.0)) == pytest.approx((53.2408, 80.0925, 67.2032), abs=1e-3)
    assert cv.srgb_to_lab((1.0, 1.0, 1.0)) == pytest.approx((100.0, 0.0, 0.0), abs=1e-3)
    assert cv.delta_e_76((50, 0, 0), (53, 4, 0)) == pytest.approx(5.0)


def test_wcag_contrast_ratios():
    assert cv.contrast_ratio((1, 1, 1), (0, 0, 0)) == pytest.approx(21.0)
    # #777777 on white: WCAG's well-known 4.48:1, just under AA's 4.5
    assert cv.contrast_ratio((0x77 / 255.0,) * 3, (1, 1, 1)) == pytest.approx(4.48, abs=0.005)
    assert cv.contrast_ratio((0.3, 0.2, 0.1), (0.3, 0.2, 0.1)) == pytest.approx(1.0)


def test_pure_red_as_a_deuteranope_and_a_protanope_see_it():
    # Machado et al. 2009, severity 1.0: linear red (1, 0, 0) becomes the matrices' first
    # column, clipped, then sRGB-encoded: (0.367322, 0.280085, 0) and (0.152286, 0.114503, 0)
    assert cv.simulate((1.0, 0.0, 0.0), "deuteranopia") == pytest.approx(
        (0.64006, 0.56581, 0.0), abs=1e-5)
    assert cv.simulate((1.0, 0.0, 0.0), "protanopia") == pytest.approx(
        (0.42661, 0.37265, 0.0), abs=1e-5)
    # a protanope sees red much darker than a deuteranope does (their L cones are gone)
    assert cv.relative_luminance(cv.simulate((1, 0, 0), "protanopia")) < \
        cv.relative_luminance(cv.simulate((1, 0, 0), "deuteranopia"))


@pytest.mark.parametrize("vision", ["deuteranopia", "protanopia"])
def test_red_and_green_of_equal_lightness_merge_and_greys_stay_grey(vision):
    # the matrices' rows sum to 1: white and every grey are seen unchanged
    for level in (0.0, 0.2, 0.58, 1.0):
        assert cv.simulate((level,) * 3, vision) == pytest.approx((level,) * 3, abs=2e-3)
    # the classic confusion: a red and a green that normal vision tells far apart (ΔE00
    # ~48) look alike; a protanope's pair has the darker green (red looks dark to them)
    red, green = {"deuteranopia": ((0.80, 0.30, 0.20), (0.45, 0.55, 0.20)),
                  "protanopia": ((0.85, 0.25, 0.20), (0.35, 0.42, 0.20))}[vision]
    assert cv.contrast(red, green, "normal")[0] > 40
    assert cv.contrast(red, green, vision)[0] < 3


def test_simulate_image_is_simulate_on_every_pixel():
    image = np.array([[[255, 0, 0], [0, 255, 0]], [[128, 128, 128], [10, 20, 200]]], np.uint8)
    out = cv.simulate_image(image, "deuteranopia")
    assert out.dtype == np.uint8 and out.shape == image.shape
    expected = np.round(cv.simulate(image / 255.0, "deuteranopia") * 255)
    assert np.array_equal(out, expected.astype(np.uint8))
    assert np.array_equal(cv.simulate_image(image, "normal"), image)


def test_a_colour_pair_below_the_target_is_reported():
    table = cv.contrast_table({"grey": (0.5, 0.5, 0.5)},
                              {"close": (0.52, 0.5, 0.5), "far": (0.05, 0.05, 0.05)})
    bad = cv.failures(table)
    assert len(bad) == len(cv.VISIONS)
    assert all("grey vs close" in line for line in bad)


# -- the configured colours --------------------------------------------------------------

def test_the_neutral_arm_carries_no_colour():
    for name, rgb in cv.urdf_materials("neutral").items():
        assert max(rgb) - min(rgb) < 0.02, "%s is not grey: %s" % (name, rgb)


def test_every_warning_stands_out_on_every_neutral_link_for_every_vision_type():
    table = cv.contrast_table(cv.urdf_materials("neutral"), cv.warning_colours())
    assert len(table) == len(cv.VISIONS) * 3 * 2
    assert cv.failures(table) == []


def test_the_target_trips_on_the_real_arm_s_orange():
    """The check can fail: the Raptor's own orange is too close to the warning colours
    for a deuteranope (why neutral is the default)."""
    table = cv.contrast_table(cv.urdf_materials("real"), cv.warning_colours())
    bad = cv.failures(table)
    assert any(line.startswith("deuteranopia: raptor_orange vs") for line in bad), bad


def test_the_target_trips_on_the_old_warning_colours():
    """The red and amber before the neutral arm (1.00 0.65 0.00, 0.95 0.10 0.10) fail
    against its mid greys: their luminance is too close to the greys'."""
    from raptor_viz.link import severity
    old = {severity.WARN: (1.00, 0.65, 0.00), severity.ERROR: (0.95, 0.10, 0.10)}
    table = cv.contrast_table(cv.urdf_materials("neutral"), cv.warning_colours(rgb=old))
    assert cv.failures(table)


def test_the_preview_palette_is_far_from_the_neutral_arm_for_every_vision_type():
    xml = subprocess.run(["xacro", os.path.join(PACKAGE_DIR, "urdf", "raptor_preview.urdf.xacro")],
                         check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout
    preview = cv.materials_of(xml)
    assert len(preview) == 3
    for vision in cv.VISIONS:
        for arm_name, arm in cv.urdf_materials("neutral").items():
            for name, colour in preview.items():
                delta_e, _ = cv.contrast(arm, colour, vision)
                assert delta_e >= cv.TARGET_DELTA_E00 / 2, (vision, arm_name, name, delta_e)


# -- rendered pictures -------------------------------------------------------------------

def test_picture_contrast_finds_the_grey_arm_and_the_red_warning():
    background = (38, 52, 64)
    image = np.zeros((60, 80, 3), np.uint8) + np.array(background, np.uint8)
    image[10:30, 10:40] = (148, 148, 148)      # the neutral arm
    image[35:45, 10:40] = (190, 8, 8)          # a link drawn in the ERROR red
    image[50:52, :] = (99, 106, 114)           # a grid line (Alpha 0.5 over it): neither
    arm, warning = cv.picture_masks(image, (0.8, 0.0, 0.0), background)
    assert arm.sum() == 600 and warning.sum() == 300
    measured = cv.picture_contrast(image, (0.8, 0.0, 0.0), background)
    for vision in cv.VISIONS:
        delta_e, ratio, n_arm, n_warning = measured[vision]
        expected = cv.contrast(np.array((148,) * 3) / 255.0, np.array((190, 8, 8)) / 255.0,
                               vision)
        assert (delta_e, ratio) == pytest.approx(expected, abs=0.3)
        assert (n_arm, n_warning) == (600, 300)
    assert cv.picture_contrast(image, (1.0, 0.85, 0.0), background) is None   # no amber
