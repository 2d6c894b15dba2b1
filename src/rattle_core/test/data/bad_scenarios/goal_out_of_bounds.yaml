# expect: goal.position
name: t
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.0, 4.8]}
