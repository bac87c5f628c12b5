"""Command-line programs that need no ROS master (raptor_fk, raptor_emulator,
raptor_replay): argument parsing and main(). May import the pure layers, never rospy."""
