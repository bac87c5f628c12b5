"""How the measured arm's normal colour and the warning colours look to people with normal
vision and with the two common red-green colour-vision deficiencies, and how far apart
they are.

About 8 % of men have a red-green deficiency (Birch 2012, "Worldwide prevalence of
red-green color deficiency", JOSA A 29(3)); an operator in the control van may be one
of them. The 3D view tells a warning by colour alone (a flagged link is drawn red or
amber, src/raptor_viz/link/severity.py), so the warning colours must stay far from the
arm's normal colours for them too:

  - simulate(): the deficiency as Machado, Oliveira & Fernandes (2009, "A physiologically
    based model for simulation of color vision deficiency", IEEE TVCG 15(6)), severity
    1.0 (dichromacy: protanopia, deuteranopia), their matrices applied to linear RGB
    (sRGB decoded per IEC 61966-2-1), as the paper specifies;
  - delta_e_2000(): CIEDE2000 colour difference (CIE 142-2001; the formulas as in
    Sharma, Wu & Dalal 2005, whose test pairs test/dev/test_colour_vision.py checks), in
    CIELAB under D65;
  - contrast_ratio(): WCAG 2's luminance contrast, (L1 + 0.05) / (L2 + 0.05) of relative
    luminance: colour differences that are only hue vanish for a dichromat, lightness
    differences stay, so both are asked for.

The target (TARGET_DELTA_E00, TARGET_LUMINANCE_RATIO; why those numbers: docs/health.md,
"Colours and colour vision") holds between each normal arm material and each warning,
as the 3D view draws it (the marker over the link at its alpha), for every vision type.

  python3 -m raptor_viz_dev.colour_vision            the table for the configured colours
  python3 -m raptor_viz_dev.colour_vision PNG...     also each picture as the deficiencies
                                                      see it (PNG beside it, -deuteranopia
                                                      ...) and the arm/warning contrast
                                                      measured on its pixels
"""
import argparse
import os
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

import numpy as np

#: Machado, Oliveira & Fernandes (2009), severity 1.0 (their Table 1's last rows, the
#: matrices they publish with the paper): linear RGB in, linear RGB out.
MACHADO_2009 = {
    "protanopia": np.array([[0.152286, 1.052583, -0.204868],
                            [0.114503, 0.786281, 0.099216],
                            [-0.003882, -0.048116, 1.051998]]),
    "deuteranopia": np.array([[0.367322, 0.860646, -0.227968],
                              [0.280085, 0.672501, 0.047413],
                              [-0.011820, 0.042940, 0.968881]]),
}
VISIONS = ("normal", "deuteranopia", "protanopia")

#: The target between every normal arm colour and every warning colour, for every vision
#: type. ΔE00 20: a difference seen at a glance between two large areas, not side by
#: side only (1 is a just noticeable difference; ~5 is where an observer calls colours
#: "different" rather than "close"; 20 leaves room for rviz's shading, which spreads a
#: material's drawn colour over tens of ΔE00). Luminance 1.5:1: the step a dichromat
#: still has when hue is gone, and it survives an achromatic or washed-out screen; WCAG
#: asks 3:1 for graphics against their background, but a warning and the link it is
#: drawn on are one object against the view's dark background (the arm itself is at
#: 3:1 or more against it), so half of that, in luminance, sets them apart.
TARGET_DELTA_E00 = 20.0
TARGET_LUMINANCE_RATIO = 1.5

# sRGB's D65 white in XYZ (IEC 61966-2-1), and its linear-RGB-to-XYZ matrix.
WHITE_D65 = np.array([0.95047, 1.00000, 1.08883])
RGB_TO_XYZ = np.array([[0.4124564, 0.3575761, 0.1804375],
                       [0.2126729, 0.7151522, 0.0721750],
                       [0.0193339, 0.1191920, 0.9503041]])


def srgb_to_linear(rgb):
    """sRGB values 0..1 (any shape, last axis or not) to linear light (IEC 61966-2-1)."""
    c = np.asarray(rgb, dtype=float)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def linear_to_srgb(linear):
    c = np.clip(np.asarray(linear, dtype=float), 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)


def simulate(rgb, vision):
    """sRGB 0..1 (..., 3) as a person with `vision` sees it, as sRGB 0..1. "normal" is
    the colour itself. Out-of-gamut results are clipped, as a screen would."""
    rgb = np.asarray(rgb, dtype=float)
    if vision == "normal":
        return rgb.copy()
    matrix = MACHADO_2009[vision]
    return linear_to_srgb(srgb_to_linear(rgb) @ matrix.T)


def simulate_image(image, vision):
    """An H x W x 3 uint8 picture as `vision` sees it (uint8)."""
    out = simulate(np.asarray(image, dtype=float) / 255.0, vision)
    return np.round(out * 255.0).astype(np.uint8)


def relative_luminance(rgb):
    """WCAG 2's relative luminance of sRGB 0..1 (its linearisation threshold, 0.03928,
    differs from IEC's 0.04045 only below 1/255; the IEC one is used throughout)."""
    return srgb_to_linear(rgb) @ RGB_TO_XYZ[1]


def contrast_ratio(rgb1, rgb2):
    """WCAG 2's contrast ratio, >= 1: (lighter + 0.05) / (darker + 0.05)."""
    y1, y2 = relative_luminance(rgb1), relative_luminance(rgb2)
    return (np.maximum(y1, y2) + 0.05) / (np.minimum(y1, y2) + 0.05)


def srgb_to_lab(rgb):
    """CIELAB (L*, a*, b*) of sRGB 0..1, D65 white."""
    xyz = srgb_to_linear(rgb) @ RGB_TO_XYZ.T / WHITE_D65
    epsilon, kappa = 216.0 / 24389.0, 24389.0 / 27.0
    f = np.where(xyz > epsilon, np.cbrt(xyz), (kappa * xyz + 16.0) / 116.0)
    return np.stack([116.0 * f[..., 1] - 16.0, 500.0 * (f[..., 0] - f[..., 1]),
                     200.0 * (f[..., 1] - f[..., 2])], axis=-1)


def delta_e_76(lab1, lab2):
    """CIE 1976 ΔE*ab: the Euclidean distance in CIELAB."""
    return np.linalg.norm(np.asarray(lab1, float) - np.asarray(lab2, float), axis=-1)


def delta_e_2000(lab1, lab2):
    """CIEDE2000 ΔE00 between CIELAB colours (..., 3), kL = kC = kH = 1."""
    L1, a1, b1 = np.moveaxis(np.asarray(lab1, dtype=float), -1, 0)
    L2, a2, b2 = np.moveaxis(np.asarray(lab2, dtype=float), -1, 0)
    C_bar = (np.hypot(a1, b1) + np.hypot(a2, b2)) / 2.0
    G = 0.5 * (1.0 - np.sqrt(C_bar ** 7 / (C_bar ** 7 + 25.0 ** 7)))
    a1p, a2p = (1.0 + G) * a1, (1.0 + G) * a2
    C1p, C2p = np.hypot(a1p, b1), np.hypot(a2p, b2)
    h1p = np.degrees(np.arctan2(b1, a1p)) % 360.0
    h2p = np.degrees(np.arctan2(b2, a2p)) % 360.0
    dLp = L2 - L1
    dCp = C2p - C1p
    both = C1p * C2p != 0
    dh = h2p - h1p
    dh = np.where(dh > 180.0, dh - 360.0, np.where(dh < -180.0, dh + 360.0, dh))
    dhp = np.where(both, dh, 0.0)
    dHp = 2.0 * np.sqrt(C1p * C2p) * np.sin(np.radians(dhp / 2.0))
    Lp_bar = (L1 + L2) / 2.0
    Cp_bar = (C1p + C2p) / 2.0
    h_sum = h1p + h2p
    hp_bar = np.where(~both, h_sum,
                      np.where(np.abs(h1p - h2p) <= 180.0, h_sum / 2.0,
                               np.where(h_sum < 360.0, (h_sum + 360.0) / 2.0,
                                        (h_sum - 360.0) / 2.0)))
    T = (1.0 - 0.17 * np.cos(np.radians(hp_bar - 30.0))
         + 0.24 * np.cos(np.radians(2.0 * hp_bar))
         + 0.32 * np.cos(np.radians(3.0 * hp_bar + 6.0))
         - 0.20 * np.cos(np.radians(4.0 * hp_bar - 63.0)))
    d_theta = 30.0 * np.exp(-(((hp_bar - 275.0) / 25.0) ** 2))
    R_C = 2.0 * np.sqrt(Cp_bar ** 7 / (Cp_bar ** 7 + 25.0 ** 7))
    S_L = 1.0 + 0.015 * (Lp_bar - 50.0) ** 2 / np.sqrt(20.0 + (Lp_bar - 50.0) ** 2)
    S_C = 1.0 + 0.045 * Cp_bar
    S_H = 1.0 + 0.015 * Cp_bar * T
    R_T = -np.sin(np.radians(2.0 * d_theta)) * R_C
    return np.sqrt((dLp / S_L) ** 2 + (dCp / S_C) ** 2 + (dHp / S_H) ** 2
                   + R_T * (dCp / S_C) * (dHp / S_H))


def blend(top, bottom, alpha):
    """`top` drawn at `alpha` over `bottom` (sRGB 0..1), as rviz blends a translucent
    marker: in the framebuffer's sRGB values, not in linear light."""
    return alpha * np.asarray(top, float) + (1.0 - alpha) * np.asarray(bottom, float)


def contrast(normal, warning, vision):
    """(ΔE00, luminance ratio) between two sRGB 0..1 colours as `vision` sees them."""
    a, b = simulate(normal, vision), simulate(warning, vision)
    return float(delta_e_2000(srgb_to_lab(a), srgb_to_lab(b))), float(contrast_ratio(a, b))


def contrast_table(normals, warnings):
    """{(vision, normal name, warning name): (ΔE00, ratio)}; normals and warnings:
    {name: sRGB 0..1}. A warning is compared as drawn over each normal colour: give its
    colour as drawn (blend())."""
    table = {}
    for vision in VISIONS:
        for n_name, n_rgb in normals.items():
            for w_name, w_rgb in warnings.items():
                drawn = w_rgb(n_rgb) if callable(w_rgb) else w_rgb
                table[(vision, n_name, w_name)] = contrast(n_rgb, drawn, vision)
    return table


def failures(table, min_delta_e=TARGET_DELTA_E00, min_ratio=TARGET_LUMINANCE_RATIO):
    """The rows of contrast_table() below the target, as readable lines."""
    return ["%s: %s vs %s: dE00 %.1f (target %.0f), luminance %.2f:1 (target %.1f:1)"
            % (vision, normal, warning, d, min_delta_e, r, min_ratio)
            for (vision, normal, warning), (d, r) in sorted(table.items())
            if d < min_delta_e or r < min_ratio]


# --- The project's configured colours --------------------------------------------------

def package_dir():
    return os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def urdf_materials(arm_colour="neutral", xacro_file=None):
    """{material name: sRGB 0..1} of the measured arm's URDF (xacro run as roslaunch
    does) with arm_colour:=..., without the vehicle's and camera's."""
    xacro_file = xacro_file or os.path.join(package_dir(), "urdf", "raptor.urdf.xacro")
    xml = subprocess.run(["xacro", xacro_file, "arm_colour:=%s" % arm_colour], check=True,
                         stdout=subprocess.PIPE, universal_newlines=True).stdout
    return materials_of(xml)


def materials_of(xml):
    root = ElementTree.fromstring(xml)
    used = {m.get("name") for m in root.iter("material") if m.find("color") is None}
    return {m.get("name"): tuple(float(v) for v in m.find("color").get("rgba").split()[:3])
            for m in root.findall("material")
            if m.find("color") is not None and m.get("name") in used
            and m.get("name").startswith("raptor_") and m.get("name") != "raptor_vehicle"}


def warning_colours(rgb=None, alpha=None):
    """{"ERROR red": f, "WARN amber": f}: f(link colour) -> the warning as the 3D view
    draws it over that link: severity.RGB at the health markers' alpha
    (raptor_viz.display.health_markers RED, AMBER)."""
    from raptor_viz.link import severity
    rgb = severity.RGB if rgb is None else rgb
    if alpha is None:
        from raptor_viz.display import health_markers
        alpha = {severity.ERROR: health_markers.RED[3], severity.WARN: health_markers.AMBER[3]}
    names = {severity.ERROR: "ERROR red", severity.WARN: "WARN amber"}
    return {names[level]: (lambda link, c=rgb[level], a=alpha[level]: blend(c, link, a))
            for level in (severity.ERROR, severity.WARN)}


# --- Rendered pictures ------------------------------------------------------------------

def saturation(image):
    rgb = np.asarray(image, dtype=float)
    top, bottom = rgb.max(axis=-1), rgb.min(axis=-1)
    return np.where(top > 0, (top - bottom) / np.maximum(top, 1e-9), 0.0)


def hue(image):
    """Hue in degrees 0..360 of uint8 or 0..1 RGB."""
    rgb = np.asarray(image, dtype=float)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return np.degrees(np.arctan2(np.sqrt(3.0) * (g - b), 2.0 * r - g - b)) % 360.0


def picture_masks(image, warning_rgb, background, hue_tolerance_deg=25.0):
    """(arm, warning) masks of a rendered 3D view (uint8): warning pixels are saturated
    (> 0.45) and within hue_tolerance_deg of the warning colour's hue; arm pixels are
    nearly grey (saturation < 0.08: the neutral palette, lit by rviz's white light) and
    not the background (within 40 per channel of `background`). rviz's grid, (160, 160,
    164) at Alpha 0.5 over the blue-grey background, is bluer than that (saturation
    ~0.13) and so neither."""
    rgb = np.asarray(image, dtype=float)
    sat = saturation(rgb)
    target_hue = float(hue(np.array(warning_rgb, float)))
    off = np.abs((hue(rgb) - target_hue + 180.0) % 360.0 - 180.0)
    warning = (sat > 0.45) & (off <= hue_tolerance_deg) & (rgb.max(axis=-1) > 60)
    not_background = np.any(np.abs(rgb - np.array(background, float)) > 40, axis=-1)
    arm = (sat < 0.08) & not_background & ~warning
    return arm, warning


def picture_contrast(image, warning_rgb, background):
    """{vision: (ΔE00, ratio, arm pixels, warning pixels)} between the median arm pixel
    and the median warning pixel of a rendered picture, each as `vision` sees it; the
    pixels are chosen on the picture as drawn (normal vision). None when either is
    missing."""
    arm, warning = picture_masks(image, warning_rgb, background)
    if not arm.any() or not warning.any():
        return None
    result = {}
    for vision in VISIONS:
        seen = simulate(np.asarray(image, float) / 255.0, vision)
        a, w = np.median(seen[arm], axis=0), np.median(seen[warning], axis=0)
        result[vision] = (float(delta_e_2000(srgb_to_lab(a), srgb_to_lab(w))),
                          float(contrast_ratio(a, w)), int(arm.sum()), int(warning.sum()))
    return result


def print_table(table, out=sys.stdout):
    out.write("%-13s %-14s %-11s %7s %9s\n" % ("vision", "arm material", "warning",
                                              "dE00", "lum ratio"))
    for (vision, normal, warning), (d, r) in sorted(
            table.items(), key=lambda item: (VISIONS.index(item[0][0]), item[0][1:])):
        out.write("%-13s %-14s %-11s %7.1f %8.2f:1\n" % (vision, normal, warning, d, r))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("pictures", nargs="*", help="rendered PNGs (e.g. build/screenshots/"
                        "rviz_elbow_beyond_limit.png) to simulate and measure")
    parser.add_argument("--arm-colour", default="neutral", choices=("neutral", "real"))
    args = parser.parse_args(argv)
    table = contrast_table(urdf_materials(args.arm_colour), warning_colours())
    print_table(table)
    bad = failures(table)
    print("target: dE00 >= %.0f and luminance >= %.1f:1 for every row: %s"
          % (TARGET_DELTA_E00, TARGET_LUMINANCE_RATIO, "met" if not bad else "NOT met"))
    for line in bad:
        print("  " + line)
    if args.pictures:
        from python_qt_binding.QtGui import QImage
        from raptor_viz.link import severity
        from raptor_viz_dev import image_checks
        for path in args.pictures:
            image = load_png(QImage, path)
            background = image_checks.dominant_color(image)
            for vision in VISIONS[1:]:
                out = "%s-%s.png" % (os.path.splitext(path)[0], vision)
                save_png(QImage, simulate_image(image, vision), out)
            for level, name in ((severity.ERROR, "ERROR red"), (severity.WARN, "WARN amber")):
                measured = picture_contrast(image, severity.RGB[level], background)
                if measured is None:
                    continue
                for vision, (d, r, n_arm, n_warn) in measured.items():
                    print("%s: %s: %s: dE00 %.1f, luminance %.2f:1 (%d arm, %d warning px)"
                          % (os.path.basename(path), vision, name, d, r, n_arm, n_warn))
    return 1 if bad else 0


def load_png(QImage, path):
    image = QImage(path).convertToFormat(QImage.Format_RGB888)
    if image.isNull():
        raise SystemExit("%s: not a picture" % path)
    pointer = image.constBits()
    pointer.setsize(image.byteCount())
    rows = np.frombuffer(pointer, np.uint8).reshape(image.height(), image.bytesPerLine())
    return rows[:, :image.width() * 3].reshape(image.height(), image.width(), 3).copy()


def save_png(QImage, array, path):
    array = np.ascontiguousarray(array)
    height, width = array.shape[:2]
    QImage(array.data, width, height, 3 * width, QImage.Format_RGB888).save(path)


if __name__ == "__main__":
    sys.exit(main())
