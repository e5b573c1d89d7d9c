# vrpc_world: map loading, polygon geometry (CGAL), collision (FCL), labeling.
# CGAL and FCL headers stay inside compiler/world/polygon.cc and collision.cc.
find_package(yaml-cpp REQUIRED)
find_package(CGAL REQUIRED)
find_package(fcl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
vrpc_module(vrpc_world vrpc_ltl vrpc_common yaml-cpp CGAL::CGAL fcl Eigen3::Eigen)
