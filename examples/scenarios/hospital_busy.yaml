# The hospital of maps/hospital.yaml with two people walking the corridor D
# (class `person`: the detector reports them, the mission does not ask for
# them): one walks the corridor's length back and forth, pausing at the
# ends; the other starts later, faster, the other way, and rests at the
# door of room B. Everything else is where the map says.
# Format: docs/SCENARIO.md.
format: vrpc-scenario
version: 1
name: hospital_busy
map: ../../maps/hospital.yaml
seed: 7
time_limit: 900
objects:
  - id: walker_1
    class: person
    position: [3.0, 2.2]
    route:
      waypoints: [{at: [16.0, 2.2], pause: 2.0}, {at: [3.0, 2.2], pause: 2.0}]
      speed: 0.8
      mode: loop
  - id: walker_2
    class: person
    position: [16.5, 1.5]
    colour: [220, 60, 60]
    route:
      waypoints: [[9.0, 1.5], {at: [9.0, 2.4], pause: 10.0}, [2.0, 1.5], [16.5, 1.5]]
      speed: 1.2
      mode: loop
      start: 5.0
