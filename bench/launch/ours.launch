<!-- Benchmark: our display (launch/display.launch, live source, no rviz) fed by the
     emulator over a pty: raptor_serial_node -> /raptor -> raptor_state_publisher -> /tf
     (or, tf_publisher:=robot_state_publisher, the previous live path: robot_state_publisher
     with publish_frequency 10000, ignore_timestamp true). The emulator runs here, not
     through display.launch, only so that it stops after `duration` and logs every
     frame's host send time (`commands`); its motion is display.launch's default. -->
<launch>
  <arg name="rate"/>
  <arg name="duration"/>
  <arg name="commands"/>
  <arg name="link"/>
  <arg name="tracer" default="false"/>
  <arg name="tf_publisher" default="raptor_state_publisher"/>
  <include file="$(find raptor_viz)/launch/display.launch">
    <arg name="source" value="serial"/>
    <arg name="port" value="$(arg link)"/>
    <arg name="rviz" value="false"/>
    <arg name="tracer" value="$(arg tracer)"/>
    <arg name="tf_publisher" value="$(arg tf_publisher)"/>
  </include>
  <node pkg="raptor_viz" type="raptor_emulator" name="raptor_emulator"
        args="--rate $(arg rate) --motion chapter6 --link $(arg link)
              --duration $(arg duration) --log-commands $(arg commands)"/>
</launch>
