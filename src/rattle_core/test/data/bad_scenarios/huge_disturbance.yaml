# expect: noise.process[2]
name: t
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
noise: {process: [0.002, 0.002, 18446744073709551617, 0.0002, 0.0002, 0.0002]}
