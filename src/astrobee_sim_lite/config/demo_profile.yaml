# Scripted wrench for the demo: rows of [t_start, t_end, Fx, Fy, Fz, tx, ty, tz] in s, N and N m,
# body frame; overlapping rows add. From the default start it sidesteps +x to clear wall_a, crosses
# the module along +y past the wall, stops, then slews about each body axis and back.
rate: 62.5
segments:
  - [1.0,   8.0,   0.04,  0.00,  0.00,   0.0,    0.0,    0.0]
  - [8.0,  15.0,  -0.04,  0.00,  0.00,   0.0,    0.0,    0.0]
  - [16.0, 26.0,   0.00,  0.06,  0.00,   0.0,    0.0,    0.0]
  - [36.0, 46.0,   0.00, -0.06,  0.00,   0.0,    0.0,    0.0]
  - [47.0, 52.0,   0.00,  0.00,  0.00,   0.004,  0.0,    0.0]
  - [52.0, 57.0,   0.00,  0.00,  0.00,  -0.004,  0.0,    0.0]
  - [57.0, 62.0,   0.00,  0.00,  0.00,   0.0,    0.004,  0.0]
  - [62.0, 67.0,   0.00,  0.00,  0.00,   0.0,   -0.004,  0.0]
  - [67.0, 72.0,   0.00,  0.00,  0.00,   0.0,    0.0,    0.004]
  - [72.0, 77.0,   0.00,  0.00,  0.00,   0.0,    0.0,   -0.004]
