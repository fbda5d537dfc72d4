#include "model/simulation/central_difference.hpp"

#include <cmath>
#include <sstream>

namespace railvv::simulation {

CentralDifference::CentralDifference(const CoupledModel& model, double h, CoupledState initial)
    : model_(model), h_(h), state_(std::move(initial)) {
  const double limit = model.stable_time_step_s();
  if (!(h > 0.0) || h >= limit) {
    std::ostringstream s;
    s << "time step " << h << " s: the explicit integrator needs 0 < h < " << limit
      << " s (2 / highest circular frequency of the rails on their supports, the wheelset and the contact)";
    throw std::invalid_argument(s.str());
  }
  model_.evaluate(state_, evaluation_);
}

void CentralDifference::step() {
  CoupledState& s = state_;
  const Evaluation& a = evaluation_;
  const double h = h_, h2 = 0.5 * h * h;
  // Positions to n+1; velocities predicted.
  qd_old_ = s.qd;
  s.q += h * s.qd + h2 * a.qdd;
  s.qd += h * a.qdd;
  for (int k = 0; k < 2; ++k) {
    rail_qd_old_[k] = s.track.qdot[k];
    s.track.q[k] += h * s.track.qdot[k] + h2 * a.track.qddot[k];
    s.track.qdot[k] += h * a.track.qddot[k];
  }
  sleeper_rate_old_ = s.track.sleeper_rate;
  s.track.sleeper += h * s.track.sleeper_rate + h2 * a.track.sleeper_acceleration;
  s.track.sleeper_rate += h * a.track.sleeper_acceleration;
  s.t_s += h;
  ++steps_;
  // Before the contact sees them: a non-finite position would otherwise surface as a contact
  // table range error instead of a divergence with the step and state named.
  check_finite(s, a, steps_, h_);
  model_.evaluate(s, next_);

  // Velocities corrected with the mean acceleration.
  s.qd = qd_old_ + 0.5 * h * (a.qdd + next_.qdd);
  for (int k = 0; k < 2; ++k) s.track.qdot[k] = rail_qd_old_[k] + 0.5 * h * (a.track.qddot[k] + next_.track.qddot[k]);
  s.track.sleeper_rate = sleeper_rate_old_ + 0.5 * h * (a.track.sleeper_acceleration + next_.track.sleeper_acceleration);
  std::swap(evaluation_, next_);
  check_finite(state_, evaluation_, steps_, h_);
}

void check_finite(const CoupledState& s, const Evaluation& evaluation, long steps, double h) {
  auto finite = [](const auto& m) { return m.allFinite(); };
  const char* what = !finite(s.q) ? "wheelset modal coordinates"
                     : !finite(s.qd) ? "wheelset modal rates"
                     : !finite(s.track.q[0]) || !finite(s.track.q[1]) ? "rail modal coordinates"
                     : !finite(s.track.qdot[0]) || !finite(s.track.qdot[1]) ? "rail modal rates"
                     : !finite(s.track.sleeper) || !finite(s.track.sleeper_rate) ? "sleeper coordinates"
                                                                              : nullptr;
  if (!what) {
    for (const auto& w : evaluation.wheels) {
      if (!std::isfinite(w.forces.vertical_N) || !std::isfinite(w.forces.lateral_N) || !std::isfinite(w.forces.longitudinal_N)) {
        what = "contact forces";
      }
    }
  }
  if (what) {
    std::ostringstream m;
    m << "the run diverged at step " << steps << ", t = " << s.t_s << " s (h = " << h << " s): " << what
      << " are not finite; wheelset |q| = " << s.q.norm() << ", |qd| = " << s.qd.norm();
    throw DivergenceError(m.str());
  }
}

}  // namespace railvv::simulation
