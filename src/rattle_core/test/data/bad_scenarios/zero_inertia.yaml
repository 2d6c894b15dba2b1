# expect: robot.truth.inertia[1]
name: t
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
robot: {truth: {inertia: [0.15, 0.0, 0.16]}}
