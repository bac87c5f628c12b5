"""The camera panel: the newest picture, the arm drawn over it, and how old the picture is.

Qt (python_qt_binding). A row of controls over the picture: "Picture only / Overlay /
Model only", the overlay's opacity, and the picture's age from its header.stamp (like the
joint table's ages), "STALE" and red when older than config/camera/stream.yaml's
stale_after_s, the threshold raptor_camera reports stale at. What is drawn is made by
console/image.py (pure: compose, arm_drawing) from a camera_bridge.CameraView; a
ros_bridge.CameraFrame (no stamp, no drawing) is shown as a picture only, aged from its
arrival. A frame that could not be decoded shows its error in place of the picture.
"""
from python_qt_binding.QtCore import Qt
from python_qt_binding.QtGui import QImage, QPixmap
from python_qt_binding.QtWidgets import (
    QButtonGroup, QHBoxLayout, QLabel, QRadioButton, QSizePolicy, QSlider, QVBoxLayout, QWidget)

from raptor_viz.camera import stream
from raptor_viz.console import image as image_data
from raptor_viz.console.link_banner import ElidedLabel
from raptor_viz.console.palette import BACKGROUND, DIM_TEXT, TEXT
from raptor_viz.link import severity

#: The overlay's opacity when the console starts: the picture stays readable under it.
DEFAULT_OPACITY = 0.6


class CameraPanel(QWidget):
    """The newest camera picture with the arm over it; a one-line note while there is none."""

    PLACEHOLDER_HEIGHT = 26

    def __init__(self, topic, parent=None, stale_after=None, mode="overlay",
                 opacity=DEFAULT_OPACITY):
        super(CameraPanel, self).__init__(parent)
        self.topic = topic
        self.stale_after = (stream.settings().stale_after_s if stale_after is None
                            else float(stale_after))
        self.mode = mode
        self.opacity = float(opacity)
        self.image = None       # the QImage shown (composed), None while a placeholder
        self.frame = None
        self.error = None
        self.note = ""          # why there is no overlay ('' when there is one)
        self.age_label_text, self.stale = "", False
        self.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Ignored)
        self.setMinimumSize(1, 1)
        self.setStyleSheet("background: %s; color: %s;" % (BACKGROUND, DIM_TEXT))

        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(2)
        self.controls = QWidget()
        row = QHBoxLayout(self.controls)
        row.setContentsMargins(4, 0, 4, 0)
        self.buttons = QButtonGroup(self)
        self.mode_buttons = {}
        for key, label in image_data.MODES:
            button = QRadioButton(label)
            button.setChecked(key == mode)
            button.toggled.connect(lambda on, key=key: on and self.set_mode(key))
            self.buttons.addButton(button)
            self.mode_buttons[key] = button
            row.addWidget(button)
        row.addWidget(QLabel("opacity"))
        self.slider = QSlider(Qt.Horizontal)
        self.slider.setRange(0, 100)
        self.slider.setValue(int(round(100 * self.opacity)))
        self.slider.setMaximumWidth(120)
        self.slider.setMinimumWidth(40)
        self.slider.valueChanged.connect(lambda value: self.set_opacity(value / 100.0))
        row.addWidget(self.slider)
        # The age and the overlay's note take what the controls leave, cut to it (whole
        # in the tooltip): no note pushes the controls into each other.
        self.age_label = ElidedLabel("")
        self.age_label.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Fixed)
        self.age_label.setAlignment(Qt.AlignRight | Qt.AlignVCenter)
        row.addWidget(self.age_label, 1)
        layout.addWidget(self.controls)
        self.picture = QLabel()
        self.picture.setAlignment(Qt.AlignCenter)
        self.picture.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Ignored)
        self.picture.setMinimumSize(1, 1)
        layout.addWidget(self.picture, 1)
        self._placeholder("no camera image on %s" % topic if topic else "no camera topic")

    # -- state ------------------------------------------------------------------------

    def _placeholder(self, text):
        self.image = None
        self.controls.hide()
        self.picture.setPixmap(QPixmap())
        self.picture.setText(text)
        self.setFixedHeight(self.PLACEHOLDER_HEIGHT)

    def has_image(self):
        return self.image is not None

    def set_mode(self, mode):
        if mode not in image_data.MODE_KEYS:
            raise ValueError("mode must be one of %s, not %r"
                             % (", ".join(image_data.MODE_KEYS), mode))
        self.mode = mode
        if not self.mode_buttons[mode].isChecked():
            self.mode_buttons[mode].setChecked(True)
        self._compose()

    def set_opacity(self, opacity):
        if not 0.0 <= float(opacity) <= 1.0:
            raise ValueError("opacity must be 0..1, not %r" % (opacity,))
        self.opacity = float(opacity)
        if self.slider.value() != int(round(100 * self.opacity)):
            self.slider.setValue(int(round(100 * self.opacity)))
        self._compose()

    def set_frame(self, frame, now=None):
        """Shows a new frame (and, with now, the picture's age; call it with the same
        frame on every tick so that the age keeps counting). Returns True when the
        panel went from placeholder to picture."""
        went_live = self._take(frame)
        if frame is not None and now is not None:
            self.show_age(frame, now)
        return went_live

    def _take(self, frame):
        if frame is None or frame is self.frame:
            return False
        self.frame = frame
        if frame.pixels is None:
            self.error = frame.error
            self._placeholder("camera %s: %s" % (self.topic, frame.error))
            return False
        self.error = None
        was_placeholder = self.image is None
        self._compose()
        if was_placeholder:
            self.controls.show()
            self.picture.setText("")
            self.setMinimumHeight(120)
            self.setMaximumHeight(16777215)
        return was_placeholder

    def show_age(self, frame, now):
        stamp = getattr(frame, "stamp", None)
        if stamp is None:          # a ros_bridge.CameraFrame: no stamp, its arrival
            text, stale = image_data.age_text(image_data.picture_age(frame.received, now),
                                              self.stale_after)
            text = text.replace("picture", "received", 1) if not stale else text
        else:
            text, stale = image_data.age_text(image_data.picture_age(stamp, now),
                                              self.stale_after)
        note = self.note
        self.age_label_text, self.stale = text, stale
        colour = severity.TEXT_HEX[severity.ERROR] if stale else TEXT
        self.age_label.setText(text + ("  |  " + note if note else ""))
        self.age_label.setStyleSheet("color: %s;%s" % (colour, " font-weight: bold;"
                                                       if stale else ""))

    def _compose(self):
        frame = self.frame
        if frame is None or frame.pixels is None:
            return
        drawing = getattr(frame, "drawing", None)
        self.note = getattr(frame, "overlay_note", "") or (
            "" if drawing is not None else "no overlay: picture only")
        try:
            pixels = image_data.compose(frame.pixels, drawing, self.mode, self.opacity)
        except ValueError as problem:   # a drawing for another size: the picture alone
            self.note = str(problem)
            pixels = image_data.as_rgb(frame.pixels)
        height, width = pixels.shape[:2]
        self.image = QImage(pixels.tobytes(), width, height, 3 * width,
                            QImage.Format_RGB888).copy()
        self._rescale()

    def _rescale(self):
        if self.image is not None:
            self.picture.setPixmap(QPixmap.fromImage(self.image).scaled(
                self.picture.size(), Qt.KeepAspectRatio, Qt.SmoothTransformation))

    def resizeEvent(self, event):
        super(CameraPanel, self).resizeEvent(event)
        self._rescale()
