<launch>
  <!-- The whole RATTLE stack on an ISS scenario, in one nodelet manager by default (Astrobee style):
       sim, parameter estimator, tube MPC, global planner, information-aware local planner,
       coordinator.
       roslaunch launch/iss_rattle.launch [scenario:=...] [info_aware:=false] [real_time_factor:=5]
                 [rviz:=true] [record:=true bag:=/abs/run.bag] [ns:=queen]
       Machines: the low-level parts (sim, estimator, controller) run on `llp`, the planners and the
       coordinator on `mlp`, as on Astrobee's processors. Both default to this host; to split them,
       set llp_address / mlp_address and separate_managers:=true (each host then has a manager). -->
  <arg name="scenario" default="$(dirname)/../scenarios/iss_default.yaml"/>
  <arg name="ns" default=""/>
  <arg name="info_aware" default="true"/>
  <arg name="real_time_factor" default="0"/>   <!-- > 0 overrides the scenario's -->
  <arg name="seed" default="-1"/>              <!-- >= 0 overrides the scenario's -->
  <arg name="stop_time" default="0"/>          <!-- > 0: stop the sim (and ROS) at this sim time [s] -->
  <arg name="shutdown_when_finished" default="false"/>  <!-- stop everything 3 s after DONE or FAULT -->
  <arg name="start_delay" default="2"/>        <!-- wall seconds for recorders to connect -->
  <arg name="lockstep" default="$(eval float(arg('real_time_factor')) > 1.0)"/>  <!-- faster than real time: wait for the controller -->
  <arg name="rviz" default="false"/>
  <arg name="record" default="false"/>
  <arg name="bag" default="$(env PWD)/run.bag"/>
  <arg name="manager" default="rattle_manager"/>
  <arg name="llp_address" default="localhost"/>
  <arg name="mlp_address" default="localhost"/>
  <arg name="separate_managers" default="false"/>
  <arg name="mlp_manager" value="$(eval arg('manager') + '_mlp' if arg('separate_managers') else arg('manager'))"/>

  <machine name="llp" address="$(arg llp_address)"/>
  <machine name="mlp" address="$(arg mlp_address)"/>

  <include file="$(find astrobee_sim_lite)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="stop_time" value="$(arg stop_time)"/>
    <arg name="start_delay" value="$(arg start_delay)"/>
    <arg name="wait_for_subscribers" value="$(eval 1 + (1 if arg('record') else 0))"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="viz" value="$(arg rviz)"/>
    <arg name="rviz" value="false"/>
    <!-- FSW's own controller would command gnc/ctl/command alongside RATTLE's in any flying mode; it stays
         out until the port kit hands control over through gnc/ctl/enable. -->
    <arg name="ctl" value="false"/>
  </include>

  <group ns="/$(arg ns)">
    <node if="$(arg separate_managers)" machine="mlp" pkg="nodelet" type="nodelet" name="$(arg mlp_manager)"
          args="manager" output="screen" required="true"/>

    <node machine="llp" pkg="nodelet" type="nodelet" name="estimator" output="screen"
          args="load rattle_estimator/Estimator $(arg manager) --no-bond">
      <!-- rattle/applied_wrench comes from the FSW bridge's inverse FAM; until it exists, the sim's truth. -->
      <remap from="rattle/applied_wrench" to="sim/applied_wrench"/>
      <param name="scenario" value="$(arg scenario)"/>
      <rosparam command="load" file="$(find rattle_estimator)/config/estimator.yaml"/>
    </node>
    <node machine="llp" pkg="nodelet" type="nodelet" name="control" output="screen"
          args="load rattle_control/Control $(arg manager) --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
    </node>
    <node machine="mlp" pkg="nodelet" type="nodelet" name="global_planner" output="screen"
          args="load rattle_planner/GlobalPlanner $(arg mlp_manager) --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
      <rosparam command="load" file="$(find rattle_planner)/config/global_planner.yaml"/>
    </node>
    <node machine="mlp" pkg="nodelet" type="nodelet" name="local_planner" output="screen"
          args="load rattle_planner/LocalPlanner $(arg mlp_manager) --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
      <param name="info_aware" value="$(arg info_aware)"/>
      <rosparam command="load" file="$(find rattle_planner)/config/local_planner.yaml"/>
    </node>
    <node machine="mlp" pkg="nodelet" type="nodelet" name="coordinator" output="screen"
          args="load rattle_planner/Coordinator $(arg mlp_manager) --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
      <param name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
    </node>
  </group>

  <!-- The operator's view: obstacles, robot, truth path (sim Viz), RRT tree and path (global planner),
       every global plan, the local plan, the tube and the goal (rattle_viz). -->
  <group if="$(arg rviz)" ns="/$(arg ns)">
    <node pkg="rattle_bringup" type="rattle_viz" name="rattle_viz" output="screen">
      <param name="scenario" value="$(arg scenario)"/>
    </node>
  </group>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find rattle_bringup)/rviz/rattle.rviz"/>

  <!-- rattle_record, not rosbag record: rosbag's 100-message subscriber queues drop messages when
       the machine is loaded at real_time_factor > 1, and a lossy bag does not replay to the same
       estimate. Writes bag.active, renamed to bag when it closes. -->
  <node if="$(arg record)" pkg="rattle_bringup" type="rattle_record" name="record" output="log">
    <param name="bag" value="$(arg bag)"/>
    <rosparam param="topics" subst_value="true">
      [/clock, /tf, /diagnostics,
       $(arg ns)/gnc/ekf, $(arg ns)/gnc/ctl/command, $(arg ns)/loc/truth/pose, $(arg ns)/loc/truth/twist,
       $(arg ns)/hw/imu, $(arg ns)/sim/applied_wrench, $(arg ns)/hw/pmc/command, $(arg ns)/hw/pmc/state,
       $(arg ns)/hw/pmc/telemetry, $(arg ns)/mob/flight_mode, $(arg ns)/rattle/obstacles,
       $(arg ns)/rattle/param_est, $(arg ns)/mob/inertia, $(arg ns)/rattle/global_plan,
       $(arg ns)/rattle/local_plan, $(arg ns)/rattle/info_weights, $(arg ns)/rattle/tube,
       $(arg ns)/rattle/status, $(arg ns)/rattle/global_plan/markers]
    </rosparam>
  </node>
</launch>
