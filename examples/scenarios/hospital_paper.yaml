# The hospital demonstration of Qian et al. (simulation 1) as the world
# really is, over maps/hospital.yaml and specs/hospital.mission:
# - the doctor is not in room B, where the map says, but in room C: the gate
#   declines the doctor transition in B and the robot goes on to C;
# - a second can `a`, unknown to the map, stands in the corridor D below the
#   door of room C: on the way out of C (after the doctor, the mission's next
#   object is a can) it is closer than the map's can b at (12, 1), and the
#   greedy rule takes it;
# - the nurse is in room A, where the map says.
# Format: docs/SCENARIO.md.
format: vrpc-scenario
version: 1
name: hospital_paper
map: ../../maps/hospital.yaml
seed: 1
time_limit: 600
instances:
  - {id: nurse_1}                           # room A, as the map says
  - {id: doctor_1, position: [15.0, 6.0]}   # moved: room C, not room B
  - {id: b}                                 # the map's can, corridor (12, 1)
objects:
  - {id: a, class: can, position: [14.8, 1.0], colour: [40, 90, 200]}
