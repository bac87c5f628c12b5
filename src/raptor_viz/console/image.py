"""sensor_msgs/Image data -> an RGB or grey numpy array, without cv_bridge (no Qt here);
and the camera panel's picture: the arm drawn over it (below).

Supported encodings: rgb8, bgr8, mono8, and rgba8/bgra8 (alpha dropped). Rows may be
padded (step > width * channels). Anything else raises UnsupportedEncoding, which the
console shows as text in the camera panel.
"""
import collections

import numpy as np

CHANNELS = {"rgb8": 3, "bgr8": 3, "mono8": 1, "rgba8": 4, "bgra8": 4}


class UnsupportedEncoding(ValueError):
    pass


def to_array(encoding, width, height, step, data):
    """(height, width, 3) uint8 RGB, or (height, width) uint8 grey for mono8; C-contiguous."""
    channels = CHANNELS.get(encoding)
    if channels is None:
        raise UnsupportedEncoding("unsupported image encoding %r" % encoding)
    width, height, step = int(width), int(height), int(step)
    if width <= 0 or height <= 0:
        raise ValueError("empty image")
    row_bytes = width * channels
    if step < row_bytes:
        step = row_bytes
    buffer = np.frombuffer(bytes(data) if not isinstance(data, (bytes, bytearray)) else data,
                           dtype=np.uint8)
    if buffer.size < step * (height - 1) + row_bytes:
        raise ValueError("image data too short: %d bytes for %dx%d %s"
                         % (buffer.size, width, height, encoding))
    if buffer.size < step * height:   # the last row's padding may be missing
        buffer = np.concatenate([buffer, np.zeros(step * height - buffer.size, np.uint8)])
    rows = buffer[:step * height].reshape(height, step)[:, :row_bytes]
    if channels == 1:
        return np.ascontiguousarray(rows)
    pixels = rows.reshape(height, width, channels)
    if encoding in ("bgr8", "bgra8"):
        pixels = pixels[:, :, 2::-1]
    else:
        pixels = pixels[:, :, :3]
    return np.ascontiguousarray(pixels)


# -- the arm over the picture (camera panel) ----------------------------------------------
# Pure as the rest of this file: numpy and OpenCV draw, camera/projection.py projects.
# Both are imported where they are used: the Noetic check (tools/noetic-check) imports
# this file for to_array() in a venv without OpenCV.
# The arm's points come in camera_optical_frame (the bridge asks tf for each link there,
# at the picture's stamp), so whatever places the camera (the URDF's mount, a vehicle)
# places the drawing, exactly as rviz's Camera display does.

#: The panel's switch: (key, label), in the order shown.
MODES = (("picture", "Picture only"), ("overlay", "Overlay"), ("model", "Model only"))
MODE_KEYS = tuple(key for key, _ in MODES)
#: The drawn arm's colour (RGB): the console's curve blue (palette.CURVE, #63b3ed), the
#: colour of "the measured arm" everywhere in the console; tool0's mark in white.
ARM_RGB = (0x63, 0xb3, 0xed)
TIP_RGB = (0xff, 0xff, 0xff)
#: Model only: the picture's place in the console's background colour (palette.BACKGROUND).
BACKGROUND_RGB = (0x16, 0x1b, 0x21)

ArmLinks = collections.namedtuple("ArmLinks", "chain jaws tool gripper")
ArmLinks.__doc__ = """What the panel draws of a URDF: chain, the links from the root to
tool0 (their origins joined by segments); jaws, the links that hang from tool0's parent
(the gripper) besides tool0, drawn as fingers parallel to gripper -> tool0."""

ArmDrawing = collections.namedtuple("ArmDrawing", "segments tip width height")
ArmDrawing.__doc__ = """segments: [((u, v), (u, v))] px, the ones with both ends in front
of the lens; tip: tool0's pixel or None (behind the lens); width, height: the picture's
size these pixels belong to (the camera model's)."""


def pixels_of(message):
    """(pixels, None) of a sensor_msgs/Image-like message (to_array), or (None, the
    reason) when its encoding or size cannot be shown."""
    try:
        return to_array(message.encoding, message.width, message.height, message.step,
                        message.data), None
    except ValueError as problem:
        return None, str(problem)


def arm_links(model, tool="tool0"):
    """ArmLinks of a model.urdf_model.UrdfModel."""
    chain_joints = model.chain(tool)
    chain = [model.root] + [joint.child for joint in chain_joints]
    gripper = chain_joints[-1].parent
    jaws = [link for link in model.links
            if link not in chain and gripper in [j.parent for j in model.chain(link)]]
    return ArmLinks(chain, jaws, tool, gripper)


def arm_drawing(links, origins, camera):
    """ArmDrawing of the arm whose link origins (name -> (x, y, z) in camera_optical_frame,
    m) are given, through a camera/projection CameraModel. Links missing from origins
    (no tf yet) are left out with their segments."""
    from raptor_viz.camera import projection   # imports cv2: see above

    names = [n for n in links.chain if n in origins]
    points = {n: np.asarray(origins[n], dtype=float) for n in names}
    pairs = list(zip(names, names[1:]))
    if links.tool in points and links.gripper in points:
        along = points[links.tool] - points[links.gripper]
        for jaw in links.jaws:
            if jaw in origins:
                start = np.asarray(origins[jaw], dtype=float)
                points[jaw], points[jaw + "/tip"] = start, start + along
                pairs.append((jaw, jaw + "/tip"))
    if not points:
        return ArmDrawing([], None, camera.width, camera.height)
    order = list(points)
    seen = projection.project(np.array([points[n] for n in order]), np.eye(4), camera)
    pixel = {n: (tuple(seen.pixels[i]) if seen.in_front[i] else None)
             for i, n in enumerate(order)}
    segments = [(pixel[a], pixel[b]) for a, b in pairs
                if pixel[a] is not None and pixel[b] is not None]
    return ArmDrawing(segments, pixel.get(links.tool), camera.width, camera.height)


def as_rgb(pixels):
    """An RGB copy of an RGB or grey picture."""
    if pixels.ndim == 2:
        return np.repeat(pixels[:, :, None], 3, axis=2)
    return pixels.copy()


def _thickness(width):
    """Lines 2 px wide, wider on large pictures (1 px per 320 px of width)."""
    return max(2, int(round(width / 320.0)))


def _draw(canvas, drawing):
    import cv2
    thickness = _thickness(canvas.shape[1])
    # Sub-pixel ends (shift 4: 1/16 px), so that the lines land where projected.
    scale = 16.0

    def fixed(point):
        return (int(round(point[0] * scale)), int(round(point[1] * scale)))

    for a, b in drawing.segments:
        cv2.line(canvas, fixed(a), fixed(b), ARM_RGB, thickness, cv2.LINE_AA, 4)
    if drawing.tip is not None:
        cv2.circle(canvas, fixed(drawing.tip), int(3 * thickness * scale), TIP_RGB,
                   max(1, thickness // 2), cv2.LINE_AA, 4)
    return canvas


def compose(pixels, drawing, mode, opacity):
    """What the panel shows (RGB uint8, the picture's size): mode "picture": the picture;
    "overlay": the arm drawn over it, blended at opacity (0..1); "model": the arm alone,
    opaque, on the background. drawing None (no camera_info, no tf): the picture, in
    every mode but "model", where it is the empty background. ValueError for a drawing
    made for another size than the picture's (a calibration is for one resolution)."""
    if mode not in MODE_KEYS:
        raise ValueError("mode must be one of %s, not %r" % (", ".join(MODE_KEYS), mode))
    if not 0.0 <= opacity <= 1.0:
        raise ValueError("opacity must be 0..1, not %r" % (opacity,))
    height, width = pixels.shape[:2]
    if drawing is not None and (drawing.width, drawing.height) != (width, height):
        raise ValueError("camera_info is for %dx%d pixels, the picture is %dx%d"
                         % (drawing.width, drawing.height, width, height))
    if mode == "picture":
        return as_rgb(pixels)
    if mode == "model":
        canvas = np.empty((height, width, 3), np.uint8)
        canvas[:] = BACKGROUND_RGB
        return canvas if drawing is None else _draw(canvas, drawing)
    picture = as_rgb(pixels)
    if drawing is None:
        return picture
    import cv2
    box = _extent(drawing, width, height)
    if box is None:
        return picture
    # Blended only where the arm is: a full HD picture costs 16 ms blended whole.
    left, top, right, bottom = box
    region = picture[top:bottom, left:right]
    drawn = _draw(picture.copy(), drawing)[top:bottom, left:right]
    picture[top:bottom, left:right] = cv2.addWeighted(drawn, float(opacity), region,
                                                      1.0 - float(opacity), 0.0)
    return picture


def _extent(drawing, width, height):
    """(left, top, right, bottom) px of what _draw touches, clipped; None if nothing."""
    points = [p for segment in drawing.segments for p in segment]
    if drawing.tip is not None:
        points.append(drawing.tip)
    if not points:
        return None
    margin = 4 * _thickness(width) + 2      # the tip's circle and the lines' width
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    left, top = max(int(min(xs)) - margin, 0), max(int(min(ys)) - margin, 0)
    right, bottom = min(int(max(xs)) + margin + 1, width), min(int(max(ys)) + margin + 1, height)
    if left >= right or top >= bottom:
        return None
    return left, top, right, bottom


def picture_age(stamp, now):
    """Seconds since the picture's header.stamp (never negative: a camera's clock a
    little ahead of ours is no age), or None without a stamp (0: not stamped)."""
    if stamp is None or stamp <= 0:
        return None
    return max(now - stamp, 0.0)


def age_text(age, stale_after):
    """(text, stale): "picture 0.08 s old", or "STALE picture 3.4 s old" when older than
    stale_after (config/camera/stream.yaml's stale_after_s, raptor_camera's own)."""
    if age is None:
        return "picture not stamped: age unknown", True
    shown = "%.2f s" % age if age < 10.0 else "%.0f s" % age
    if age > stale_after:
        return "STALE picture %s old" % shown, True
    return "picture %s old" % shown, False
