<!--
  Loads the Raptor's URDF (urdf/raptor.urdf.xacro) as robot_description, and nothing
  else: no node, no other parameter. display.launch, replay.launch, the rostests and the
  benchmarks include it, and so can an integrator who mounts the arm on their own vehicle:
    <include file="$(find raptor_viz)/launch/description.launch">
      <arg name="parent" value="rov_frame"/>
      <arg name="mount_xyz" value="0.1 0 -0.2"/>
    </include>
  The parameter goes into the including file's namespace (/robot_description at the top
  level). The defaults give the same URDF as a bare `xacro raptor.urdf.xacro`.
  To combine the arm with other parts in one URDF, write a top-level xacro of your own
  that includes urdf/raptor_macro.xacro and calls xacro:raptor_arm, rather than editing
  raptor.urdf.xacro.
-->
<launch>
  <arg name="parent" default="none"
       doc="Link the arm is mounted on (e.g. the ROV's frame); it is added to the URDF as the root. none: base_link is the root and the mount args are ignored."/>
  <arg name="mount_xyz" default="0 0 0"
       doc="Position of base_link in parent, &quot;x y z&quot; in metres (REP-103: x forward, y left, z up)."/>
  <arg name="mount_rpy" default="0 0 0"
       doc="Orientation of base_link in parent, &quot;roll pitch yaw&quot; in radians (URDF: about parent's fixed x, y, z axes)."/>
  <arg name="mesh_dir" default="package://raptor_viz/meshes/visual"
       doc="Folder of the visual meshes (package:// or file:// URL, no trailing slash); the manufacturer's STL files (CAD frame, millimetres) may be used instead of the generated ones."/>
  <arg name="mesh_rpy" default="cad"
       doc="Orientation of the visual meshes in their links, &quot;roll pitch yaw&quot; in radians. cad: the CAD frame's (a +90 deg roll, kinematics.yaml's cad_frame.to_urdf), right for the generated meshes. The thesis turned the manufacturer's STL files by &quot;0 0 -1.5707963267948966&quot; (Code 5.1); docs/kinematics.md says how to tell which your files need."/>
  <arg name="kinematics_file" default="config"
       doc="Geometry YAML file (absolute path), joint offsets in millimetres; config: config/raptor/kinematics.yaml."/>
  <arg name="limits_file" default="config"
       doc="Joint limits YAML file (absolute path) in joint_limits_interface's schema (has_position_limits, min_position ... in rad, jaw in m); wrist_rotate with has_position_limits: false makes it a continuous joint. config: config/raptor/joint_limits.yaml."/>
  <arg name="vehicle" default="none"
       doc="The vehicle around the arm (drawn, and used by raptor_clearance): a name in config/vehicle/ (generic_workclass: an example to be measured), a vehicle file's absolute path, or none."/>
  <arg name="camera_mount" default="none"
       doc="The camera's place (urdf/camera.xacro: links camera_link and camera_optical_frame): a name in config/camera/ (pilot_camera: an example, the place of rviz's Operator view), a mount file's absolute path, or none for no camera frames (docs/camera.md)."/>
  <arg name="arm_colour" default="neutral"
       doc="The arm's colours (robot_description only): neutral (greys; a warning is then the only colour on the arm, docs/health.md &quot;Colours and colour vision&quot;) or real (the Raptor's own steel and orange)."/>
  <arg name="collision_file" default="config"
       doc="Collision cylinders YAML file (absolute path), millimetres; config: config/raptor/collision.yaml."/>

  <!-- Each value is quoted: roslaunch splits the command like a shell, and mount_xyz and
       mount_rpy hold spaces, the file args may be empty. The words none, config and cad
       (the defaults: roslaunch's argument list calls an empty default "Required") are
       xacro's too, and mean what empty means. -->
  <arg name="model" default="arm"
       doc="Which parameter to load: arm, robot_description (urdf/raptor.urdf.xacro); preview, robot_description_preview (urdf/raptor_preview.urdf.xacro: the arm alone in the preview palette, for launch/preview.launch, docs/reach.md; the mount and vehicle args do not apply)."/>
  <param if="$(eval model == 'preview')" name="robot_description_preview"
         command="xacro '$(find raptor_viz)/urdf/raptor_preview.urdf.xacro'
                  mesh_dir:='$(arg mesh_dir)'
                  mesh_rpy:='$(arg mesh_rpy)'
                  kinematics_file:='$(arg kinematics_file)'
                  limits_file:='$(arg limits_file)'
                  collision_file:='$(arg collision_file)'"/>
  <param if="$(eval model == 'arm')" name="robot_description"
         command="xacro '$(find raptor_viz)/urdf/raptor.urdf.xacro'
                  parent:='$(arg parent)'
                  mount_xyz:='$(arg mount_xyz)'
                  mount_rpy:='$(arg mount_rpy)'
                  mesh_dir:='$(arg mesh_dir)'
                  mesh_rpy:='$(arg mesh_rpy)'
                  kinematics_file:='$(arg kinematics_file)'
                  limits_file:='$(arg limits_file)'
                  collision_file:='$(arg collision_file)'
                  vehicle:='$(arg vehicle)'
                  camera_mount:='$(arg camera_mount)'
                  arm_colour:='$(arg arm_colour)'"/>
</launch>
