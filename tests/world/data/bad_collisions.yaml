# An object inside a wall, the start pose touching a wall.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
walls:
  - line: [[5, 0], [5, 8]]
    thickness: 0.2
regions:
  - name: A
    polygon: [[0, 0], [5, 0], [5, 8], [0, 8]]
objects:
  - {class: can, id: can_1, position: [5.05, 3]}
start: {x: 4.7, y: 3, yaw: 0}
