<?xml version="1.0"?>
<!-- The Kraft Raptor FFM on its own (base_link is the root) or mounted on an ROV frame.
     No $(find ...): files are found relative to this one, so PyPI's xacro works too. -->
<robot name="raptor" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- Link the arm is mounted on (e.g. an ROV frame); empty: base_link is the root. -->
  <xacro:arg name="parent" default=""/>
  <!-- base_link's pose in parent: metres and radians (REP-103). -->
  <xacro:arg name="mount_xyz" default="0 0 0"/>
  <xacro:arg name="mount_rpy" default="0 0 0"/>
  <!-- Folder of the visual meshes; the manufacturer's STL files may be used instead. -->
  <xacro:arg name="mesh_dir" default="package://raptor_viz/meshes/visual"/>
  <!-- The meshes' orientation in their links, "roll pitch yaw" (rad); empty: the CAD
       frame's (kinematics.yaml cad_frame.to_urdf, a +90 deg roll), right for the
       generated meshes. The thesis turned its manufacturer meshes by "0 0 -1.5707963267948966"
       (Code 5.1); docs/kinematics.md says how to tell which yours need. -->
  <xacro:arg name="mesh_rpy" default=""/>
  <!-- Geometry, limits and collision data (absolute paths); empty: config/raptor/'s. -->
  <xacro:arg name="kinematics_file" default=""/>
  <xacro:arg name="limits_file" default=""/>
  <xacro:arg name="collision_file" default=""/>
  <!-- The vehicle around the arm, drawn and used by the clearance check: a name in
       config/vehicle/ (generic_workclass), a vehicle file's path, or empty for none. -->
  <xacro:arg name="vehicle" default=""/>
  <!-- The camera's place (urdf/camera.xacro: camera_link, camera_optical_frame): a name
       in config/camera/ (pilot_camera), a mount file's path, or empty for no camera. -->
  <xacro:arg name="camera_mount" default=""/>
  <!-- The measured arm's colours: neutral (greys: the normal arm carries no colour, so
       that a warning's red or amber is the only colour on it; docs/health.md, "Colours
       and colour vision") or real (the Raptor's own steel and orange). -->
  <xacro:arg name="arm_colour" default="neutral"/>
  <xacro:unless value="${'$(arg arm_colour)' in ('neutral', 'real')}">${xacro.fatal("arm_colour must be neutral or real, not '$(arg arm_colour)'")}</xacro:unless>
  <!-- Relative file names are resolved against this file's folder by xacro.load_yaml. -->
  <xacro:property name="config_dir" value="../config/raptor"/>
  <xacro:macro name="raptor_data_file" params="arg name">
    <xacro:property name="raptor_file" scope="parent" value="${arg if arg else config_dir + '/' + name}"/>
  </xacro:macro>

  <xacro:include filename="raptor_macro.xacro"/>
  <xacro:include filename="vehicle.xacro"/>
  <xacro:include filename="camera.xacro"/>

  <xacro:if value="${'$(arg parent)' != ''}">
    <link name="$(arg parent)"/>
  </xacro:if>

  <xacro:raptor_data_file arg="$(arg kinematics_file)" name="kinematics.yaml"/>
  <xacro:property name="kinematics_yaml" value="${raptor_file}" lazy_eval="false"/>
  <xacro:raptor_data_file arg="$(arg limits_file)" name="joint_limits.yaml"/>
  <xacro:property name="limits_yaml" value="${raptor_file}" lazy_eval="false"/>
  <xacro:raptor_data_file arg="$(arg collision_file)" name="collision.yaml"/>
  <xacro:property name="collision_yaml" value="${raptor_file}" lazy_eval="false"/>

  <xacro:raptor_arm parent="$(arg parent)" mesh_dir="$(arg mesh_dir)" mesh_rpy="$(arg mesh_rpy)"
                    kinematics_file="${kinematics_yaml}" limits_file="${limits_yaml}"
                    collision_file="${collision_yaml}" palette="$(arg arm_colour)">
    <origin xyz="$(arg mount_xyz)" rpy="$(arg mount_rpy)"/>
  </xacro:raptor_arm>

  <xacro:if value="${'$(arg vehicle)' != ''}">
    <xacro:raptor_vehicle file="${'$(arg vehicle)' if '/' in '$(arg vehicle)' else '../config/vehicle/$(arg vehicle).yaml'}"/>
  </xacro:if>

  <xacro:if value="${'$(arg camera_mount)' != ''}">
    <xacro:raptor_camera file="${'$(arg camera_mount)' if '/' in '$(arg camera_mount)' else '../config/camera/$(arg camera_mount).yaml'}"
                         vehicle="$(arg vehicle)"
                         links="${raptor_links + ['tool0'] + (['$(arg parent)'] if '$(arg parent)' else [])}"/>
  </xacro:if>
</robot>
