<launch>
  <!-- The parameter estimator nodelet, into an existing manager (default: the sim's). -->
  <arg name="ns" default=""/>
  <arg name="manager" default="rattle_manager"/>
  <arg name="scenario" default=""/>   <!-- prior and noise; empty: built-in defaults -->
  <group ns="/$(arg ns)">
    <node pkg="nodelet" type="nodelet" name="estimator" output="screen"
          args="load rattle_estimator/Estimator $(arg manager) --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
      <rosparam command="load" file="$(find rattle_estimator)/config/estimator.yaml"/>
    </node>
  </group>
</launch>
