# Loads, with warnings: room B is walled off from the start, and so is the
# doctor in it; the nurse stands in a corridor too narrow for the footprint.
format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [12, 6]}
walls:
  - line: [[6, 0], [6, 6]]          # no door between A and B
  - line: [[0, 3], [2.5, 3]]        # a 0.5 m slot at x 2.5..3.0 to the alcove
  - line: [[3.0, 3], [4, 3], [4, 6]]
regions:
  - {name: A, polygon: [[0, 0], [6, 0], [6, 6], [0, 6]]}
  - {name: B, polygon: [[6, 0], [12, 0], [12, 6], [6, 6]]}
objects:
  - {class: doctor, id: doctor_1, position: [9, 3]}
  - {class: nurse, id: nurse_1, position: [2, 5], radius: 0.8}
start: {x: 3, y: 1.5}
