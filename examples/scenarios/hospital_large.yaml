# The large hospital (Qian et al., simulation 2) as the map says, over
# maps/hospital_large.yaml and specs/hospital_large.mission: along corridor D,
# up stairs_1 (15 steps of 10 cm in the MuJoCo scene) to the doctor in hall H,
# then to the resting patient in ward E. With `--backend mujoco` the robot
# trots along the corridor and the gait selector switches to walk at the stairs.
# Format: docs/SCENARIO.md.
format: vrpc-scenario
version: 1
name: hospital_large
map: ../../maps/hospital_large.yaml
seed: 1
time_limit: 600
