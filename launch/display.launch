<!--
  The Raptor display (the thesis's display_raptor_mesh.launch), started with one command
  (thesis 7.2, "plug and play"):
    roslaunch raptor_viz display.launch                         an emulated arm over a pty
    roslaunch raptor_viz display.launch source:=serial port:=/dev/serial/by-id/...
    roslaunch raptor_viz display.launch source:=sim | source:=gui
    roslaunch raptor_viz display.launch ghost:=true             also the master arm's command,
                                 as a translucent arm in rviz ("Commanded (ghost)", tick it)

  Joint angles arrive on /raptor; raptor_state_publisher (live sources) or
  robot_state_publisher (sim, gui: the thesis's stack) turns them into tf; rviz draws.
  Live sources use ours because Debian's robot_state_publisher skips joint states at the
  arm's rates (launch/tf_publisher.launch, docs/performance.md).
  Live sources go to the tf publisher directly: joint_state_publisher re-publishes
  the last values it has with a fresh stamp at its own rate, forever, so a dead link
  would stay on screen as if live, and at 500 frames/s it drops or repeats frames. It
  stays available (use_joint_state_publisher:=true); the gui source's sliders publish on /raptor themselves.
-->
<launch>
  <arg name="source" default="emulator"
       doc="Where the joint angles come from: emulator (raptor_emulator over a pty), serial (the arm), sim (JointState straight onto /raptor, Code 5.7) or gui (sliders)."/>
  <arg name="port" default="config"
       doc="Serial port of the arm (source:=serial only): a /dev/serial/by-id/ path or a pyserial URL; config: config/raptor/serial.yaml's port."/>
  <arg name="baud" default="config"
       doc="Baud rate of the serial port (bit/s, a whole number > 0; source:=serial only); config: config/raptor/serial.yaml's baud."/>
  <arg name="rate" default="100"
       doc="Frames per second (Hz) the emulator sends."/>
  <arg name="motion" default="chapter6"
       doc="Motion of the emulator and sim sources: chapter6, code_5_7 or sweep:&lt;joint&gt;."/>
  <arg name="faults" default="none"
       doc="Faults the emulator injects (source:=emulator only), e.g. &quot;freeze@10+5:wrist_pitch close@20+2&quot; (times in seconds, raptor_emulator -h); none: no fault."/>
  <arg name="record_raw" default="none"
       doc="Append the raw serial byte stream to this file (an absolute path, for raptor_replay); none: no recording."/>
  <arg name="camera" default="false"
       doc="Start the camera (thesis 5.2.6), shown in rviz and the console."/>
  <arg name="camera_device" default="/dev/video0"
       doc="Camera device (/dev/video0, or a number), a network stream OpenCV's FFmpeg backend opens (rtsp://..., http://...; reported stale and reopened when it stops, config/camera/stream.yaml), or a video file standing in for it (looped)."/>
  <arg name="camera_mount" default="pilot_camera"
       doc="The camera's place in the URDF (camera_link, camera_optical_frame; docs/camera.md): a name in config/camera/ (pilot_camera: an example, the place of rviz's Operator (ROV camera) view, behind and above the base), a mount file's absolute path, or none for no camera frames."/>
  <arg name="camera_mount_name" value="$(eval '' if camera_mount in ('', 'none') else camera_mount)"
       doc="Internal: camera_mount for xacro, empty for none (roslaunch drops an empty camera_mount:= from its command line, so none is the word for it)."/>
  <arg name="camera_info_url" default="none"
       doc="The camera's calibration (camera:=true only), camera_calibration_parsers' YAML as cameracalibrator.py writes it: file:///path/to/file.yaml or an absolute path (docs/camera.md, &quot;Calibrating the camera&quot;). none: no camera/camera_info, the image is shown without the overlay."/>
  <arg name="camera_rate" default="15"
       doc="Camera frames per second (Hz)."/>
  <arg name="record_bag" default="none"
       doc="Record a bag for review (launch/replay.launch): the path prefix, e.g. /data/dive42; none: no bag."/>
  <arg name="rviz" default="true"
       doc="Start rviz."/>
  <arg name="console" default="false"
       doc="Start the operator console (rviz, joint plots, joint table, link, camera) instead of plain rviz."/>
  <arg name="tracer" default="true"
       doc="Draw the path of tool0 over the last tracer_window seconds (thesis chapter 6)."/>
  <arg name="tracer_window" default="10"
       doc="Length of the tool0 trace (seconds)."/>
  <!-- rviz's Camera display warns "No Image" while no camera runs: it is only in the
       configuration that camera:=true uses. The console shows the camera in a panel of
       its own, so it always takes the configuration without it. -->
  <arg name="preview" default="false"
       doc="The preview arm (docs/reach.md): click a point with rviz's Publish Point tool, or drag the interactive marker at the jaws, to see whether the arm can reach it and a translucent PREVIEW arm at the solution (prefix preview/ on tf, robot_description_preview). It never moves or changes the measured arm."/>
  <arg name="rviz_config" default="auto"
       doc="rviz configuration file (an absolute path), also used by the console; auto: the package's rviz/raptor.rviz, or rviz/raptor_camera.rviz (the same with a Camera display) for rviz with camera:=true; with preview:=true rviz/raptor_preview.rviz or rviz/raptor_camera_preview.rviz (those two with the preview's displays and the Publish Point tool)."/>
  <arg name="rviz_file" value="$(eval find('raptor_viz') + '/rviz/raptor' + ('_camera' if camera and not console else '') + ('_preview' if preview else '') + '.rviz' if rviz_config == 'auto' else rviz_config)"
       doc="Internal: rviz_config's file."/>
  <arg name="mesh_dir" default="package://raptor_viz/meshes/visual"
       doc="Folder of the visual meshes: a package:// or file:// URL, or an absolute path; the manufacturer's STL files (CAD frame, millimetres) may go here (launch/description.launch). Every mesh file the URDF names must be in it."/>
  <arg name="use_joint_state_publisher" default="false"
       doc="Put joint_state_publisher (source_list [raptor]) between /raptor and the tf publisher, as in the thesis; it publishes /joint_states (not with source:=gui, whose sliders publish on /raptor)."/>
  <arg name="joint_state_rate" default="200"
       doc="joint_state_publisher's output rate (Hz); its default 10 Hz lags the arm by up to 100 ms."/>
  <arg name="name_map" default="{}"
       doc="Joint names to rename, {old: URDF name}, for a publisher of the thesis's time, e.g. &quot;{joint0: shoulder_azimuth, joint1: shoulder_elevation}&quot;: raptor_state_publisher's and the console's ~name_map (robot_state_publisher has none)."/>
  <arg name="ghost" default="false"
       doc="Also put the master arm's commanded pose (raptor/command) on tf under the prefix command/ (live sources only: sim and gui send no command), for rviz's translucent &quot;Commanded (ghost)&quot; RobotModel. rviz/raptor.rviz ships that display switched off, so that the measured arm is what the operator sees first: tick &quot;Commanded (ghost)&quot; in rviz's Displays panel to show it (in the console, Ctrl+P shows that panel)."/>
  <arg name="live" value="$(eval source in ('emulator', 'serial'))"
       doc="Internal: the source streams frames over a serial link (emulator or arm)."/>
  <arg name="pose_topic" value="$(eval 'raptor/latest' if live else 'raptor')"
       doc="Internal: the joint states of the nodes that show or check the pose now (raptor_state_publisher, so tf; clearance, watch, preview): raptor_serial_node's raptor/latest, the newest of raptor at most serial.yaml's latest_rate_hz (100) times a second, as each subscriber of raptor costs the serial node per frame and tf of each frame costs every tf listener; raptor itself for the other sources."/>
  <arg name="tf_publisher" default="$(eval 'raptor_state_publisher' if live else 'robot_state_publisher')"
       doc="What turns joint states into tf: raptor_state_publisher (every joint state of raptor/latest, the newest frame 100 times a second; default for live sources) or robot_state_publisher (the thesis's, on raptor, default for sim and gui; skips frames above ~100/s)."/>
  <arg name="emulator_link" value="/tmp/raptor_emulator_$(anon pty)"
       doc="Internal: the link through which the emulator's pty is reached, unique per launch."/>
  <arg name="mesh_rpy" default="cad"
       doc="Orientation of the visual meshes in their link frames, &quot;roll pitch yaw&quot; (rad); cad: the CAD frame's (+90 deg roll), right for meshes/visual; the thesis's manufacturer STLs (Code 5.1): &quot;0 0 -1.5707963267948966&quot; (docs/kinematics.md section 8)."/>
  <arg name="arm_colour" default="neutral"
       doc="The measured arm's colours in rviz and the console: neutral (greys, default: the normal arm carries no colour, so that a warning's red or amber is the only colour on it, as ISA-101 and EEMUA 201 ask; docs/health.md, &quot;Colours and colour vision&quot;) or real (the Raptor's own steel and orange)."/>
  <arg name="vehicle" default="none"
       doc="The vehicle around the arm, drawn in rviz and checked by raptor_clearance: a name in config/vehicle/ (generic_workclass: an example work-class ROV front, to be measured on yours), a vehicle file's absolute path, or none (the arm's clearance to itself and the seabed only)."/>
  <arg name="clearance" default="$(eval source in ('emulator', 'serial', 'sim'))"
       doc="Run raptor_clearance: the measured pose's distance to the arm itself, the vehicle and the seabed, on raptor/clearance, /diagnostics and as rviz markers (docs/clearance.md). Default: on for the emulator, serial and sim sources."/>
  <arg name="altimeter_topic" default="none"
       doc="sensor_msgs/Range topic of the ROV's altimeter: places a seabed plane below the vehicle (assumed level) for the clearance check. none: no seabed."/>
  <arg name="altimeter_offset_m" default="vehicle"
       doc="Height of the altimeter above base_link's origin (m, negative if below), only for a vehicle file without altimeter.offset_m (or no vehicle); refused when the vehicle file has one, or without altimeter_topic. vehicle: the vehicle file's altimeter.offset_m."/>
  <arg name="mesh_url" value="$(eval 'file://' + str(mesh_dir) if str(mesh_dir).startswith('/') else str(mesh_dir))"
       doc="Internal: mesh_dir as a URL (an absolute path becomes a file:// URL)."/>

  <!-- The arguments are checked while roslaunch reads this file, before anything starts:
       a bad one is one line (the argument and what is wrong), and roslaunch stops
       ("Cannot load command parameter", its own notice: about 1 kB that no launch file
       can silence). The parameter itself holds nothing. -->
  <!-- generated:launch_check (make docs; edit around, not inside) -->
  <arg name="checked" doc="Internal: the arguments raptor_check_launch checks."
       value="'source=$(arg source)' 'port=$(arg port)' 'baud=$(arg baud)'
              'rate=$(arg rate)' 'motion=$(arg motion)' 'faults=$(arg faults)'
              'camera=$(arg camera)' 'camera_mount=$(arg camera_mount)'
              'camera_info_url=$(arg camera_info_url)' 'camera_rate=$(arg camera_rate)'
              'rviz=$(arg rviz)' 'console=$(arg console)' 'tracer=$(arg tracer)'
              'tracer_window=$(arg tracer_window)' 'preview=$(arg preview)'
              'rviz_config=$(arg rviz_file)' 'mesh_dir=$(arg mesh_url)'
              'use_joint_state_publisher=$(arg use_joint_state_publisher)'
              'joint_state_rate=$(arg joint_state_rate)' 'ghost=$(arg ghost)'
              'mesh_rpy=$(arg mesh_rpy)' 'arm_colour=$(arg arm_colour)'
              'vehicle=$(arg vehicle)' 'clearance=$(arg clearance)'
              'altimeter_offset_m=$(arg altimeter_offset_m)'"/>
  <param name="raptor_launch_check"
         command="$(find raptor_viz)/scripts/raptor_check_launch display.launch $(arg checked)"/>
  <!-- generated:launch_check:end -->

  <include file="$(find raptor_viz)/launch/description.launch">
    <arg name="mesh_dir" value="$(arg mesh_url)"/>
    <arg name="mesh_rpy" value="$(arg mesh_rpy)"/>
    <arg name="vehicle" value="$(arg vehicle)"/>
    <arg name="camera_mount" value="$(arg camera_mount_name)"/>
    <arg name="arm_colour" value="$(arg arm_colour)"/>
  </include>

  <!-- The source of the joint angles on raptor (launch/source.launch). -->
  <include file="$(find raptor_viz)/launch/source.launch">
    <arg name="source" value="$(arg source)"/>
    <arg name="port" value="$(arg port)"/>
    <arg name="baud" value="$(arg baud)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="motion" value="$(arg motion)"/>
    <arg name="faults" value="$(arg faults)"/>
    <arg name="record_raw" value="$(arg record_raw)"/>
    <arg name="use_joint_state_publisher" value="$(arg use_joint_state_publisher)"/>
    <arg name="joint_state_rate" value="$(arg joint_state_rate)"/>
    <arg name="emulator_link" value="$(arg emulator_link)"/>
  </include>

  <!-- raptor_state_publisher (launch/tf_publisher.launch) reads it as ~name_map. -->
  <rosparam param="raptor_state_publisher/name_map" subst_value="true">$(arg name_map)</rosparam>
  <include file="$(find raptor_viz)/launch/tf_publisher.launch">
    <arg name="publisher" value="$(arg tf_publisher)"/>
    <arg name="joint_states" value="$(eval 'joint_states' if use_joint_state_publisher and source != 'gui' else (pose_topic if tf_publisher == 'raptor_state_publisher' else 'raptor'))"/>
    <arg name="source_topic" value="$(eval 'raptor' if pose_topic != 'raptor' else '')"/>
  </include>

  <!-- The ghost: the master arm's command as a second copy of the arm on tf, every frame
       prefixed command/ and hung from base_link (the URDF's root) by an identity on
       /tf_static (raptor_state_publisher's ~frame_prefix). Always raptor_state_publisher:
       robot_state_publisher has no frame prefix. -->
  <group if="$(eval ghost and live)">
    <rosparam param="raptor_command_state_publisher/name_map" subst_value="true">$(arg name_map)</rosparam>
    <node pkg="raptor_viz" type="raptor_state_publisher" name="raptor_command_state_publisher"
          respawn="true" respawn_delay="1">
      <remap from="joint_states" to="raptor/command"/>
      <param name="frame_prefix" value="command/"/>
    </node>
  </group>

  <!-- The preview arm: what the arm would look like at a target, never the measured arm
       (launch/preview.launch). -->
  <include if="$(arg preview)" file="$(find raptor_viz)/launch/preview.launch">
    <arg name="vehicle" value="$(arg vehicle)"/>
    <arg name="mesh_dir" value="$(arg mesh_url)"/>
    <arg name="mesh_rpy" value="$(arg mesh_rpy)"/>
    <arg name="name_map" value="$(arg name_map)"/>
    <arg name="joint_states" value="$(arg pose_topic)"/>
  </include>

  <node if="$(arg camera)" pkg="raptor_viz" type="raptor_camera" name="raptor_camera"
        respawn="true" respawn_delay="1">
    <param name="device" value="$(arg camera_device)"/>
    <param name="rate" value="$(arg camera_rate)"/>
    <param name="camera_info_url" value="$(eval '' if camera_info_url == 'none' else camera_info_url)"/>
    <!-- The optical frame of urdf/camera.xacro. Without a mount (camera_mount:=none) the
         URDF has no camera frame: the name is "camera", as before, which rviz's Image
         display and the console show, and no overlay can be drawn. -->
    <param name="frame_id" value="$(eval 'camera_optical_frame' if camera_mount_name else 'camera')"/>
  </node>

  <!-- respawn, as every part of the display whose loss the operator might not notice:
       a part that stops is named by raptor_watch and the console within 2 s, its markers
       go (nodes/refreshed_markers.py), and it is back a second after it died; roslaunch's
       log says why it died (the lines above raptor_serial_node). -->
  <node if="$(arg live)" pkg="raptor_viz" type="raptor_health_markers" name="raptor_health_markers"
        respawn="true" respawn_delay="1">
    <param name="watch_watcher" value="true"/>
  </node>

  <!-- Every part watched from outside it (docs/reliability.md): each raptor_viz node
       reports on /diagnostics twice a second; raptor_watch names the ones that stop, in
       rviz (raptor/watch_markers) and on /diagnostics ("raptor_watch: Parts"). -->
  <arg name="watched" doc="Internal: the raptor_viz nodes this launch starts, for the watchers."
       value="$(eval ('raptor_serial_node raptor_health_markers ' if live else '')
                     + ('raptor_state_publisher ' if tf_publisher == 'raptor_state_publisher' else '')
                     + ('raptor_command_state_publisher ' if ghost and live else '')
                     + ('raptor_preview raptor_preview_state_publisher ' if preview else '')
                     + ('raptor_camera ' if camera else '')
                     + ('raptor_clearance ' if clearance else '')
                     + ('raptor_tracer' if tracer else ''))"/>
  <node pkg="raptor_viz" type="raptor_watch" name="raptor_watch" respawn="true"
        respawn_delay="1">
    <remap from="raptor" to="$(arg pose_topic)"/>
    <param name="expected" value="$(arg watched)"/>
  </node>

  <!-- The clearance of the measured pose (issue: collision avoidance, thesis 7.2): it
       warns, it never alters or hides a pose. -->
  <group if="$(arg clearance)">
    <rosparam param="raptor_clearance/name_map" subst_value="true">$(arg name_map)</rosparam>
    <node pkg="raptor_viz" type="raptor_clearance" name="raptor_clearance" output="screen"
          respawn="true" respawn_delay="1">
      <remap from="raptor" to="$(arg pose_topic)"/>
      <param name="vehicle" value="$(eval '' if vehicle == 'none' else vehicle)"/>
      <param name="altimeter_topic" value="$(eval '' if altimeter_topic == 'none' else altimeter_topic)"/>
      <param if="$(eval altimeter_offset_m not in ('', 'vehicle'))" name="altimeter_offset_m" type="double"
             value="$(arg altimeter_offset_m)"/>
    </node>
  </group>
  <node if="$(arg tracer)" pkg="raptor_viz" type="raptor_tracer" name="raptor_tracer"
        respawn="true" respawn_delay="1">
    <param name="window" value="$(arg tracer_window)"/>
    <!-- Live sources report health: the trace grows only while reports vouch for it. -->
    <param name="require_health" value="$(arg live)"/>
  </node>

  <!-- What an incident review needs: poses, the master arm's command, health, tf, the
       camera. -->
  <node if="$(eval record_bag not in ('', 'none'))" pkg="rosbag" type="record" name="rosbag_record"
        args="-o $(arg record_bag) /raptor /raptor/command /raptor/health /raptor/clearance /joint_states
              /diagnostics /tf /tf_static /camera/image_raw /camera/camera_info"/>

  <node if="$(eval rviz and not console)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(arg rviz_file)"/>
  <node if="$(arg console)" pkg="raptor_viz" type="raptor_console" name="raptor_console"
        output="screen">
    <param name="image_topic" value="camera/image_raw"/>
    <param name="rviz_config" value="$(arg rviz_file)"/>
    <param name="watched" value="$(arg watched) raptor_watch"/>
    <rosparam param="name_map" subst_value="true">$(arg name_map)</rosparam>
  </node>
</launch>
