# expect: events[0].name
name: t
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
events:
  - {t: 10, type: remove_obstacle, name: ghost}
