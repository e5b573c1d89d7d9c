# Fault: a poor detector and depth camera over the paper's hospital world
# (doctor in C, can a below C's door): 30 % misses, a false positive in one
# frame of ten, 4 px box jitter, 3 cm depth noise.
# Format: docs/SCENARIO.md.
format: vrpc-scenario
version: 1
name: hospital_noisy
map: ../../maps/hospital.yaml
seed: 11
time_limit: 900
camera: {depth_noise: 0.03}
detector: {miss_rate: 0.3, false_positive_rate: 0.1, box_jitter: 4}
instances:
  - {id: doctor_1, position: [15.0, 6.0]}
objects:
  - {id: a, class: can, position: [14.8, 1.0]}
