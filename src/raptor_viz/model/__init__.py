"""The arm as data and maths: the joint registry, the data files, transforms, the D-H and
URDF models. Pure: imports only numpy, yaml and the standard library (never rospy or Qt)."""
