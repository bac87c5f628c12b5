<!--
  The node that turns joint states into the arm's tf, included by display.launch, the
  tests and the benchmarks so that all of them run the same configuration.
    raptor_state_publisher: ours, every joint state becomes tf (the live default).
    robot_state_publisher:  the thesis's; Debian's 1.15 skips joint states at high rates
                            (queue of one, parameter lookups per message: docs/performance.md).
-->
<launch>
  <!-- raptor_state_publisher or robot_state_publisher. -->
  <arg name="publisher" default="raptor_state_publisher"/>
  <!-- Topic of the sensor_msgs/JointState to turn into tf. -->
  <arg name="joint_states" default="joint_states"/>
  <!-- Any other publisher name stops roslaunch here (KeyError: the name), rather than
       starting no tf publisher at all. -->
  <arg name="known_publisher" value="$(eval {'raptor_state_publisher': 1, 'robot_state_publisher': 1}[publisher])"/>

  <node if="$(eval publisher == 'raptor_state_publisher')" pkg="raptor_viz"
        type="raptor_state_publisher" name="raptor_state_publisher">
    <remap from="joint_states" to="$(arg joint_states)"/>
  </node>

  <node if="$(eval publisher == 'robot_state_publisher')" pkg="robot_state_publisher"
        type="robot_state_publisher" name="robot_state_publisher">
    <!-- Every joint state becomes tf: its default 50 Hz throttle would drop serial frames. -->
    <param name="publish_frequency" value="10000.0"/>
    <!-- Publish each joint state with its own stamp, however close to the previous one. -->
    <param name="ignore_timestamp" value="true"/>
    <remap from="joint_states" to="$(arg joint_states)"/>
  </node>
</launch>
