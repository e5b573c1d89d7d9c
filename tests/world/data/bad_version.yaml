# A future version: nothing else is read.
format: vrpc-map
version: 2
bounds: {min: [0, 0], max: [10, 8]}
gizmos: 3
start: {x: 2, y: 2}
