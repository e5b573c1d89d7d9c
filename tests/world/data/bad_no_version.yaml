# A vrpc map without its version: nothing else is read.
format: vrpc-map
name: room
bounds: {min: [0, 0], max: [4, 4]}
start: {x: 1, y: 1, yaw: 0}
