# Large hospital of Qian et al., simulation 2: wards on two levels joined by a
# flight of stairs. Level 0: corridor D and wards A, B, C; level 1 (drawn north
# of level 0, separated by the wall at y = 9): hall H and wards E, J. The stairs
# (x 20..23, y 3..9) climb 1.5 m northwards from the corridor to the hall; the
# runtime walks them with the static gait. Patients rest in wards B and E.
#
#  y=16 +-----------------+-----------+-----------+-------------------------+
#       |/////////////////|           |           |                         |
#       |//// solid ///// |     J     ]     E     ]          H (hall)       |  level 1
#       |/////////////////|           | patient_2 |                         |
#  y=9  +-----------------+-----------+-----------+----+ ^^^ +--------------+
#       |     A     |     B     |     C     |/////|stairs|//// service ////|
#       |  nurse    | patient_1 |  doctor   |/////| up   |//////////////////|  level 0
#  y=3  +---] [-----+----] [----+----] [----+-----+      +------------------+
#       |  start                  D (corridor)                  can_1       |
#  y=0  +-------------------------------------------------------------------+
#      x=0         x=6         x=12        x=18  x=20  x=23                x=30
format: vrpc-map
version: 1
name: hospital_large
bounds: {min: [0, 0], max: [30, 16]}
wall_thickness: 0.15
walls:
  - line: [[0, 0], [30, 0], [30, 16], [0, 16], [0, 0]]    # outer walls
  - line: [[0, 3], [2.4, 3]]                               # corridor wall; ward doors 1.2 m
  - line: [[3.6, 3], [8.4, 3]]
  - line: [[9.6, 3], [14.4, 3]]
  - line: [[15.6, 3], [18, 3]]
  - line: [[6, 3], [6, 9]]                                 # A | B
  - line: [[12, 3], [12, 9]]                               # B | C
  - line: [[0, 9], [20, 9]]                                # level 0 wards | level 1 wards
  - line: [[12, 9], [12, 12.4]]                            # J | E, door at y 12.4..13.6
  - line: [[12, 13.6], [12, 16]]
  - line: [[18, 9], [18, 12.4]]                            # E | H, door at y 12.4..13.6
  - line: [[18, 13.6], [18, 16]]
  - line: [[23, 9], [30, 9]]                               # hall south wall east of the stairs
obstacles:
  - name: solid_nw                                          # no floor there on level 1
    polygon: [[0, 9], [6, 9], [6, 16], [0, 16]]
  - name: lift_shaft                                        # west of the stairs
    polygon: [[18, 3], [20, 3], [20, 9], [18, 9]]
  - name: service_block                                     # east of the stairs
    polygon: [[23, 3], [30, 3], [30, 9], [23, 9]]
  - name: bed_b
    polygon: [[10.2, 7.2], [11.8, 7.2], [11.8, 8.8], [10.2, 8.8]]
  - name: bed_e
    polygon: [[16.2, 14.0], [17.8, 14.0], [17.8, 15.8], [16.2, 15.8]]
regions:
  - {name: A, level: 0, polygon: [[0, 3], [6, 3], [6, 9], [0, 9]]}
  - {name: B, level: 0, polygon: [[6, 3], [12, 3], [12, 9], [6, 9]]}
  - {name: C, level: 0, polygon: [[12, 3], [18, 3], [18, 9], [12, 9]]}
  - {name: D, level: 0, polygon: [[0, 0], [30, 0], [30, 3], [0, 3]]}
  - {name: E, level: 1, polygon: [[12, 9], [18, 9], [18, 16], [12, 16]]}
  - {name: J, level: 1, polygon: [[6, 9], [12, 9], [12, 16], [6, 16]]}
  - {name: H, level: 1, polygon: [[18, 9], [30, 9], [30, 16], [18, 16]]}
terrain:
  - kind: stairs
    name: stairs_1
    polygon: [[20, 3], [23, 3], [23, 9], [20, 9]]
    levels: [0, 1]
    rise: 1.5
    step_height: 0.15
    up_yaw: 1.5708                                          # climbing northwards (+y)
objects:
  - {class: nurse, id: nurse_1, position: [3.0, 6.5], radius: 1.0, movable: true}
  - {class: patient, id: patient_1, position: [9.5, 7.8], radius: 1.0, movable: false}
  - {class: doctor, id: doctor_1, position: [15.0, 6.5], radius: 1.0, movable: true}
  - {class: patient, id: patient_2, position: [15.0, 14.5], radius: 1.0, movable: false}
  - {class: doctor, id: doctor_2, position: [24.0, 13.0], radius: 1.0, movable: true}
  - {class: can, id: can_1, position: [27.0, 1.0], radius: 0.8, movable: false}
robot:
  footprint_radius: 0.35
start: {name: start, x: 1.5, y: 1.5, yaw: 0.0}
