# Estimator overrides (the scenario supplies the prior and the measurement/process noise).
# Any field of rattle_estimator::EstimatorSettings can be set here; see the package README.
publish_rate: 20.0           # rattle/param_est and mob/inertia [Hz of stamp time]
theta_random_walk: 1.0e-10   # random walk of theta [units^2/s]
detect_model_change: true
change_window: 125           # innovations in the model-change test window (2 s at 62.5 Hz)
change_threshold: 200.0       # chi-square(1) on a window mean; 60 fired without a change in 1 of 20 ISS runs (not at 200); a 4 kg grasp gives ~10^4
