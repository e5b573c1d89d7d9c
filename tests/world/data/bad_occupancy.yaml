# An occupancy image vrpc cannot use: a PNG.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
occupancy:
  image: lab.png
  resolution: 0.05
  origin: [0, 0, 0]
start: {x: 2, y: 2}
