<launch>
  <!-- The global planner nodelet, into an existing manager (default: the sim's). -->
  <arg name="ns" default=""/>
  <arg name="manager" default="rattle_manager"/>
  <arg name="scenario"/>
  <group ns="/$(arg ns)">
    <node pkg="nodelet" type="nodelet" name="global_planner" output="screen"
          args="load rattle_planner/GlobalPlanner $(arg manager) --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
      <rosparam command="load" file="$(find rattle_planner)/config/global_planner.yaml"/>
    </node>
  </group>
</launch>
