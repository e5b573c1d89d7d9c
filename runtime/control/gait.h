// The two gaits of the paper and their parameters (ARCHITECTURE.md, "Gaits").
#pragma once

#include <array>
#include <string>

namespace vrpc::control {

/// Which gait the legs use.
enum class GaitKind {
  kTrot,  ///< dynamic: flat ground, moving people around
  kWalk,  ///< static: stairs, a resting person nearby
};

/// A periodic gait: duty factor, period, and each leg's phase offset, legs
/// ordered LF, LH, RH, RF (as runtime/model's A1Description).
struct GaitParams {
  double duty = 0.5;                       ///< ρ: fraction of the period a leg is in stance
  double period = 0.6;                     ///< T_gait, seconds
  std::array<double, 4> offsets{0, 0.5, 0, 0.5};  ///< phase offsets, fractions of the period
};

/// The paper's parameters of `kind`: trot ρ 0.5, T 0.6 s, [0, 0.5, 0, 0.5];
/// walk ρ 0.75, T 1.2 s, [0, 0.75, 0.25, 0.5].
inline GaitParams paper_gait(GaitKind kind) {
  if (kind == GaitKind::kWalk) return {0.75, 1.2, {0, 0.75, 0.25, 0.5}};
  return {0.5, 0.6, {0, 0.5, 0, 0.5}};
}

/// "trot" or "walk".
inline std::string to_string(GaitKind kind) {
  return kind == GaitKind::kWalk ? "walk" : "trot";
}

}  // namespace vrpc::control
