<!--
  The node that turns joint states into the arm's tf, included by display.launch, the
  tests and the benchmarks so that all of them run the same configuration.
    raptor_state_publisher: ours, every joint state becomes tf (the live default, fed
                            raptor/latest: the newest frame 100 times a second).
    robot_state_publisher:  the thesis's; Debian's 1.15 skips joint states at high rates
                            (queue of one, parameter lookups per message: docs/performance.md).
-->
<launch>
  <arg name="publisher" default="raptor_state_publisher"
       doc="The tf publisher: raptor_state_publisher or robot_state_publisher."/>
  <arg name="joint_states" default="joint_states"
       doc="Topic of the sensor_msgs/JointState to turn into tf."/>
  <arg name="source_topic" default="none"
       doc="raptor_state_publisher only: the topic whose publishers are the sources (a second one is named on /diagnostics), when joint_states is the newest of it (raptor/latest of raptor); none: joint_states' own."/>
  <!-- Refused, not ignored: a misspelt name would otherwise start no tf publisher at all. -->
  <arg name="known_publisher" value="$(eval {'raptor_state_publisher': 1, 'robot_state_publisher': 1}[publisher])"
       doc="Internal: any other publisher name stops roslaunch here (KeyError: the name)."/>

  <!-- respawn: without it no pose reaches rviz. Should it die, raptor_watch and the
       console name it ("POSE NOT CURRENT") within 2 s, and it is back a second later,
       rather than the whole display closing (robot_description was checked by xacro
       before it started, so a restart does not meet the same bad data). -->
  <node if="$(eval publisher == 'raptor_state_publisher')" pkg="raptor_viz"
        type="raptor_state_publisher" name="raptor_state_publisher" respawn="true"
        respawn_delay="1">
    <remap from="joint_states" to="$(arg joint_states)"/>
    <param name="source_topic" value="$(eval '' if source_topic == 'none' else source_topic)"/>
  </node>

  <node if="$(eval publisher == 'robot_state_publisher')" pkg="robot_state_publisher"
        type="robot_state_publisher" name="robot_state_publisher" respawn="true"
        respawn_delay="1">
    <!-- Every joint state becomes tf: its default 50 Hz throttle would drop serial frames. -->
    <param name="publish_frequency" value="10000.0"/>
    <!-- Publish each joint state with its own stamp, however close to the previous one. -->
    <param name="ignore_timestamp" value="true"/>
    <remap from="joint_states" to="$(arg joint_states)"/>
  </node>
</launch>
