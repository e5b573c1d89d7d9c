// Shortest round-trip decimal text for numbers written into generated model files.
#pragma once

#include <string>

#include "runtime/model/a1_description.h"

namespace vrpc::model {

/// `x` as the shortest decimal that parses back to the same double ("0.1805", "-1e-05").
std::string xml_number(double x);

/// Three numbers separated by single spaces, as URDF and MJCF attributes want them.
std::string xml_vec(const Vec3& v);

}  // namespace vrpc::model
