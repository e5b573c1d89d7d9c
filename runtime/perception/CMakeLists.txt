# vrpc_perception: boxes + depth -> points, DBSCAN (nanoflann k-d tree), hulls
# and centroids (PCL), cylinder occupancy, drift, tracking, world model; the
# darknet YOLO detector (OpenCV dnn) and its mAP evaluation.
# PCL and OpenCV headers stay inside a few .cc files (see README.md).
find_package(Eigen3 REQUIRED NO_MODULE)
# ConvexHull is instantiated in convex_hull.cc from PCL's template over qhull,
# not linked from pcl_surface (17 VTK libraries, ~30 ms of every vrpc start-up);
# its base class needs search, kdtree and octree.
find_package(PCL 1.13 REQUIRED COMPONENTS common search kdtree octree)
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)
find_package(PNG REQUIRED)
vrpc_module(vrpc_perception vrpc_common Eigen3::Eigen ${PCL_LIBRARIES} ${QHULL_R_LIBRARY})
get_target_property(_type vrpc_perception TYPE)
if(_type STREQUAL "STATIC_LIBRARY")
  target_include_directories(vrpc_perception PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(vrpc_perception PRIVATE ${PCL_DEFINITIONS})
  # Only yolo_detector.cc includes OpenCV, only image_file.cc libpng; users link them
  # (LINK_ONLY) but do not see their headers.
  target_link_libraries(vrpc_perception PRIVATE opencv_core opencv_imgproc opencv_dnn PNG::PNG)
endif()
