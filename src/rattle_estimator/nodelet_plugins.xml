<library path="lib/librattle_estimator_nodelet">
  <class name="rattle_estimator/Estimator" type="rattle_estimator::EstimatorNodelet" base_class_type="nodelet::Nodelet">
    <description>Online EKF for mass and inertia: rattle/param_est and mob/inertia.</description>
  </class>
</library>
