# Scripted wrench for the demo and for excitation tests: rows of
# [t_start, t_end, Fx, Fy, Fz, tx, ty, tz] in s, N and N m, body frame; overlapping rows add.
# Translates toward the goal side of the module and back a little, and slews about each axis.
rate: 62.5
segments:
  - [1.0, 11.0,   0.00,  0.06,  0.00,   0.0,    0.0,    0.0]
  - [21.0, 31.0,  0.00, -0.06,  0.00,   0.0,    0.0,    0.0]
  - [32.0, 37.0,  0.00,  0.00,  0.00,   0.004,  0.0,    0.0]
  - [37.0, 42.0,  0.00,  0.00,  0.00,  -0.004,  0.0,    0.0]
  - [42.0, 47.0,  0.00,  0.00,  0.00,   0.0,    0.004,  0.0]
  - [47.0, 52.0,  0.00,  0.00,  0.00,   0.0,   -0.004,  0.0]
  - [52.0, 57.0,  0.00,  0.00,  0.00,   0.0,    0.0,    0.004]
  - [57.0, 62.0,  0.00,  0.00,  0.00,   0.0,    0.0,   -0.004]
  - [62.0, 66.0,  0.03,  0.00,  0.02,   0.0,    0.0,    0.0]
  - [66.0, 70.0, -0.03,  0.00, -0.02,   0.0,    0.0,    0.0]
