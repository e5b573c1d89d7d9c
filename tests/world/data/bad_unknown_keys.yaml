# Misspelt keys: each an error with "did you mean", or the list of keys.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 8]}
regoins:
  - name: A
    polygon: [[0, 0], [4, 0], [4, 4], [0, 4]]
objects:
  - {class: doctor, id: d1, positon: [1, 1]}
  - {class: nurse, id: n1, position: [2, 2], colour: white}
start: {x: 2, y: 2, yaw: 0, heading: 1}
