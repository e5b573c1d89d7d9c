# The laboratory demonstration of Qian et al. (the real-robot experiment) as
# the world really is, over maps/lab.yaml and specs/lab.mission: neither the
# water nor the bag is where the map says (water in C, bag in D): both are
# in area A, in its west part behind the start position "1" (1, 1), out of
# the camera's view from the start and on the way north to C and D, so the
# robot finds C and D empty and exploration finds both in A. The person is
# in area B, where the map says.
# Format: docs/SCENARIO.md.
format: vrpc-scenario
version: 1
name: lab_paper
map: ../../maps/lab.yaml
seed: 1
time_limit: 600
instances:
  - {id: water_1, position: [0.5, 0.5]}    # moved: area A, not C
  - {id: bag_1, position: [0.5, 2.2]}      # moved: area A, not D
  - {id: human_1}                          # area B, as the map says
