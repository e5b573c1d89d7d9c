#include "runtime/model/xml_number.h"

#include <cassert>
#include <charconv>

namespace vrpc::model {

std::string xml_number(double x) {
  if (x == 0) return "0";  // also folds −0 into "0"
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  assert(ec == std::errc());
  return std::string(buf, end);
}

std::string xml_vec(const Vec3& v) {
  return xml_number(v[0]) + " " + xml_number(v[1]) + " " + xml_number(v[2]);
}

}  // namespace vrpc::model
