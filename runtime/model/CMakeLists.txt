# vrpc_model: the Unitree A1 description and its URDF / MJCF generators (README.md).
find_package(urdfdom REQUIRED)
find_package(mujoco REQUIRED)
vrpc_module(vrpc_model vrpc_common ${urdfdom_LIBRARIES} mujoco::mujoco)
target_include_directories(vrpc_model PUBLIC ${urdfdom_INCLUDE_DIRS})
