#include "runtime/control/gait_schedule.h"

#include <cassert>
#include <cmath>

namespace vrpc::control {

GaitSchedule::GaitSchedule(GaitKind kind) : kind_(kind), params_(paper_gait(kind)) {}

void GaitSchedule::request(GaitKind kind) {
  if (kind == kind_)
    pending_.reset();
  else
    pending_ = kind;
}

bool GaitSchedule::advance(double dt) {
  assert(dt >= 0);
  time_ += dt;
  double p = phase_ + dt / params_.period;
  bool switched = false;
  while (p >= 1) {
    // The rest of dt after the wrap runs in the new gait's period.
    const double rest_s = (p - 1) * params_.period;
    if (pending_) {
      kind_ = *pending_;
      params_ = paper_gait(kind_);
      pending_.reset();
      switched = true;
    }
    p = rest_s / params_.period;
  }
  phase_ = p;
  return switched;
}

double GaitSchedule::leg_phase(int leg) const {
  assert(leg >= 0 && leg < 4);
  double p = phase_ - params_.offsets[leg];
  p -= std::floor(p);
  return p >= 1 ? 0 : p;
}

Contacts GaitSchedule::contacts() const {
  return {in_stance(0), in_stance(1), in_stance(2), in_stance(3)};
}

double GaitSchedule::stance_progress(int leg) const {
  const double p = leg_phase(leg);
  return p < params_.duty ? p / params_.duty : 0;
}

double GaitSchedule::swing_progress(int leg) const {
  const double p = leg_phase(leg);
  return p < params_.duty ? 0 : (p - params_.duty) / (1 - params_.duty);
}

std::vector<Contacts> GaitSchedule::contact_table(int steps, double dt) const {
  std::vector<Contacts> table;
  table.reserve(steps);
  GaitSchedule s = *this;
  for (int k = 0; k < steps; ++k) {
    table.push_back(s.contacts());
    s.advance(dt);
  }
  return table;
}

}  // namespace vrpc::control
