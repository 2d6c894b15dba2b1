# Estimator overrides: none. The shipped, tuned values are the defaults of
# rattle_estimator::EstimatorNodeSettings / EstimatorSettings (settings.h) and the scenario gives the
# prior and the noise; put a deliberate override here, with a comment saying why.
