# Fault: an object that vanishes after being seen. The map's can b (12, 1)
# is in view from the corridor early in the run, then is taken away at
# t = 30 s, before the robot (visiting the nurse and the doctor first) gets
# to it. Another can, unknown to the map, stands in room A: the robot has
# to find the can missing and look for another one.
# Format: docs/SCENARIO.md.
format: vrpc-scenario
version: 1
name: hospital_vanish
map: ../../maps/hospital.yaml
seed: 4
time_limit: 900
instances:
  - {id: b, vanish: 30}
objects:
  - {id: c, class: can, position: [1.0, 4.0]}
