# vrpc_backends: the Backend interface, the kinematic mission simulator
# (scenario files, simulated RGB-D camera and detector), the MuJoCo A1.
find_package(yaml-cpp REQUIRED)
find_package(mujoco REQUIRED)
vrpc_module(vrpc_backends vrpc_world vrpc_perception vrpc_control vrpc_model yaml-cpp mujoco::mujoco)
