# A region reaching past the bounds (warning), a region and an object wholly
# outside (errors), the start footprint crossing the bounds (error).
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
regions:
  - name: A
    polygon: [[-1, 0], [4, 0], [4, 4], [-1, 4]]
  - name: B
    polygon: [[11, 0], [14, 0], [14, 4], [11, 4]]
objects:
  - {class: can, id: can_1, position: [12, 2]}
start: {x: 0.2, y: 2}
