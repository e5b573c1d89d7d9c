// The shield: before each motion command, the executive bounds where the
// robot's footprint centre can get before it could be stopped again (the
// command held for one control period, then braking at the backend's
// deceleration, within the backend's tracking margin on either side) and
// refuses a command whose swept area could make it read a letter that leaves
// no live NBA run. A violation of the task by the robot's own motion is then
// impossible (given the envelope the backend declares); one the world causes
// (a person walking into the robot's interaction disc, an object put beside
// it) remains possible and is logged as caused by the world.
#pragma once

#include <optional>
#include <vector>

#include "runtime/backends/backend.h"
#include "runtime/executive/label_field.h"
#include "runtime/executive/product.h"

namespace vrpc::executive {

/// What the shield found wrong with a motion.
struct ShieldHit {
  Letter letter = 0;    ///< a letter the motion could read that no live run can take
  world::Point where;   ///< where along the swept path
};

/// Whether moving from `x` with world-frame planar velocity `v` for `dt`
/// seconds and then braking to rest (envelope.brake), anywhere within
/// envelope.margin of that straight path, could read a letter (any
/// completion of the believed labels: believed instances present or not)
/// that leaves none of `states` a live successor. `current` is the letter
/// read last. Letters are read along the path in order, advancing the states
/// on the expected letters. Returns the first such letter, or nothing when
/// the motion is safe.
std::optional<ShieldHit> shield_check(const Product& product, const LabelField& field,
                                      const std::vector<State>& states, Letter current,
                                      world::Point x, world::Point v, double dt,
                                      const backends::MotionEnvelope& envelope);

}  // namespace vrpc::executive
