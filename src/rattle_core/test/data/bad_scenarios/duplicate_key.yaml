# expect: goal
name: t
goal: {position: [10.5, -7.8, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
