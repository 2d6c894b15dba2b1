# Invalid on purpose: the simulator must refuse it and say which key is wrong.
name: bad_for_rostest
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
robot: {truth: {mass: -1.0}}
