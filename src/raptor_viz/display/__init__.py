"""What the 3D view draws, as plain data: health highlights, the tool0 trace, camera
frames as image fields. Pure: may import raptor_viz.model and raptor_viz.link (and
numpy), never rospy or Qt; the nodes turn these into messages."""
