<?xml version="1.0"?>
<!-- The camera's place (docs/camera.md, "The mount file"): two links from a mount file
     (config/camera/NAME.yaml: camera: {parent, xyz, rpy, source}):
       camera_link           REP-103 body frame of the camera: x forward out of the lens,
                             y left, z up; at xyz, rpy in parent.
       camera_optical_frame  REP-103 optical frame: z forward, x right, y down; the frame
                             of camera/image_raw and camera/camera_info (raptor_camera's
                             ~frame_id), which rviz's Camera display projects with.
     The optical frame's rotation from camera_link is fixed, roll -pi/2, yaw -pi/2
     (src/raptor_viz/camera/mount.py OPTICAL_RPY; test/camera/test_mount.py checks that
     its z is camera_link's x, its x camera_link's -y, its y camera_link's -z).
     Neither link has a visual or a collision element: the clearance check makes no hull
     of them, and the camera housing is part of the vehicle's shapes.

     Usage (raptor.urdf.xacro, when the xacro arg camera_mount names a file):
       <xacro:include filename="camera.xacro"/>
       <xacro:raptor_camera file="../config/camera/pilot_camera.yaml" vehicle="..." links="${[...]}"/>
     file: a path that xacro.load_yaml resolves; vehicle: the vehicle arg ('' for none:
     parent `vehicle` is then base_link, which the vehicle link coincides with); links:
     the links the URDF has, which parent must name. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="raptor_camera" params="file vehicle links">
    <xacro:property name="camera_document" value="${xacro.load_yaml(file)}"/>
    <xacro:raptor_data_label path="${file}"/>
    <xacro:raptor_check_camera_mount file="${raptor_label}" document="${camera_document}"
                                     links="${links + ['vehicle']}"/>
    <xacro:property name="camera_mount" value="${camera_document['camera']}"/>
    <link name="camera_link"/>
    <joint name="camera_mount" type="fixed">
      <parent link="${'base_link' if camera_mount['parent'] == 'vehicle' and vehicle == '' else camera_mount['parent']}"/>
      <child link="camera_link"/>
      <origin xyz="${' '.join(python.repr(float(v)) for v in camera_mount['xyz'])}"
              rpy="${' '.join(python.repr(float(v)) for v in camera_mount['rpy'])}"/>
    </joint>
    <link name="camera_optical_frame"/>
    <joint name="camera_optical" type="fixed">
      <parent link="camera_link"/>
      <child link="camera_optical_frame"/>
      <origin xyz="0 0 0" rpy="${-pi / 2} 0 ${-pi / 2}"/>
    </joint>
  </xacro:macro>
</robot>
