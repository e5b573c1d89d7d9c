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
  const Point end = x + (reach + env.margin) * u;
  const Point start = x - env.margin * u;
  if (auto hit = replay(product, field, states, current, x, end)) return hit;
  if (env.margin > 0) {
    for (double side : {-1.0, 1.0}) {
      Point off = (side * env.margin) * n;
      if (auto hit = replay(product, field, states, current, start + off, end + off)) return hit;
    }
  }
  return std::nullopt;
}

}  // namespace vrpc::executive
