# Loads, with named warnings: a can on a table, a bottle in a closed cupboard.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
walls:
  - line: [[6.5, 6.5], [8.5, 6.5], [8.5, 7.0], [6.5, 7.0], [6.5, 6.5]]
    thickness: 0.1
obstacles:
  - name: table
    polygon: [[1, 5], [3, 5], [3, 6], [1, 6]]
regions:
  - name: A
    polygon: [[0, 0], [10, 0], [10, 9], [0, 9]]
objects:
  - {class: can, id: can_1, position: [2, 5.5], radius: 1.0}
  - {class: water, id: water_1, position: [7.5, 6.75], radius: 0.5}
start: {x: 2, y: 2}
