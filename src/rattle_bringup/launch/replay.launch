<launch>
  <!-- A recorded run through the parameter estimator again, with plots (README, "Replay"; docs/running.md, "Replaying a bag"):
       roslaunch launch/replay.launch bag:=/abs/DIR/run.bag scenario:=/abs/DIR/scenario.yaml [out:=DIR/replay]
       replay_plotter plays (rosbag play, once the estimator publishes to it and every played topic has a
       subscriber) only what the robot records (gnc/ekf, hw/pmc/command, hw/pmc/telemetry, mob/flight_mode,
       mob/inertia) with the bag's clock; the FSW bridge's inverse FAM turns the PMC commands (and the impeller speeds told in telemetry) into the applied wrench, as
       in the live run, and a fresh estimator nodelet estimates theta again, and once the estimate stamped like the last
       recorded one has come (or none for 10 s) replay_plotter writes
       replay_estimate.json (final estimate, and its difference to the one recorded in the bag) and
       replay_estimates.png into `out`. The estimator uses message stamps only, so the replay
       reproduces the recorded estimate whatever the play rate. (`rattle replay BAG` does the same
       offline, without a master.) -->
  <arg name="bag"/>
  <arg name="scenario" default=""/>           <!-- prior and noise of the run (rattle run copies it next to the bag) -->
  <arg name="ns" default=""/>
  <arg name="robot_config" default=""/>       <!-- FSW's robot config (astrobee/config/robots/NAME.config): its nozzle trims -->
  <arg name="out" default="$(env PWD)/replay"/>
  <arg name="rate" default="10"/>             <!-- rosbag play rate -->
  <param name="/use_sim_time" value="true"/>

  <group ns="/$(arg ns)">
    <node pkg="nodelet" type="nodelet" name="replay_manager" args="manager" output="screen"/>
    <!-- the nozzle trims: FSW's robot config (a bag from the robot), else the run's scenario's fsw.robot_config -->
    <node pkg="nodelet" type="nodelet" name="inverse_fam" output="screen"
          args="load rattle_fsw_bridge/InverseFam replay_manager --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
      <param name="robot_config" value="$(arg robot_config)" if="$(eval arg('robot_config') != '')"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="estimator" output="screen"
          args="load rattle_estimator/Estimator replay_manager --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
      <rosparam command="load" file="$(find rattle_estimator)/config/estimator.yaml"/>
    </node>
    <node pkg="rattle_estimator" type="replay_plotter.py" name="replay_plotter" output="screen" required="true">
      <param name="bag" value="$(arg bag)"/>
      <param name="out" value="$(arg out)"/>
      <param name="rate" value="$(arg rate)"/>
      <!-- the bag's names of the robot's own topics -->
      <rosparam param="topics" subst_value="true">[$(arg ns)/gnc/ekf, $(arg ns)/hw/pmc/command, $(arg ns)/hw/pmc/telemetry, $(arg ns)/mob/flight_mode, $(arg ns)/mob/inertia]</rosparam>
    </node>
  </group>
</launch>
