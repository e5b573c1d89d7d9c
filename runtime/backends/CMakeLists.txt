# vrpc_backends: the Backend interface, the kinematic mission simulator
# (scenario files, simulated RGB-D camera and detector), the MuJoCo A1, its
# camera rendered offscreen with OSMesa (mujoco_camera.cc is the only file
# with OpenGL headers) and the detector's data set generator.
find_package(yaml-cpp REQUIRED)
find_package(mujoco REQUIRED)
# OSMesa is loaded at run time by mujoco_camera.cc (dlopen, when a camera is
# made), not linked: only checked for here.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
vrpc_module(vrpc_backends vrpc_world vrpc_perception vrpc_control vrpc_model yaml-cpp mujoco::mujoco
            ${CMAKE_DL_LIBS})
target_compile_definitions(
  vrpc_backends PRIVATE VRPC_DETECTOR_MODEL_DIR="${PROJECT_SOURCE_DIR}/runtime/perception/models")
