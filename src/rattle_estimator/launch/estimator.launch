<launch>
  <!-- The parameter estimator nodelet, into an existing manager (default: the sim's). -->
  <arg name="ns" default=""/>
  <arg name="manager" default="rattle_manager"/>
  <arg name="scenario" default=""/>   <!-- prior and noise; empty: built-in defaults -->
  <!-- The applied wrench the estimator reads as rattle/applied_wrench: the FSW bridge's inverse FAM on the
       robot; until that bridge exists, the simulator's ground truth sim/applied_wrench. -->
  <arg name="applied_wrench" default="sim/applied_wrench"/>
  <group ns="/$(arg ns)">
    <node pkg="nodelet" type="nodelet" name="estimator" output="screen"
          args="load rattle_estimator/Estimator $(arg manager) --no-bond">
      <remap from="rattle/applied_wrench" to="$(arg applied_wrench)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <rosparam command="load" file="$(find rattle_estimator)/config/estimator.yaml"/>
    </node>
  </group>
</launch>
