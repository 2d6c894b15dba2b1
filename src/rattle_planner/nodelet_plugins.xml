<library path="lib/librattle_planner_nodelet">
  <class name="rattle_planner/GlobalPlanner" type="rattle_planner::GlobalPlannerNodelet" base_class_type="nodelet::Nodelet">
    <description>Kinodynamic RRT global planner (OMPL, Bullet): rattle/global_plan, replanning on obstacles, mass, request.</description>
  </class>
  <class name="rattle_planner/LocalPlanner" type="rattle_planner::LocalPlannerNodelet" base_class_type="nodelet::Nodelet">
    <description>Information-aware local planner (Ipopt NLP with the Fisher information, COVARWEIGHT): rattle/local_plan every T_l.</description>
  </class>
  <class name="rattle_planner/Coordinator" type="rattle_planner::CoordinatorNodelet" base_class_type="nodelet::Nodelet">
    <description>RATTLE's scenario state machine: rattle/status phase IDLE, GLOBAL_PLANNING, TRACKING, REPLANNING, DONE, FAULT.</description>
  </class>
</library>
