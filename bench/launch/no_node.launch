<!-- Benchmark experiment: ours.launch without raptor_serial_node, for a variant of the
     node that bench/node_cpu.py starts itself (bench/serial_node_variants.py): the
     emulator, the tf publisher and health markers as display.launch runs them. -->
<launch>
  <arg name="rate"
       doc="Frames per second (Hz) the emulator sends."/>
  <arg name="duration"
       doc="Seconds after which the emulator stops."/>
  <arg name="commands"
       doc="File the emulator writes every frame's command and host send time to (JSON lines)."/>
  <arg name="link"
       doc="Path of the symlink to the emulator's pty, which the serial node opens."/>
  <include file="$(find raptor_viz)/launch/description.launch"/>
  <node pkg="raptor_viz" type="raptor_emulator" name="raptor_emulator"
        args="--rate $(arg rate) --motion chapter6 --link $(arg link)
              --duration $(arg duration) --log-commands $(arg commands)"/>
  <include file="$(find raptor_viz)/launch/tf_publisher.launch">
    <arg name="joint_states" value="raptor"/>
  </include>
  <node pkg="raptor_viz" type="raptor_health_markers" name="raptor_health_markers"/>
</launch>
