"""The ROS nodes: one module per node, holding the node class and main(). A node class
takes its settings and its ROS connections as constructor arguments; main() reads the
parameters and makes the connections, so that pytest can drive the class without a
master. Nodes import the pure layers and rospy, never each other."""
