# A region polygon with 2 vertices, an obstacle with a repeated vertex.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
regions:
  - name: A
    polygon: [[0, 0], [4, 0], [4, 4], [0, 4]]
  - name: B
    polygon: [[5, 1], [9, 1]]
obstacles:
  - name: box
    polygon: [[6, 6], [7, 6], [7, 6], [6, 7]]
start: {x: 2, y: 2}
