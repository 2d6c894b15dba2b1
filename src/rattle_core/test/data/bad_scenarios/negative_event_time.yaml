# expect: events[0].t
name: t
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
events:
  - {t: -1, type: attach_payload, mass: 4, inertia: [0.05, 0.05, 0.05]}
