<?xml version="1.0"?>
<!-- The Kraft Raptor FFM on its own (base_link is the root) or mounted on an ROV frame.
     No $(find ...): files are found relative to this one, so PyPI's xacro works too. -->
<robot name="raptor" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- Link the arm is mounted on (e.g. an ROV frame); empty or none: base_link is the
       root. -->
  <xacro:arg name="parent" default=""/>
  <!-- base_link's pose in parent: metres and radians (REP-103). -->
  <xacro:arg name="mount_xyz" default="0 0 0"/>
  <xacro:arg name="mount_rpy" default="0 0 0"/>
  <!-- Folder of the visual meshes; the manufacturer's STL files may be used instead. -->
  <xacro:arg name="mesh_dir" default="package://raptor_viz/meshes/visual"/>
  <!-- The meshes' orientation in their links, "roll pitch yaw" (rad); empty or cad: the CAD
       frame's (kinematics.yaml cad_frame.to_urdf, a +90 deg roll), right for the
       generated meshes. The thesis turned its manufacturer meshes by "0 0 -1.5707963267948966"
       (Code 5.1); docs/kinematics.md says how to tell which yours need. -->
  <xacro:arg name="mesh_rpy" default=""/>
  <!-- Geometry, limits and collision data (absolute paths); empty or config:
       config/raptor/'s. -->
  <xacro:arg name="kinematics_file" default=""/>
  <xacro:arg name="limits_file" default=""/>
  <xacro:arg name="collision_file" default=""/>
  <!-- The vehicle around the arm, drawn and used by the clearance check: a name in
       config/vehicle/ (generic_workclass), a vehicle file's path, or empty or none for none. -->
  <xacro:arg name="vehicle" default=""/>
  <!-- The camera's place (urdf/camera.xacro: camera_link, camera_optical_frame): a name
       in config/camera/ (pilot_camera), a mount file's path, or empty or none for no
       camera. -->
  <xacro:arg name="camera_mount" default=""/>
  <!-- The measured arm's colours: neutral (greys: the normal arm carries no colour, so
       that a warning's red or amber is the only colour on it; docs/health.md, "Colours
       and colour vision") or real (the Raptor's own steel and orange). -->
  <xacro:arg name="arm_colour" default="neutral"/>
  <xacro:unless value="${'$(arg arm_colour)' in ('neutral', 'real')}">${xacro.fatal("arm_colour must be neutral or real, not '$(arg arm_colour)'")}</xacro:unless>
  <!-- The words none, config and cad mean what empty means: they are the launch files'
       defaults, as roslaunch's argument list calls an empty default "Required". -->
  <xacro:property name="given_parent" value="${'' if '$(arg parent)' == 'none' else '$(arg parent)'}"/>
  <xacro:property name="given_mesh_rpy" value="${'' if '$(arg mesh_rpy)' == 'cad' else '$(arg mesh_rpy)'}"/>
  <xacro:property name="given_vehicle" value="${'' if '$(arg vehicle)' == 'none' else '$(arg vehicle)'}"/>
  <xacro:property name="given_camera_mount" value="${'' if '$(arg camera_mount)' == 'none' else '$(arg camera_mount)'}"/>
  <!-- Relative file names are resolved against this file's folder by xacro.load_yaml. -->
  <xacro:property name="config_dir" value="../config/raptor"/>
  <xacro:macro name="raptor_data_file" params="arg name">
    <xacro:property name="raptor_file" scope="parent" value="${arg if arg not in ('', 'config') else config_dir + '/' + name}"/>
  </xacro:macro>

  <xacro:include filename="raptor_macro.xacro"/>
  <xacro:include filename="vehicle.xacro"/>
  <xacro:include filename="camera.xacro"/>

  <xacro:if value="${given_parent != ''}">
    <link name="${given_parent}"/>
  </xacro:if>

  <xacro:raptor_data_file arg="$(arg kinematics_file)" name="kinematics.yaml"/>
  <xacro:property name="kinematics_yaml" value="${raptor_file}" lazy_eval="false"/>
  <xacro:raptor_data_file arg="$(arg limits_file)" name="joint_limits.yaml"/>
  <xacro:property name="limits_yaml" value="${raptor_file}" lazy_eval="false"/>
  <xacro:raptor_data_file arg="$(arg collision_file)" name="collision.yaml"/>
  <xacro:property name="collision_yaml" value="${raptor_file}" lazy_eval="false"/>

  <xacro:raptor_arm parent="${given_parent}" mesh_dir="$(arg mesh_dir)" mesh_rpy="${given_mesh_rpy}"
                    kinematics_file="${kinematics_yaml}" limits_file="${limits_yaml}"
                    collision_file="${collision_yaml}" palette="$(arg arm_colour)">
    <origin xyz="$(arg mount_xyz)" rpy="$(arg mount_rpy)"/>
  </xacro:raptor_arm>

  <xacro:if value="${given_vehicle != ''}">
    <xacro:raptor_vehicle file="${given_vehicle if '/' in given_vehicle else '../config/vehicle/' + given_vehicle + '.yaml'}"/>
  </xacro:if>

  <xacro:if value="${given_camera_mount != ''}">
    <xacro:raptor_camera file="${given_camera_mount if '/' in given_camera_mount else '../config/camera/' + given_camera_mount + '.yaml'}"
                         vehicle="${given_vehicle}"
                         links="${raptor_links + ['tool0'] + ([given_parent] if given_parent else [])}"/>
  </xacro:if>
</robot>
