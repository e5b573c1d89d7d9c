# Duplicate region names, object ids and terrain names; a class that is a region.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
regions:
  - name: A
    polygon: [[0, 0], [4, 0], [4, 4], [0, 4]]
  - name: A
    polygon: [[5, 0], [9, 0], [9, 4], [5, 4]]
  - name: doctor
    polygon: [[5, 5], [9, 5], [9, 7], [5, 7]]
objects:
  - {class: nurse, id: p1, position: [1, 1]}
  - {class: nurse, id: p1, position: [2, 2]}
  - {class: doctor, id: d1, position: [3, 3]}
terrain:
  - {kind: stairs, name: s, polygon: [[1, 5], [2, 5], [2, 7], [1, 7]], levels: [0, 1], rise: 1}
  - {kind: stairs, name: s, polygon: [[3, 5], [4, 5], [4, 7], [3, 7]], levels: [0, 1], rise: 1}
  - {kind: stairs, name: t, polygon: [[3, 7], [4, 7], [4, 8], [3, 8]], levels: [0, 0], rise: 1}
start: {x: 2, y: 2}
