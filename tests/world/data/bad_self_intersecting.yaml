# A bow-tie region and a region folding back on itself.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
regions:
  - name: A
    polygon: [[0, 0], [4, 4], [4, 0], [0, 4]]
  - name: B
    polygon: [[5, 1], [9, 1], [7, 1], [7, 3]]
start: {x: 2, y: 6}
