"""The camera panel: the newest camera image, scaled to fit, or a one-line note.

Qt (python_qt_binding). It shows a ros_bridge.CameraFrame's pixels (decoded by image,
no Qt there); a frame that could not be decoded shows its error in place of the picture.
"""
from python_qt_binding.QtCore import Qt
from python_qt_binding.QtGui import QImage, QPixmap
from python_qt_binding.QtWidgets import QLabel, QSizePolicy

from raptor_viz.console.palette import BACKGROUND, DIM_TEXT


class CameraPanel(QLabel):
    """The newest camera image, scaled to fit; a one-line note while there is none."""

    PLACEHOLDER_HEIGHT = 26

    def __init__(self, topic, parent=None):
        super(CameraPanel, self).__init__(parent)
        self.topic = topic
        self.setAlignment(Qt.AlignCenter)
        self.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Ignored)
        self.setMinimumSize(1, 1)
        self.setStyleSheet("background: %s; color: %s;" % (BACKGROUND, DIM_TEXT))
        self.image = None
        self.frame = None
        self.error = None
        self._placeholder("no camera image on %s" % topic if topic else "no camera topic")

    def _placeholder(self, text):
        self.image = None
        self.setPixmap(QPixmap())
        self.setText(text)
        self.setFixedHeight(self.PLACEHOLDER_HEIGHT)

    def has_image(self):
        return self.image is not None

    def set_frame(self, frame):
        """Returns True when the panel went from placeholder to image."""
        if frame is None or frame is self.frame:
            return False
        self.frame = frame
        if frame.pixels is None:
            self.error = frame.error
            self._placeholder("camera %s: %s" % (self.topic, frame.error))
            return False
        self.error = None
        pixels = frame.pixels
        height, width = pixels.shape[:2]
        if pixels.ndim == 2:
            image = QImage(pixels.tobytes(), width, height, width, QImage.Format_Grayscale8)
        else:
            image = QImage(pixels.tobytes(), width, height, 3 * width, QImage.Format_RGB888)
        was_placeholder = self.image is None
        self.image = image.copy()
        if was_placeholder:
            self.setText("")
            self.setMinimumHeight(120)
            self.setMaximumHeight(16777215)
        self._rescale()
        return was_placeholder

    def _rescale(self):
        if self.image is not None:
            self.setPixmap(QPixmap.fromImage(self.image).scaled(
                self.size(), Qt.KeepAspectRatio, Qt.SmoothTransformation))

    def resizeEvent(self, event):
        super(CameraPanel, self).resizeEvent(event)
        self._rescale()
