# expect: start.position
name: t
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
obstacles:
  - {name: crate, center: [10.9, -9.4, 4.8], semi_axes: [0.1, 0.1, 0.1]}
