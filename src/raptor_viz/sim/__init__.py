"""Stand-ins for the arm: the thesis's test motions, the serial emulator, the pacing of a
recorded stream. Pure: may import raptor_viz.model and raptor_viz.link, never rospy or Qt."""
