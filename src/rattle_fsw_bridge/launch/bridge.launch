<launch>
  <!-- The FSW bridge: InverseFam (hw/pmc/command -> rattle/applied_wrench), Handover (FSW's controller <->
       RATTLE's, with the command watchdog) and InertiaRelay (rattle/fsw/forward_inertia). Load it into a
       manager that outlives RATTLE's (the simulator's / FSW's): the watchdog must survive the nodes it watches.
       roslaunch rattle_fsw_bridge bridge.launch [manager:=...] [start_manager:=true] [set_flight_mode:=false] -->
  <arg name="ns" default=""/>
  <arg name="manager" default="fsw_bridge"/>
  <arg name="start_manager" default="false"/>     <!-- true: start `manager` here (a bridge of its own) -->
  <arg name="machine" default=""/>                <!-- a <machine> name declared by the including file, or none -->
  <!-- What loads each nodelet into its manager: nodelet's own client, which stays up for the run (the robot), or
       rattle_bringup's load_nodelet, which exits once loaded (the simulator: no process per nodelet on /clock). -->
  <arg name="loader_pkg" default="nodelet"/>
  <arg name="loader_type" default="nodelet"/>
  <arg name="inverse_fam" default="true"/>
  <!-- The robot's nozzle trims for the inverse FAM: FSW's robot config file (on the robot, e.g.
       /opt/astrobee/config/robots/queen.config), or the simulator's scenario (its fsw.robot_config). -->
  <arg name="robot_config" default=""/>
  <arg name="scenario" default=""/>
  <arg name="handover" default="true"/>
  <arg name="inertia_relay" default="true"/>
  <!-- false (the robot): FSW has no mob/set_flight_mode; its choreographer publishes a flight mode on motion goals, so
       the operator sets one (setOperatingLimits, then a motion such as a prepare). true: ask the simulator's
       choreographer stand-in. -->
  <arg name="set_flight_mode" default="false"/>
  <!-- Empty: the Handover's own defaults (rattle_fsw_bridge/handover.h). -->
  <arg name="flight_mode" default=""/>            <!-- asked for when the impellers are off (nominal) -->
  <arg name="command_timeout" default=""/>        <!-- RATTLE's gnc/ctl/command stale this long -> hand back [s] (0.2) -->
  <arg name="rattle_controller" default=""/>      <!-- heartbeat node name of RATTLE's controller (control) -->
  <group ns="/$(arg ns)">
    <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
          output="screen" machine="$(arg machine)"/>
    <node if="$(arg inverse_fam)" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="inverse_fam" output="screen"
          machine="$(arg machine)" args="load rattle_fsw_bridge/InverseFam $(arg manager) --no-bond">
      <param if="$(eval arg('robot_config') != '')" name="robot_config" value="$(arg robot_config)"/>
      <param if="$(eval arg('scenario') != '')" name="scenario" value="$(arg scenario)"/>
    </node>
    <node if="$(arg handover)" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="handover" output="screen"
          machine="$(arg machine)" args="load rattle_fsw_bridge/Handover $(arg manager) --no-bond">
      <param name="set_flight_mode" value="$(arg set_flight_mode)"/>
      <param if="$(eval arg('flight_mode') != '')" name="flight_mode" value="$(arg flight_mode)"/>
      <param if="$(eval arg('command_timeout') != '')" name="command_timeout" value="$(arg command_timeout)"/>
      <param if="$(eval arg('rattle_controller') != '')" name="rattle_controller" value="$(arg rattle_controller)"/>
    </node>
    <node if="$(arg inertia_relay)" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="inertia_relay" output="screen"
          machine="$(arg machine)" args="load rattle_fsw_bridge/InertiaRelay $(arg manager) --no-bond"/>
  </group>
</launch>
