# Estimator overrides (the scenario supplies the prior and the measurement/process noise).
# Any field of rattle_estimator::EstimatorSettings can be set here; see the package README.
publish_rate: 20.0           # rattle/param_est and mob/inertia [Hz of stamp time]
theta_random_walk: 1.0e-10   # random walk of theta [units^2/s]
detect_model_change: true
change_window: 125           # innovations in the model-change test window (2 s at 62.5 Hz)
change_threshold: 60.0
