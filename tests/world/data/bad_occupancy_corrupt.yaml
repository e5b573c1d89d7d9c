# A truncated PGM image.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
occupancy: {image: truncated.pgm, resolution: 0.1, origin: [0, 0]}
start: {x: 2, y: 2}
