#include "runtime/executive/plan_step.h"

namespace vrpc::executive {

std::string to_string(StepTarget::Kind k) {
  switch (k) {
    case StepTarget::Kind::kInstance:
      return "instance";
    case StepTarget::Kind::kRegion:
      return "region";
    case StepTarget::Kind::kExplore:
      return "explore";
    case StepTarget::Kind::kPoint:
      return "point";
  }
  return "point";
}

}  // namespace vrpc::executive
