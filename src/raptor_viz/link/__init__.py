"""The serial link from the arm's interface electronics: the frame protocol, the port
reader and writer, the link's settings and calibration, the signal health checks and the
one severity table. Pure: may import raptor_viz.model and pyserial, never rospy or Qt."""
