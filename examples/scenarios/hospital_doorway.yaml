# Fault: a person standing in a doorway. A visitor stands in the door of
# room B (x 8.4..9.6 at y = 3), where the doctor is (as the map says): the
# door is blocked (0.3 m either side of him, the A1 needs 0.7 m). The robot
# must go round through room C and the B|C door, or wait; after 60 s the
# visitor walks off down the corridor and the door is free again.
# Format: docs/SCENARIO.md.
format: vrpc-scenario
version: 1
name: hospital_doorway
map: ../../maps/hospital.yaml
seed: 3
time_limit: 600
objects:
  - id: visitor_1
    class: person
    position: [9.0, 3.0]
    route: {waypoints: [[9.0, 2.0], [4.0, 2.0]], speed: 0.8, mode: once, start: 60}
