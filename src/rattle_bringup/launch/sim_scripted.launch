<launch>
  <!-- The simulator on a scenario, driven by the scripted wrench profile (what `make demo` runs until
       the planners exist). roslaunch launch/sim_scripted.launch [scenario:=...] [rviz:=true] [record:=true] -->
  <arg name="scenario" default="$(dirname)/../scenarios/iss_default.yaml"/>
  <arg name="ns" default=""/>
  <arg name="real_time_factor" default="0"/>
  <arg name="seed" default="-1"/>
  <arg name="stop_time" default="80"/>
  <arg name="start_delay" default="2"/>  <!-- wall seconds for the recorder to connect before stepping -->
  <arg name="profile" default="$(find astrobee_sim_lite)/config/demo_profile.yaml"/>
  <arg name="rviz" default="false"/>
  <arg name="estimator" default="true"/>   <!-- run the parameter estimator on the sim's outputs -->
  <!-- The estimator's wrench: the FSW bridge's inverse FAM of hw/pmc/command (actuator: fam), or the sim's
       truth for the ideal actuator (sim/applied_wrench). -->
  <arg name="applied_wrench" default="rattle/applied_wrench"/>
  <arg name="record" default="false"/>
  <arg name="bag" default="$(env PWD)/run.bag"/>

  <include file="$(find astrobee_sim_lite)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="stop_time" value="$(arg stop_time)"/>
    <arg name="start_delay" value="$(arg start_delay)"/>
    <arg name="wait_for_subscribers" value="$(eval (1 if arg('record') else 0) + (1 if arg('estimator') else 0))"/>
    <arg name="wait_for_truth_subscribers" value="$(eval (1 if arg('record') else 0) + (1 if arg('estimator') and arg('applied_wrench') == 'sim/applied_wrench' else 0))"/>
    <arg name="scripted" value="true"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>

  <include if="$(eval arg('estimator') and arg('applied_wrench') != 'sim/applied_wrench')"
           file="$(find rattle_fsw_bridge)/launch/bridge.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="manager" value="rattle_manager"/>
    <arg name="handover" value="false"/>   <!-- the scripted wrench flies; nothing to hand over -->
    <arg name="inertia_relay" value="false"/>
  </include>
  <include if="$(arg estimator)" file="$(find rattle_estimator)/launch/estimator.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="applied_wrench" value="$(arg applied_wrench)"/>
  </include>

  <!-- rattle_record, as iss_rattle.launch: rosbag record's 100-message queues drop messages under load. -->
  <node if="$(arg record)" pkg="rattle_bringup" type="rattle_record" name="record" output="log">
    <param name="bag" value="$(arg bag)"/>
    <rosparam param="topics" subst_value="true">
      [/clock, /tf, /diagnostics,
       $(arg ns)/gnc/ekf, $(arg ns)/gnc/ctl/command, $(arg ns)/loc/truth/pose, $(arg ns)/loc/truth/twist,
       $(arg ns)/hw/imu, $(arg ns)/sim/applied_wrench, $(arg ns)/hw/pmc/command, $(arg ns)/hw/pmc/state,
       $(arg ns)/hw/pmc/telemetry, $(arg ns)/mob/flight_mode, $(arg ns)/rattle/obstacles, $(arg ns)/loc/truth/obstacles,
       $(arg ns)/rattle/param_est, $(arg ns)/rattle/com_est, $(arg ns)/rattle/calibration, $(arg ns)/mob/inertia, $(arg ns)/mob/inertia_est, $(arg ns)/rattle/applied_wrench]
    </rosparam>
  </node>
</launch>
