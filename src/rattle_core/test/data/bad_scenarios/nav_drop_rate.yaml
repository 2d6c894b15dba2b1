# expect: nav.drop_rate
name: t
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
nav: {drop_rate: 1.5}
