<launch>
  <!-- astrobee_sim_lite from a scenario file, in a nodelet manager under the robot namespace.
       roslaunch astrobee_sim_lite sim.launch scenario:=/abs/path/scenario.yaml [real_time_factor:=5] [rviz:=true] -->
  <arg name="scenario"/>                            <!-- scenario YAML (required) -->
  <arg name="ns" default=""/>                       <!-- robot namespace, e.g. queen -->
  <arg name="manager" default="rattle_manager"/>    <!-- nodelet manager name -->
  <arg name="start_manager" default="true"/>        <!-- false: load into an existing manager -->
  <arg name="real_time_factor" default="0"/>        <!-- > 0 overrides the scenario's -->
  <arg name="seed" default="-1"/>                   <!-- >= 0 overrides the scenario's -->
  <arg name="stop_time" default="0"/>               <!-- > 0: stop (and shut down) at this sim time [s] -->
  <arg name="start_delay" default="0"/>             <!-- wall seconds before stepping starts -->
  <arg name="wait_for_subscribers" default="0"/>    <!-- wait for this many gnc/ekf subscribers -->
  <arg name="wait_for_truth_subscribers" default="0"/>  <!-- ... and this many sim/applied_wrench subscribers -->
  <arg name="lockstep" default="false"/>            <!-- wait for the controller's answer to each gnc/ekf -->
  <!-- deterministic: wait for every component in deterministic_components to answer each gnc/ekf on sim/ack/NAME
       (they read sim_deterministic in the robot's namespace); unpaced: no real-time pacing at all -->
  <arg name="deterministic" default="false"/>
  <arg name="deterministic_components" default="[]"/>
  <arg name="deterministic_drain" default="1.0"/>   <!-- wall seconds from the last update to the shutdown -->
  <!-- ... and then, in order, each link after the nozzles to answer the messages the link before it published -->
  <arg name="deterministic_chain" default="[]"/>
  <!-- ... and, before the first step, for these to say they are ready (no answers: the recorder) -->
  <arg name="deterministic_ready_only" default="[]"/>
  <arg name="unpaced" default="false"/>
  <arg name="scripted" default="false"/>            <!-- drive the sim with a scripted wrench profile -->
  <arg name="profile" default="$(find astrobee_sim_lite)/config/demo_profile.yaml"/>
  <arg name="viz" default="false"/>                 <!-- markers and truth path for rviz -->
  <!-- FSW below RATTLE (each optional): the FAM (gnc/ctl/command -> hw/pmc/command), FSW's own controller
       (holds the pose while enabled; gnc/ctl/enable), the choreographer (mob/flight_mode, mob/inertia). -->
  <arg name="fsw" default="true"/>
  <arg name="fam" default="$(arg fsw)"/>
  <arg name="ctl" default="$(eval arg('fsw') and not arg('scripted'))"/>  <!-- the scripted wrench is the controller -->
  <arg name="choreographer" default="$(arg fsw)"/>
  <arg name="rviz" default="false"/>                <!-- start rviz (needs `make setup-gui`) -->
  <arg name="pmc_command_topic" default="hw/pmc/command"/>  <!-- where the simulated PMCs listen (a fault relay) -->
  <!-- What loads each nodelet into its manager: nodelet's own client, which stays up for the run (the robot), or
       rattle_bringup's load_nodelet, which exits once loaded (the simulator: no process per nodelet on /clock). -->
  <arg name="loader_pkg" default="nodelet"/>
  <arg name="loader_type" default="nodelet"/>

  <param name="/use_sim_time" value="true"/>

  <group ns="/$(arg ns)">
    <param name="sim_deterministic" value="$(arg deterministic)"/>
    <param name="sim_deterministic_drain" value="$(arg deterministic_drain)"/>
    <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
          output="screen" required="true"/>

    <node pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="sim" output="screen"
          args="load astrobee_sim_lite/Sim $(arg manager) --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
      <param name="real_time_factor" value="$(arg real_time_factor)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="stop_time" value="$(arg stop_time)"/>
      <param name="start_delay" value="$(arg start_delay)"/>
      <param name="wait_for_subscribers" value="$(arg wait_for_subscribers)"/>
      <param name="wait_for_truth_subscribers" value="$(arg wait_for_truth_subscribers)"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="deterministic" value="$(arg deterministic)"/>
      <rosparam param="deterministic_components" subst_value="true">$(arg deterministic_components)</rosparam>
      <rosparam param="deterministic_chain" subst_value="true">$(arg deterministic_chain)</rosparam>
      <rosparam param="deterministic_ready_only" subst_value="true">$(arg deterministic_ready_only)</rosparam>
      <param name="unpaced" value="$(arg unpaced)"/>
      <remap from="hw/pmc/command" to="$(arg pmc_command_topic)"/>
    </node>

    <node if="$(arg choreographer)" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="choreographer" output="screen"
          args="load astrobee_sim_lite/Choreographer $(arg manager) --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
    </node>
    <node if="$(arg fam)" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="fam" output="screen"
          args="load astrobee_sim_lite/Fam $(arg manager) --no-bond"/>
    <node if="$(arg ctl)" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="ctl" output="screen"
          args="load astrobee_sim_lite/Ctl $(arg manager) --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
    </node>

    <node if="$(arg scripted)" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="scripted_wrench" output="screen"
          args="load astrobee_sim_lite/ScriptedWrench $(arg manager) --no-bond">
      <rosparam command="load" file="$(arg profile)"/>
    </node>

    <node if="$(eval arg('viz') or arg('rviz'))" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="viz" output="screen"
          args="load astrobee_sim_lite/Viz $(arg manager) --no-bond"/>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find astrobee_sim_lite)/rviz/sim.rviz"/>
</launch>
