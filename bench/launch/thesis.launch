<!-- Benchmark: the thesis's display (display_raptor_mesh.launch) on the same serial node
     and emulator: /raptor -> joint_state_publisher (source_list [raptor], its default
     rate, 10 Hz) -> /joint_states -> robot_state_publisher (its defaults:
     publish_frequency 50 Hz, ignore_timestamp false) -> /tf. -->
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
  <node pkg="raptor_viz" type="raptor_serial_node" name="raptor_serial_node">
    <param name="port" value="$(arg link)"/>
  </node>
  <node pkg="joint_state_publisher" type="joint_state_publisher" name="joint_state_publisher">
    <rosparam param="source_list">[raptor]</rosparam>
  </node>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
</launch>
