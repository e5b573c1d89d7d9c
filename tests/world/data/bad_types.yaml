# Values of the wrong type or range.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
wall_thickness: -0.1
regions:
  - name: 2nd_room
    polygon: [[0, 0], [4, 0], [4, 4], [0, 4]]
  - name: G
    polygon: [[5, 0], [9, 0], [9, 4], [5, 4]]
  - name: C
    level: high
    polygon: [[5, 5], [9, 5], [9, 7], [5, 7]]
objects:
  - {class: can, id: c1, position: [1], radius: 1}
  - {class: can, id: c2, position: [1, 1], radius: big}
  - {class: can, id: c3, position: [1, 2], radius: 0.5, movable: maybe}
terrain:
  - {kind: stair, name: s1, polygon: [[1, 5], [2, 5], [2, 7], [1, 7]]}
robot: {footprint_radius: 0}
start: {x: two, y: 2}
