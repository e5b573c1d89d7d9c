# vrpc_control: gait scheduler, MPC (Ipopt), leg control, gait selection.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
vrpc_module(vrpc_control vrpc_common vrpc_model Eigen3::Eigen PkgConfig::IPOPT)
