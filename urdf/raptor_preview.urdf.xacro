<?xml version="1.0"?>
<!-- The preview arm (docs/reach.md, "The preview"): the Raptor alone, base_link its root,
     in the preview palette (cyan and blues, never the arm's orange and grey), for the
     parameter robot_description_preview (launch/preview.launch). Its tf comes from
     raptor_preview_state_publisher under the prefix preview/, so that no frame of it is
     one of the measured arm's. No vehicle: it is drawn with the measured arm, whose
     robot_description has it. Same data files as urdf/raptor.urdf.xacro, so the two arms
     have the same geometry and limits. -->
<robot name="raptor_preview" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- Folder and orientation of the visual meshes: as urdf/raptor.urdf.xacro's. -->
  <xacro:arg name="mesh_dir" default="package://raptor_viz/meshes/visual"/>
  <xacro:arg name="mesh_rpy" default=""/>
  <!-- Geometry, limits and collision data (absolute paths); empty or config:
       config/raptor/'s (mesh_rpy: empty or cad, as in urdf/raptor.urdf.xacro). -->
  <xacro:arg name="kinematics_file" default=""/>
  <xacro:arg name="limits_file" default=""/>
  <xacro:arg name="collision_file" default=""/>
  <xacro:property name="config_dir" value="../config/raptor"/>
  <xacro:macro name="raptor_data_file" params="arg name">
    <xacro:property name="raptor_file" scope="parent" value="${arg if arg not in ('', 'config') else config_dir + '/' + name}"/>
  </xacro:macro>

  <xacro:include filename="raptor_macro.xacro"/>

  <xacro:raptor_data_file arg="$(arg kinematics_file)" name="kinematics.yaml"/>
  <xacro:property name="kinematics_yaml" value="${raptor_file}" lazy_eval="false"/>
  <xacro:raptor_data_file arg="$(arg limits_file)" name="joint_limits.yaml"/>
  <xacro:property name="limits_yaml" value="${raptor_file}" lazy_eval="false"/>
  <xacro:raptor_data_file arg="$(arg collision_file)" name="collision.yaml"/>
  <xacro:property name="collision_yaml" value="${raptor_file}" lazy_eval="false"/>

  <xacro:raptor_arm parent="" mesh_dir="$(arg mesh_dir)"
                    mesh_rpy="${'' if '$(arg mesh_rpy)' == 'cad' else '$(arg mesh_rpy)'}"
                    kinematics_file="${kinematics_yaml}" limits_file="${limits_yaml}"
                    collision_file="${collision_yaml}" palette="preview">
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </xacro:raptor_arm>
</robot>
