<!-- Benchmark: our display (launch/display.launch, live source, no rviz) fed by the
     emulator over a pty: raptor_serial_node -> /raptor/latest -> raptor_state_publisher -> /tf
     (or, tf_publisher:=robot_state_publisher, on every frame of /raptor: robot_state_publisher
     with publish_frequency 10000, ignore_timestamp true). The emulator runs here, not
     through display.launch, only so that it stops after `duration` and logs every
     frame's host send time (`commands`); its motion is display.launch's default. -->
<launch>
  <arg name="rate"
       doc="Frames per second (Hz) the emulator sends."/>
  <arg name="duration"
       doc="Seconds after which the emulator stops."/>
  <arg name="commands"
       doc="File the emulator writes every frame's command and host send time to (JSON lines)."/>
  <arg name="link"
       doc="Path of the symlink to the emulator's pty, which the serial node opens."/>
  <arg name="tracer" default="false"
       doc="Run raptor_tracer (display.launch's tracer, on by default there): bench/display.py and the CPU benchmark turn it on, the latency benchmark leaves it off."/>
  <arg name="tf_publisher" default="raptor_state_publisher"
       doc="display.launch's tf_publisher: raptor_state_publisher or robot_state_publisher."/>
  <arg name="emulator_options" default=""
       doc="More raptor_emulator options, e.g. --no-commands: telemetry only, as older electronics (and the code before command frames) had."/>
  <arg name="preview" default="false"
       doc="Run the preview arm's nodes (display.launch's preview): the soak turns it on."/>
  <include file="$(find raptor_viz)/launch/display.launch">
    <arg name="source" value="serial"/>
    <arg name="port" value="$(arg link)"/>
    <arg name="rviz" value="false"/>
    <arg name="tracer" value="$(arg tracer)"/>
    <arg name="preview" value="$(arg preview)"/>
    <arg name="tf_publisher" value="$(arg tf_publisher)"/>
  </include>
  <node pkg="raptor_viz" type="raptor_emulator" name="raptor_emulator"
        args="--rate $(arg rate) --motion chapter6 --link $(arg link)
              --duration $(arg duration) --log-commands $(arg commands) $(arg emulator_options)"/>
</launch>
