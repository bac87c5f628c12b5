<!-- Benchmark experiment: ours.launch without raptor_serial_node, for a variant of the
     node that bench/node_cpu.py starts itself (bench/serial_node_variants.py): the
     emulator, the tf publisher and health markers as display.launch runs them. -->
<launch>
  <arg name="rate"/>
  <arg name="duration"/>
  <arg name="commands"/>
  <arg name="link"/>
  <param name="robot_description"
         command="xacro $(find raptor_viz)/urdf/raptor.urdf.xacro"/>
  <node pkg="raptor_viz" type="raptor_emulator" name="raptor_emulator"
        args="--rate $(arg rate) --motion chapter6 --link $(arg link)
              --duration $(arg duration) --log-commands $(arg commands)"/>
  <include file="$(find raptor_viz)/launch/tf_publisher.launch">
    <arg name="joint_states" value="raptor"/>
  </include>
  <node pkg="raptor_viz" type="raptor_health_markers" name="raptor_health_markers"/>
</launch>
