# Carets line up after multi-byte characters.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
regions:
  - {name: räum, polygon: [[0, 0], [4, 0], [4, 4]]}
objects:
  - {id: café_1, class: can, position: [1, 1], radius: -1}
start: {x: 2, y: 2}
