<launch>
  <!-- RATTLE on Astrobee's flight software: no simulator, no use_sim_time. The estimator and the tube MPC
       in one nodelet manager (LLP-like: they run at the GNC rate), the planners and the coordinator in
       another (MLP-like). RATTLE's nodes read only what the robot has (gnc/ekf, rattle/applied_wrench from
       the FSW bridge's inverse FAM, RATTLE's own topics) and command gnc/ctl/command only while the bridge
       hands them control (rattle/fsw/handover). Without gnc/ekf they wait.
       roslaunch rattle_bringup rattle_fsw.launch scenario:=/abs/mission.yaml [ns:=queen] [bridge:=true]
                 [llp_manager:=... start_llp_manager:=false] [mlp_manager:=... start_mlp_manager:=false]
       The scenario file gives the goal, bounds, obstacles and the prior; its simulator-only parts are unused. -->
  <arg name="scenario"/>
  <arg name="ns" default=""/>                              <!-- on the robot: empty (topics as FSW's) -->
  <arg name="info_aware" default="true"/>
  <arg name="shutdown_when_finished" default="false"/>
  <arg name="llp_manager" default="rattle_llp"/>
  <arg name="mlp_manager" default="rattle_mlp"/>
  <arg name="start_llp_manager" default="true"/>           <!-- false: load into an existing manager -->
  <arg name="start_mlp_manager" default="true"/>
  <arg name="mlp_required" default="false"/>
  <!-- Which halves to start here (two hosts: start each half on its own host against one master). -->
  <arg name="llp" default="true"/>
  <arg name="mlp" default="true"/>              <!-- true: the MLP-like manager's exit ends the launch -->
  <!-- Hosts, as FSW's astrobee.launch declares its machines: this host ("localhost") or an address (the robot's
       LLP is 10.42.0.x, astrobee/config/robots/<robot>.config robot_llp_address), reached as FSW's user with
       FSW's env-loader (astrobee/launch/astrobee.launch: user="astrobee", env-loader="/opt/astrobee/env_wrapper.sh",
       timeout 10 s). Where the estimator runs: docs/porting.md. -->
  <arg name="llp_address" default="localhost"/>
  <arg name="mlp_address" default="localhost"/>
  <arg name="user" default="astrobee"/>
  <arg name="llp_env" default="/opt/astrobee/env_wrapper.sh"/>  <!-- env-loader on a remote LLP -->
  <arg name="mlp_env" default="/opt/astrobee/env_wrapper.sh"/>
  <!-- The bridge in a manager of its own on the LLP (on the robot it may go into FSW's llp manager instead). -->
  <arg name="bridge" default="true"/>
  <arg name="bridge_manager" default="fsw_bridge"/>
  <arg name="start_bridge_manager" default="true"/>
  <arg name="set_flight_mode" default="false"/>            <!-- the robot's operator sets the flight mode -->
  <!-- Algorithm tests without FSW below (the simulator's ideal actuator): command from the start, and read the
       simulator's ground-truth wrench. Never on the robot. -->
  <arg name="wait_for_handover" default="true"/>
  <arg name="applied_wrench" default="rattle/applied_wrench"/>
  <!-- Where RATTLE's nodelets read FSW's navigation state (rattle faults puts a relay in between). -->
  <arg name="ekf_topic" default="gnc/ekf"/>
  <arg name="obstacles_topic" default="rattle/obstacles"/>  <!-- where the planners read the obstacle set -->
  <arg name="shutdown_delay" default="3"/>                 <!-- coordinator: sim seconds from DONE/FAULT to shutdown -->
  <!-- What loads each nodelet into its manager: nodelet's own client, which stays up for the run (the robot), or
       rattle_bringup's load_nodelet, which exits once loaded (the simulator: no process per nodelet on /clock). -->
  <arg name="loader_pkg" default="nodelet"/>
  <arg name="loader_type" default="nodelet"/>

  <arg name="llp_local" value="$(eval arg('llp_address') in ('localhost', '127.0.0.1', 'local'))"/>
  <arg name="mlp_local" value="$(eval arg('mlp_address') in ('localhost', '127.0.0.1', 'local'))"/>
  <machine if="$(arg llp_local)" name="rattle_llp" address="localhost"/>
  <machine unless="$(arg llp_local)" name="rattle_llp" address="$(arg llp_address)" user="$(arg user)"
           env-loader="$(arg llp_env)" timeout="10"/>
  <machine if="$(arg mlp_local)" name="rattle_mlp" address="localhost"/>
  <machine unless="$(arg mlp_local)" name="rattle_mlp" address="$(arg mlp_address)" user="$(arg user)"
           env-loader="$(arg mlp_env)" timeout="10"/>

  <include if="$(eval arg('bridge') and arg('llp'))" file="$(find rattle_fsw_bridge)/launch/bridge.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="manager" value="$(arg bridge_manager)"/>
    <arg name="start_manager" value="$(arg start_bridge_manager)"/>
    <arg name="machine" value="rattle_llp"/>
    <arg name="set_flight_mode" value="$(arg set_flight_mode)"/>
    <arg name="loader_pkg" value="$(arg loader_pkg)"/>
    <arg name="loader_type" value="$(arg loader_type)"/>
  </include>

  <group if="$(arg llp)" ns="/$(arg ns)">
    <node if="$(arg start_llp_manager)" machine="rattle_llp" pkg="nodelet" type="nodelet" name="$(arg llp_manager)"
          args="manager" output="screen"/>

    <node machine="rattle_llp" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="estimator" output="screen"
          args="load rattle_estimator/Estimator $(arg llp_manager) --no-bond">
      <remap from="gnc/ekf" to="$(arg ekf_topic)"/>
      <remap from="rattle/applied_wrench" to="$(arg applied_wrench)"/>
      <param name="wrench_reference" value="$(eval 'origin' if arg('applied_wrench').endswith('sim/applied_wrench') else 'com')"/>
      <param name="scenario" value="$(arg scenario)"/>
      <rosparam command="load" file="$(find rattle_estimator)/config/estimator.yaml"/>
    </node>
    <node machine="rattle_llp" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="control" output="screen"
          args="load rattle_control/Control $(arg llp_manager) --no-bond">
      <remap from="gnc/ekf" to="$(arg ekf_topic)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="wait_for_handover" value="$(arg wait_for_handover)"/>
    </node>
  </group>
  <group if="$(arg mlp)" ns="/$(arg ns)">
    <node if="$(arg start_mlp_manager)" machine="rattle_mlp" pkg="nodelet" type="nodelet" name="$(arg mlp_manager)"
          args="manager" output="screen" required="$(arg mlp_required)"/>
    <node machine="rattle_mlp" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="global_planner" output="screen"
          args="load rattle_planner/GlobalPlanner $(arg mlp_manager) --no-bond">
      <remap from="gnc/ekf" to="$(arg ekf_topic)"/>
      <remap from="rattle/obstacles" to="$(arg obstacles_topic)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="wait_for_handover" value="$(arg wait_for_handover)"/>
      <rosparam command="load" file="$(find rattle_planner)/config/global_planner.yaml"/>
    </node>
    <node machine="rattle_mlp" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="local_planner" output="screen"
          args="load rattle_planner/LocalPlanner $(arg mlp_manager) --no-bond">
      <remap from="gnc/ekf" to="$(arg ekf_topic)"/>
      <remap from="rattle/obstacles" to="$(arg obstacles_topic)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="info_aware" value="$(arg info_aware)"/>
      <rosparam command="load" file="$(find rattle_planner)/config/local_planner.yaml"/>
    </node>
    <node machine="rattle_mlp" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="coordinator" output="screen"
          args="load rattle_planner/Coordinator $(arg mlp_manager) --no-bond">
      <remap from="gnc/ekf" to="$(arg ekf_topic)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
      <param name="shutdown_delay" value="$(arg shutdown_delay)"/>
      <param name="wait_for_handover" value="$(arg wait_for_handover)"/>
    </node>
  </group>
</launch>
