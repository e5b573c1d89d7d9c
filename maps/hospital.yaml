# Hospital of Qian et al., simulation 1: three rooms A, B, C off a corridor
# (the platform D). The nurse works in room A, the doctor is (prior) in room B,
# the trash can b stands in the corridor. Mission: specs/hospital.mission.
#
#   y=9 +-----------+-----------+-----------+
#       |  bed      |     desk  |   cabinet |
#       |     A     |     B     |     C     |
#       |  nurse    |  doctor   ]  door     |      room doors 1.2 m (clear 1.05 m)
#   y=3 +---] [-----+----] [----+----] [----+
#       |  start        D (corridor)   b    |
#   y=0 +-----------------------------------+
#      x=0         x=6         x=12        x=18
format: vrpc-map
version: 1
name: hospital
bounds: {min: [0, 0], max: [18, 9]}
wall_thickness: 0.15
walls:
  - line: [[0, 0], [18, 0], [18, 9], [0, 9], [0, 0]]     # outer walls
  - line: [[0, 3], [2.4, 3]]                              # corridor wall, door to A at x 2.4..3.6
  - line: [[3.6, 3], [8.4, 3]]                            # door to B at x 8.4..9.6
  - line: [[9.6, 3], [14.4, 3]]                           # door to C at x 14.4..15.6
  - line: [[15.6, 3], [18, 3]]
  - line: [[6, 3], [6, 9]]                                # A | B, no door
  - line: [[12, 3], [12, 5.4]]                            # B | C, door at y 5.4..6.6
  - line: [[12, 6.6], [12, 9]]
obstacles:
  - name: bed_a
    polygon: [[0.3, 7.5], [2.3, 7.5], [2.3, 8.7], [0.3, 8.7]]
  - name: desk_b
    polygon: [[9.8, 7.6], [11.6, 7.6], [11.6, 8.6], [9.8, 8.6]]
  - name: cabinet_c
    polygon: [[16.9, 7.0], [17.7, 7.0], [17.7, 8.7], [16.9, 8.7]]
  - name: bench_d
    polygon: [[5.0, 0.2], [7.0, 0.2], [7.0, 0.6], [5.0, 0.6]]
regions:
  - name: A
    polygon: [[0, 3], [6, 3], [6, 9], [0, 9]]
  - name: B
    polygon: [[6, 3], [12, 3], [12, 9], [6, 9]]
  - name: C
    polygon: [[12, 3], [18, 3], [18, 9], [12, 9]]
  - name: D
    polygon: [[0, 0], [18, 0], [18, 3], [0, 3]]
objects:
  - {class: nurse, id: nurse_1, position: [3.0, 6.0], radius: 1.0, movable: true}
  - {class: doctor, id: doctor_1, position: [9.0, 6.5], radius: 1.0, movable: true}
  - {class: can, id: b, position: [12.0, 1.0], radius: 0.8, movable: false}
robot:
  footprint_radius: 0.35
start: {name: start, x: 1.0, y: 1.5, yaw: 0.0}
