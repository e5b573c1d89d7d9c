#include "runtime/executive/shield.h"

#include <cmath>

namespace vrpc::executive {

using world::Point;

namespace {

/// Replays the pieces of a→b on `states` from letter `current`: the first
/// completion of a piece that no live run can take, if any.
std::optional<ShieldHit> replay(const Product& product, const LabelField& field,
                                std::vector<State> states, Letter current, Point a, Point b) {
  Letter last = current;
  for (const LabelField::Piece& piece : field.pieces(a, b)) {
    std::optional<Letter> bad;
    for_each_completion(piece.label, [&](Letter l) {
      if (l == last || product.keeps_alive(states, l)) return true;
      bad = l;
      return false;
    });
    if (bad) return ShieldHit{*bad, world::lerp(a, b, piece.t)};
    if (piece.label.may != last) {
      states = product.successors(states, piece.label.may);
      last = piece.label.may;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<ShieldHit> shield_check(const Product& product, const LabelField& field,
                                      const std::vector<State>& states, Letter current, Point x,
                                      Point v, double dt, const backends::MotionEnvelope& env) {
  const double speed = world::norm(v);
  const double brake = env.brake > 1e-6 ? env.brake : 1e-6;
  const double reach = speed * dt + speed * speed / (2 * brake);
  // Standing still (or turning in place): the margin around the robot.
  Point u{1, 0};
  if (speed > 1e-9) u = (1.0 / speed) * v;
  const Point n{-u.y, u.x};
  // The capsule of radius `margin` around the segment x .. x + reach u, by
  // five lines through it: the axis, extended by the margin at both ends;
  // the two sides at the full margin, as long as the segment; and two at
  // margin / sqrt(2), extended by as much (so the outline is an octagon
  // inscribed in the capsule: no corner reaches further than the margin).
  const double m = env.margin;
  if (auto hit = replay(product, field, states, current, x, x + (reach + m) * u)) return hit;
  if (m > 0) {
    if (auto hit = replay(product, field, states, current, x, x - m * u)) return hit;
    const double d = m / std::sqrt(2.0);
    for (double side : {-1.0, 1.0}) {
      const Point full = (side * m) * n, diag = (side * d) * n;
      if (auto hit = replay(product, field, states, current, x + full, x + full + reach * u)) return hit;
      if (auto hit = replay(product, field, states, current, x + diag - d * u, x + diag + (reach + d) * u))
        return hit;
    }
  }
  return std::nullopt;
}

}  // namespace vrpc::executive
