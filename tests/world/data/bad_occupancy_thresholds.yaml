# A rotated origin, thresholds out of order, a mode vrpc does not read.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
occupancy:
  image: nothing_here.pgm
  resolution: 0.05
  origin: [0, 0, 0.3]
  free_thresh: 0.7
  occupied_thresh: 0.6
  mode: scale
start: {x: 2, y: 2}
