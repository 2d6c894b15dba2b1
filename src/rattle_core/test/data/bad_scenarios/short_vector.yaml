# expect: bounds.min
name: t
bounds: {min: [10.3, -9.8], max: [11.2, -7.5, 5.3]}
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
