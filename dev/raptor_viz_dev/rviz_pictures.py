"""Pictures of rviz taken by the render tests: reading a screenshot, finding rviz's 3D
view in it, and where a point of base_link lands in it with a stored Orbit view.

Development tool (not installed): used by test/rostest/check_clearance_render and
check_fault_gallery.
"""
import math

import numpy as np
import yaml
from python_qt_binding.QtGui import QImage

from raptor_viz_dev import image_checks


def load_png(path):
    image = QImage(path).convertToFormat(QImage.Format_RGB888)
    pointer = image.constBits()
    pointer.setsize(image.byteCount())
    rows = np.frombuffer(pointer, np.uint8).reshape(image.height(), image.bytesPerLine())
    return rows[:, :image.width() * 3].reshape(image.height(), image.width(), 3).copy()


class OrbitView(object):
    """rviz's Orbit view of an .rviz file's "Current" view, as a pinhole camera: the eye
    at distance from the focal point at yaw and pitch, looking at it, z up (rviz's
    OrbitViewController), Field of View the vertical angle (Ogre's FOVy)."""

    def __init__(self, config_path):
        with open(config_path) as stream:
            view = yaml.safe_load(stream)["Visualization Manager"]["Views"]["Current"]
        if view["Class"] != "rviz/Orbit" or view["Target Frame"] != "base_link":
            raise ValueError("%s: the Current view is %s in %s, not rviz/Orbit in base_link"
                             % (config_path, view["Class"], view["Target Frame"]))
        focal = view["Focal Point"]
        self.focal = np.array([focal["X"], focal["Y"], focal["Z"]], float)
        yaw, pitch, distance = view["Yaw"], view["Pitch"], view["Distance"]
        self.eye = self.focal + distance * np.array(
            [math.cos(yaw) * math.cos(pitch), math.sin(yaw) * math.cos(pitch), math.sin(pitch)])
        self.forward = (self.focal - self.eye) / np.linalg.norm(self.focal - self.eye)
        right = np.cross(self.forward, [0.0, 0.0, 1.0])
        self.right = right / np.linalg.norm(right)
        self.up = np.cross(self.right, self.forward)
        self.fov_y = view["Field of View"]

    def pixel(self, point, box):
        """(row, column) in the screenshot of a point in base_link; box: the 3D view's
        (top, left, bottom, right) in the screenshot."""
        top, left, bottom, right = box
        offset = np.asarray(point, float) - self.eye
        depth = offset.dot(self.forward)
        focal_px = (bottom - top) / 2.0 / math.tan(self.fov_y / 2.0)
        column = (left + right) / 2.0 + focal_px * offset.dot(self.right) / depth
        row = (top + bottom) / 2.0 - focal_px * offset.dot(self.up) / depth
        return row, column


def view_area(image):
    """The 3D view: the box of the background colour."""
    background = image_checks.mask_of(image, image_checks.dominant_color(image))
    return image_checks.bounding_box(background)


#: rviz's Grid display (rviz/raptor.rviz: 160, 160, 164), as llvmpipe blends its lines.
GRID_COLOUR = (160, 160, 164)
GRID_TOLERANCE = 70


def _view_masks(image):
    """(background, grid) masks of the 3D view of a screenshot."""
    top, left, bottom, right = view_area(image)
    view = image[top:bottom, left:right]
    background = image_checks.mask_of(view, image_checks.dominant_color(view), 40)
    grid = image_checks.mask_of(view, GRID_COLOUR, GRID_TOLERANCE) & ~background
    return background, grid


def arm_pixels(image):
    background, grid = _view_masks(image)
    return ~background & ~grid


#: rviz drawing its 3D view, before any arm is there: its grid (a few thousand pixels).
MIN_GRID_PIXELS = 1000


def draws_grid(image):
    """Whether rviz draws its 3D view in this screenshot, with or without an arm: enough
    of the grid's pixels (a screen without rviz yet is one colour: none)."""
    return int(_view_masks(image)[1].sum()) > MIN_GRID_PIXELS
