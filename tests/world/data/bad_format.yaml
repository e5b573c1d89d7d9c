# Not a vrpc map (a ROS map_server file): one error, the format (nothing else about it is
# checked).
image: lab.pgm
format: ros
