<!--
  The preview arm (docs/reach.md, "The preview"), included by display.launch preview:=true:
  click a point with rviz's Publish Point tool, or drag the interactive marker at the
  jaws (raptor_preview), and raptor_preview answers whether the arm can reach it, with a
  second, cyan arm at the solution. That arm is kept apart from the measured one in every
  way: its own parameter (robot_description_preview, urdf/raptor_preview.urdf.xacro, the
  preview palette), its own joint states (raptor/preview/joint_states), its own tf
  publisher (raptor_preview_state_publisher) with every frame prefixed preview/. rviz
  draws it from raptor_preview's markers (raptor/preview/markers: the meshes and colours
  of robot_description_preview in the preview/ frames), only once a target has a
  solution; before the first target nothing of it is drawn. Nothing here publishes on
  raptor or on the measured arm's frames.
-->
<launch>
  <arg name="vehicle" default="none"
       doc="The vehicle around the arm, for the preview's clearance check (as display.launch's): a name in config/vehicle/, a vehicle file's absolute path, or none."/>
  <arg name="mesh_dir" default="package://raptor_viz/meshes/visual"
       doc="Folder of the visual meshes of the preview arm (package:// or file:// URL), as the measured arm's."/>
  <arg name="mesh_rpy" default="cad"
       doc="Orientation of the visual meshes in their links, &quot;roll pitch yaw&quot; (rad); cad: the CAD frame's, as the measured arm's."/>
  <arg name="name_map" default="{}"
       doc="Joint names to rename in /raptor, {old: URDF name}, as display.launch's: raptor_preview's ~name_map."/>

  <arg name="joint_states" default="raptor"
       doc="The measured arm's joint states, the preview's start: display.launch gives raptor/latest for a serial link (the newest of raptor at the display's rate)."/>
  <include file="$(find raptor_viz)/launch/description.launch">
    <arg name="model" value="preview"/>
    <arg name="mesh_dir" value="$(arg mesh_dir)"/>
    <arg name="mesh_rpy" value="$(arg mesh_rpy)"/>
  </include>

  <!-- The preview arm on tf: raptor/preview/joint_states (URDF names) -> preview/<link>,
       hung from base_link by an identity on /tf_static, as the ghost's command/. -->
  <node pkg="raptor_viz" type="raptor_state_publisher" name="raptor_preview_state_publisher"
        respawn="true" respawn_delay="1">
    <remap from="joint_states" to="raptor/preview/joint_states"/>
    <remap from="robot_description" to="robot_description_preview"/>
    <param name="frame_prefix" value="preview/"/>
  </node>

  <rosparam param="raptor_preview/name_map" subst_value="true">$(arg name_map)</rosparam>
  <node pkg="raptor_viz" type="raptor_preview" name="raptor_preview" output="screen"
        respawn="true" respawn_delay="1">
    <remap from="raptor" to="$(arg joint_states)"/>
    <param name="vehicle" value="$(eval '' if vehicle == 'none' else vehicle)"/>
  </node>
</launch>
