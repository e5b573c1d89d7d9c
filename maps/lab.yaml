# The laboratory of Qian et al.'s real-robot experiment: four floor areas
# A-D, a water bottle, a school bag and a person. Walls and furniture come
# from a SLAM occupancy image (lab.pgm, ROS map_server format; regenerate
# with make_lab_pgm.py). The robot starts at the marked position "1".
# Mission: specs/lab.mission.
#
#   y=8 +-----------------------+-----------------------+
#       |  [workbench]          |   [   shelf   ]       |
#       |   D   bag             |   C       water       |
#   y=4 +- - - - - - - - - [table] - - - - - - - - - - -+   (areas are floor
#       |   A     :: chair      |   B    human   [cab]  |    marks, no walls)
#       | 1                     | partition y 0..2.5    |
#   y=0 +-----------------------+-----------------------+
#      x=0                     x=5                     x=10
format: vrpc-map
version: 1
name: lab
bounds: {min: [0, 0], max: [10, 8]}
occupancy:
  image: lab.pgm
  resolution: 0.05
  origin: [-0.2, -0.2, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: occupied
regions:
  - name: A
    polygon: [[0, 0], [5, 0], [5, 4], [0, 4]]
  - name: B
    polygon: [[5, 0], [10, 0], [10, 4], [5, 4]]
  - name: C
    polygon: [[5, 4], [10, 4], [10, 8], [5, 8]]
  - name: D
    polygon: [[0, 4], [5, 4], [5, 8], [0, 8]]
objects:
  - {class: water, id: water_1, position: [8.0, 5.6], radius: 0.6, movable: false}
  - {class: bag, id: bag_1, position: [2.0, 5.6], radius: 0.6, movable: false}
  - {class: human, id: human_1, position: [7.5, 2.0], radius: 1.0, movable: true}
robot:
  footprint_radius: 0.35
start: {name: "1", x: 1.0, y: 1.0, yaw: 0.0}
