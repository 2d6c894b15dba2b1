# expect: fsw.inertia.com_offset
name: t
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
fsw: {inertia: {com_offset: [0.5, 0, 0]}}
