# Not a vrpc map (a ROS map_server file), and missing version.
image: lab.pgm
format: ros
