<!--
  The source of the arm's joint angles on raptor, as display.launch includes it (its
  arguments are display.launch's, checked there before anything starts; included alone,
  each node checks its own): the emulator over a pty and raptor_serial_node (emulator),
  raptor_serial_node on the arm's port (serial), raptor_sim_publisher (sim), the sliders
  (gui); joint_state_publisher between raptor and joint_states when asked for.
-->
<launch>
  <arg name="source" default="emulator"
       doc="emulator, serial, sim or gui (display.launch's source)."/>
  <arg name="port" default="config"
       doc="Serial port of the arm (source:=serial); config: config/raptor/serial.yaml's."/>
  <arg name="baud" default="config"
       doc="Baud rate (bit/s, source:=serial); config: config/raptor/serial.yaml's."/>
  <arg name="rate" default="100"
       doc="Frames per second (Hz) the emulator sends."/>
  <arg name="motion" default="chapter6"
       doc="Motion of the emulator and sim sources: chapter6, code_5_7 or sweep:&lt;joint&gt;."/>
  <arg name="faults" default="none"
       doc="Faults the emulator injects (raptor_emulator -h); none: no fault."/>
  <arg name="record_raw" default="none"
       doc="Append the raw serial byte stream to this file (an absolute path); none: no recording."/>
  <arg name="use_joint_state_publisher" default="false"
       doc="joint_state_publisher (source_list [raptor]) publishing joint_states (not with source:=gui)."/>
  <arg name="joint_state_rate" default="200"
       doc="joint_state_publisher's (and the sliders') output rate (Hz)."/>
  <arg name="emulator_link" default="/tmp/raptor_emulator_$(anon pty)"
       doc="The link through which the emulator's pty is reached, unique per launch."/>
  <arg name="live" value="$(eval source in ('emulator', 'serial'))"
       doc="Internal: the source streams frames over a serial link (emulator or arm)."/>

  <!-- required: the source of the arm's pose. Should it stop (it only stops on an
       error), roslaunch shuts the whole display down instead of showing a link that
       waits forever for an arm that is not there. -->
  <node if="$(eval source == 'emulator')" pkg="raptor_viz" type="raptor_emulator"
        name="raptor_emulator" output="screen" required="true"
        args="--rate $(arg rate) --motion $(arg motion) --link $(arg emulator_link)
              --faults '$(arg faults)'"/>

  <!-- respawn: a raptor_serial_node that dies is started again after 1 s, rather than
       leaving the arm on screen frozen at its last pose (while it is down, the health
       watchdogs of raptor_health_markers and the console show the arm as not live).
       Why it died is on the screen (output="screen") and in roslaunch's log
       (build/ros_home/log/latest/roslaunch-*.log, or ~/.ros/log): roslaunch prints
       "[raptor_serial_node-N] process has died [pid ..., exit code ..., cmd ...]" with the
       node's log file, then "[raptor_serial_node-N] restarting process"; a negative exit
       code is the signal that ended it (-9 SIGKILL, -11 SIGSEGV), a Python exception's
       traceback is printed above. A node that dies at once dies again every second:
       the same lines repeat; except for bad data (a file, a parameter): then the node
       stays down, its one line on /diagnostics as "Stopped", which raptor_watch and the
       console show (nodes/reporting.py). -->
  <node if="$(arg live)" pkg="raptor_viz" type="raptor_serial_node" name="raptor_serial_node"
        output="screen" respawn="true" respawn_delay="1"
        args="$(eval '--record-raw ' + record_raw if record_raw not in ('', 'none') else '')">
    <!-- Only what is given: config/raptor/serial.yaml holds the defaults (the node reads
         it, and its private parameters override it). -->
    <param if="$(eval source == 'emulator')" name="port" type="str" value="$(arg emulator_link)"/>
    <param if="$(eval source == 'serial' and port not in ('', 'config'))" name="port" type="str" value="$(arg port)"/>
    <param if="$(eval baud not in ('', 'config'))" name="baud" type="int" value="$(arg baud)"/>
    <!-- On the command line, not a parameter: a respawn appends to the file this launch
         was given, whatever ~record_raw is set to meanwhile (docs/reliability.md). -->
  </node>

  <node if="$(eval source == 'sim')" pkg="raptor_viz" type="raptor_sim_publisher"
        name="raptor_sim_publisher" required="true">
    <param name="motion" value="$(arg motion)"/>
  </node>

  <!-- source:=gui: the sliders are the source, and publish on raptor like every other
       source, so that the tf publisher, the console, the rqt perspective and the bag
       read the joint angles from one topic whatever the source. required, as the
       emulator: the joint states come through it (closing the slider window ends the
       display). -->
  <node if="$(eval source == 'gui')" pkg="joint_state_publisher_gui"
        type="joint_state_publisher_gui" name="joint_state_publisher" required="true">
    <remap from="joint_states" to="raptor"/>
    <param name="rate" value="$(arg joint_state_rate)"/>
  </node>
  <node if="$(eval use_joint_state_publisher and source != 'gui')" pkg="joint_state_publisher"
        type="joint_state_publisher" name="joint_state_publisher" required="true">
    <rosparam param="source_list">[raptor]</rosparam>
    <param name="rate" value="$(arg joint_state_rate)"/>
  </node>
</launch>
