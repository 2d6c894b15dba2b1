# expect: start.orientation
name: t
start: {position: [10.9, -9.6, 4.8], orientation: [0, 0, 1, 1]}
goal: {position: [10.5, -7.8, 4.8]}
