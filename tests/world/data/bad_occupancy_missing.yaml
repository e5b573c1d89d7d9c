# The image file does not exist.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
occupancy:
  image: nothing_here.pgm
  resolution: 0.05
  origin: [0, 0]
start: {x: 2, y: 2}
