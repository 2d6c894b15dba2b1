# expect: goal
name: t
start: {position: [10.9, -9.6, 4.8]}
