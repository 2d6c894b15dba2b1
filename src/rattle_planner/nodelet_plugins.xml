<library path="lib/librattle_planner_nodelet">
  <class name="rattle_planner/GlobalPlanner" type="rattle_planner::GlobalPlannerNodelet" base_class_type="nodelet::Nodelet">
    <description>Kinodynamic RRT global planner (OMPL, Bullet): rattle/global_plan, replanning on obstacles, mass, request.</description>
  </class>
</library>
