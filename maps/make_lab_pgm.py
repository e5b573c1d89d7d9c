#!/usr/bin/env python3
"""Writes maps/lab.pgm, the occupancy image of maps/lab.yaml, as ROS
map_server would save a SLAM map of the lab (P5, 0.05 m cells, origin
(-0.2, -0.2)): 0 = occupied, 254 = free, 205 = unknown (outside the walls).
The lab is drawn here in world coordinates; rerun after editing."""
import os

RES, OX, OY = 0.05, -0.2, -0.2
W, H = 208, 168  # covers x in [-0.2, 10.2], y in [-0.2, 8.2]

# Solid boxes (x0, y0, x1, y1) in metres.
SOLID = [
    (-0.1, -0.1, 10.1, 0.1), (-0.1, 7.9, 10.1, 8.1),    # south and north walls
    (-0.1, -0.1, 0.1, 8.1), (9.9, -0.1, 10.1, 8.1),     # west and east walls
    (4.95, 0.0, 5.05, 2.5),                              # partition between A and B
    (0.8, 6.6, 2.6, 7.6),                                # workbench (area D)
    (7.0, 7.1, 9.2, 7.7),                                # shelf (area C)
    (4.4, 4.4, 5.6, 5.0),                                # table in the middle
    (9.2, 0.6, 9.8, 2.0),                                # cabinet (area B)
    (3.0, 2.2, 3.1, 2.3), (3.4, 2.2, 3.5, 2.3),         # chair legs (area A)
    (3.0, 2.6, 3.1, 2.7), (3.4, 2.6, 3.5, 2.7),
]


def value(x, y):
    for (x0, y0, x1, y1) in SOLID:
        if x0 <= x <= x1 and y0 <= y <= y1:
            return 0
    if x < -0.1 or x > 10.1 or y < -0.1 or y > 8.1:
        return 205
    return 254


rows = []
for row in range(H):
    y = OY + (H - 1 - row + 0.5) * RES
    rows.append(bytes(value(OX + (col + 0.5) * RES, y) for col in range(W)))
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "lab.pgm")
with open(out, "wb") as f:
    f.write(b"P5\n# vrpc lab map, written by maps/make_lab_pgm.py\n%d %d\n255\n" % (W, H))
    f.write(b"".join(rows))
print("wrote", out)
