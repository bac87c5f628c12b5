<!--
  Review a recorded dive: plays a bag from display.launch record_bag:=... into the same
  display, on the bag's clock (use_sim_time), so that stamps, stale periods and health
  read as they did live.
    roslaunch raptor_viz replay.launch bag:=/data/dive42_2026-12-13-20-30-00.bag
-->
<launch>
  <arg name="bag"
       doc="The bag to play, as recorded by display.launch record_bag:=..."/>
  <arg name="rate" default="1.0"
       doc="Playback speed factor (1.0: as recorded)."/>
  <arg name="rviz" default="true"
       doc="Start rviz."/>
  <arg name="camera" default="false"
       doc="Show the bag's camera images in rviz (a dive recorded with camera:=true)."/>
  <arg name="rviz_config" default="auto"
       doc="rviz configuration file (an absolute path); auto: the package's rviz/raptor.rviz, or rviz/raptor_camera.rviz (the same with a Camera display) with camera:=true."/>
  <arg name="rviz_file" value="$(eval find('raptor_viz') + ('/rviz/raptor_camera.rviz' if camera else '/rviz/raptor.rviz') if rviz_config == 'auto' else rviz_config)"
       doc="Internal: rviz_config's file."/>
  <arg name="mesh_dir" default="package://raptor_viz/meshes/visual"
       doc="Folder of the visual meshes: a package:// or file:// URL, or an absolute path, as in display.launch."/>
  <arg name="mesh_rpy" default="cad"
       doc="Orientation of the visual meshes in their link frames, &quot;roll pitch yaw&quot; (rad); cad: the CAD frame's (+90 deg roll), right for meshes/visual; the thesis's manufacturer STLs (Code 5.1): &quot;0 0 -1.5707963267948966&quot; (docs/kinematics.md section 8)."/>
  <arg name="mesh_url" value="$(eval 'file://' + str(mesh_dir) if str(mesh_dir).startswith('/') else str(mesh_dir))"
       doc="Internal: mesh_dir as a URL (an absolute path becomes a file:// URL)."/>

  <!-- The arguments are checked before anything starts (as in display.launch). -->
  <!-- generated:launch_check (make docs; edit around, not inside) -->
  <arg name="checked" doc="Internal: the arguments raptor_check_launch checks."
       value="'rate=$(arg rate)' 'rviz=$(arg rviz)' 'camera=$(arg camera)'
              'rviz_config=$(arg rviz_file)' 'mesh_dir=$(arg mesh_url)'
              'mesh_rpy=$(arg mesh_rpy)'"/>
  <param name="raptor_launch_check"
         command="$(find raptor_viz)/scripts/raptor_check_launch replay.launch 'bag=$(arg bag)' $(arg checked)"/>
  <!-- generated:launch_check:end -->

  <param name="use_sim_time" value="true"/>
  <include file="$(find raptor_viz)/launch/description.launch">
    <arg name="mesh_dir" value="$(arg mesh_url)"/>
    <arg name="mesh_rpy" value="$(arg mesh_rpy)"/>
  </include>

  <!-- The bag holds tf as it was published; it is not computed again. -->
  <node pkg="rosbag" type="play" name="rosbag_play" required="true"
        args="--clock --rate $(arg rate) $(arg bag)"/>
  <!-- Their health watchdogs run on the bag's clock: a stretch of the dive without
       health reports (raptor_serial_node died) is drawn as it was live, and a paused
       replay stays as it was. The tracer does not wait for a first report: a bag from
       source:=sim has none. -->
  <node pkg="raptor_viz" type="raptor_health_markers" name="raptor_health_markers"/>
  <node pkg="raptor_viz" type="raptor_tracer" name="raptor_tracer"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_file)"/>
</launch>
