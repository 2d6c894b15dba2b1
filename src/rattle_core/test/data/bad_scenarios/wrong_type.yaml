# expect: duration_limit
name: t
duration_limit: abc
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
