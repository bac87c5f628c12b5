"""raptor_console: the operator's window (rviz, joint plots, joint table, link, camera).

Pure, no Qt and no rospy: history (the joints' sample buffers, numpy), table_model
(what the table and the banner say), preview_model (what the table says of the preview
arm) and image (sensor_msgs/Image data -> numpy).
rospy: ros_bridge (the subscribers) and app (main(): options, QApplication, shutdown).
Qt, one widget each: link_banner (LinkBanner), rviz_panel (RvizPanel), plots (TimeAxis,
JointPlot, PlotPanel; pyqtgraph), joint_table (JointTable), preview_panel
(PreviewVerdict), camera_panel (CameraPanel);
with palette (colours and style), meters (PaintCounter, RateMeter), self_report (the
JSON of what the console shows) and window (ConsoleWindow, which arranges them).
scripts/raptor_console starts it.
"""
