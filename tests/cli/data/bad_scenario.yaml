# A scenario with a misspelt instance id (golden case run_bad_scenario).
format: vrpc-scenario
version: 1
map: ../../../maps/hospital.yaml
instances:
  - {id: doktor_1, position: [15.0, 6.0]}
