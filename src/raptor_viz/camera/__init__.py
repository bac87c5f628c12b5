"""The pilot camera and the model together (docs/camera.md): the calibration, the camera's
mount on the vehicle, projecting the arm into the picture, aligning the mount from clicked
views, and the age of a stream's frames. Pure: numpy and OpenCV, never rospy or Qt."""
