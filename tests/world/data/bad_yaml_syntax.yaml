# A flow sequence never closed.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
regions:
  - name: A
    polygon: [[0, 0], [4, 0], [4, 4]
start: {x: 2, y: 2}
