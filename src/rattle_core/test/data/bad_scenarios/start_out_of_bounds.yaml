# expect: start.position
name: t
start: {position: [12.0, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
