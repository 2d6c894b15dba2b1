# expect: goal.position
name: t
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
obstacles:
  - {name: astronaut, center: [10.5, -7.8, 4.8], semi_axes: [0.2, 0.2, 0.4]}
