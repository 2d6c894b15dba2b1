<launch>
  <!-- The parameter estimator nodelet, into an existing manager (default: the sim's). -->
  <arg name="ns" default=""/>
  <arg name="manager" default="rattle_manager"/>
  <arg name="scenario" default=""/>   <!-- prior and noise; empty: built-in defaults -->
  <!-- The applied wrench the estimator reads as rattle/applied_wrench: the FSW bridge's inverse FAM (torque
       about the centre of mass); sim/applied_wrench, the simulator's ground truth (about the body origin),
       only for the ideal actuator, which has no PMC commands to invert. -->
  <arg name="applied_wrench" default="rattle/applied_wrench"/>
  <group ns="/$(arg ns)">
    <node pkg="nodelet" type="nodelet" name="estimator" output="screen"
          args="load rattle_estimator/Estimator $(arg manager) --no-bond">
      <remap from="rattle/applied_wrench" to="$(arg applied_wrench)"/>
      <param name="wrench_reference" value="$(eval 'origin' if arg('applied_wrench').endswith('sim/applied_wrench') else 'com')"/>
      <param name="scenario" value="$(arg scenario)"/>
      <rosparam command="load" file="$(find rattle_estimator)/config/estimator.yaml"/>
    </node>
  </group>
</launch>
