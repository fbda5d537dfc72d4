#include "model/simulation/fast_integrator.hpp"

#include "model/track/rail_residual.hpp"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "model/wheelset/wheelset_model.hpp"

namespace railvv::simulation {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// The clock where the phases are timed (FastIntegratorOptions::phase_timing); else no read, and
// every phase's interval is zero.
Clock::time_point now(bool timed) { return timed ? Clock::now() : Clock::time_point{}; }

// Eq. (26)'s [stiffness damping] less its diagonals, applied to [q; qd] (n x 2n), kept as its
// blocks between the modes' (harmonic, set) groups (BlockSparseMatrix), the stiffness and the
// damping columns apart.
BlockSparseMatrix off_diagonal(const CoupledModel& model) {
  const Eigen::MatrixXd &stiffness = model.stiffness(), &damping = model.damping();
  const Eigen::Index n = stiffness.rows();
  Eigen::MatrixXd off(n, 2 * n);
  off << stiffness, damping;
  for (Eigen::Index i = 0; i < n; ++i) off(i, i) = off(i, n + i) = 0.0;
  const std::vector<wheelset::Mode>& modes = model.wheelset().basis().modes;
  if (static_cast<Eigen::Index>(modes.size()) != n) throw std::logic_error("FastIntegrator: the wheelset's modes and eq. (26) differ in size");
  std::vector<int> row_group(n), col_group(2 * n);
  int groups = 0;
  for (Eigen::Index i = 0; i < n; ++i) groups = std::max(groups, 2 * modes[i].n + modes[i].s + 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    row_group[i] = col_group[i] = 2 * modes[i].n + modes[i].s;
    col_group[n + i] = groups + row_group[i];
  }
  return BlockSparseMatrix(off, row_group, col_group);
}

// The wheelset's position ramp as the configuration sees it: the spin mode's coordinate moves
// nothing (CoupledModel::configuration), so it adds no compliance.
Eigen::ArrayXd position_ramp_without_spin(const ExactOscillators& wheelset, const CoupledModel& model) {
  return model.configuration(wheelset.position_ramp().matrix()).array();
}

double positive_step(double h) {
  if (!(h > 0.0)) throw std::invalid_argument("time step " + std::to_string(h) + " s: the fast integrator needs h > 0");
  return h;
}

Eigen::Map<Eigen::VectorXd> flat(Eigen::MatrixXd& m) { return {m.data(), m.size()}; }

}  // namespace

namespace {

FastIntegratorOptions checked(const FastIntegratorOptions& o) {
  if (o.start_steps < 0 || o.start_substeps < 0) {
    throw std::invalid_argument("FastIntegratorOptions: start_steps " + std::to_string(o.start_steps) + ", start_substeps " +
                                std::to_string(o.start_substeps) + ": expected both >= 0");
  }
  return o;
}

// The stations' static compliance the supports carry (none without the rails' residual flexibility).
Eigen::MatrixXd residual_compliance(const track::TrackDynamics& dynamics) {
  return dynamics.residual() ? dynamics.residual()->harmonic_compliance() : Eigen::MatrixXd();
}

// The residual flexibility at a rail's contact point under the contact's own load.
Eigen::Matrix<double, 5, 5> residual_at_contact(const track::TrackDynamics& dynamics, track::Side side) {
  Eigen::Matrix<double, 5, 5> g = Eigen::Matrix<double, 5, 5>::Zero();
  if (const track::RailResidual* residual = dynamics.residual()) {
    for (int a = 0; a < 3; ++a) g(a, a) = residual->compliance(side, track::kFamilies[a], 0.0);
  }
  return g;
}

}  // namespace

FastIntegrator::FastIntegrator(const CoupledModel& model, double h, CoupledState initial, const FastIntegratorOptions& options)
    : model_(model),
      h_(positive_step(h)),
      state_(std::move(initial)),
      phase_timing_(options.phase_timing),
      start_steps_(checked(options).start_steps),
      start_substeps_(options.start_substeps),
      wheelset_(model.stiffness().diagonal(), model.damping().diagonal(), h),
      supports_(std::make_unique<track::BlochSupports>(model.track(), residual_compliance(model.track_dynamics()))),
      rails_{FastRail(model.track().rail(track::Side::outer), track::Side::outer, *supports_, h),
             FastRail(model.track().rail(track::Side::inner), track::Side::inner, *supports_, h)},
      sleepers_(Eigen::VectorXd::Zero(3 * model.track().sleepers()), Eigen::VectorXd::Zero(3 * model.track().sleepers()), h),
      coupling_off_(off_diagonal(model)),
      wheelset_position_ramp_(position_ramp_without_spin(wheelset_, model)),
      wheel_compliance_({&model.surface_table(Side::outer), &model.surface_table(Side::inner)}, wheelset_position_ramp_,
                        wheelset_.velocity_ramp()),
      residual_at_contact_{residual_at_contact(model.track_dynamics(), track::Side::outer),
                           residual_at_contact(model.track_dynamics(), track::Side::inner)} {
  supports_->set_step_response({rails_[0].oscillators().position_ramp(), rails_[1].oscillators().position_ramp()},
                               {rails_[0].oscillators().velocity_ramp(), rails_[1].oscillators().velocity_ramp()},
                               sleepers_.position_ramp()(0), sleepers_.velocity_ramp()(0));
  if (const track::RailResidual* residual = model.track_dynamics().residual()) {
    support_change_ = residual->no_loads();
    contact_change_ = residual->no_loads();
    station_change_.setZero(9, model.track().sleepers());
  }
  if (const track::RailResidual* residual = model.track_dynamics().residual()) {
    for (track::Side side : track::kSides) support_loop_[geometry::index(side)] = residual->support_loop(side, *supports_);
  }
  station_u_.resize(9, model.track().sleepers());
  station_v_.resize(9, model.track().sleepers());
  start_from_state();
  if (start_steps_ > 0 && start_substeps_ > 1) {
    start_ = std::make_unique<FastIntegrator>(model, h / start_substeps_, state_, FastIntegratorOptions{.start_steps = 0, .phase_timing = phase_timing_});
  }
  timing_ = {};  // the steps' cost only
}

FastIntegrator::~FastIntegrator() = default;

// The phases' tokens: each made only by the phase before (a private constructor, that phase its
// one friend), taken by the next.
class FastIntegrator::Evaluated {
  friend Evaluated FastIntegrator::evaluate(Forces);
  Evaluated() = default;
};
class FastIntegrator::SupportsSolved {
  friend SupportsSolved FastIntegrator::solve_supports(Forces, Evaluated);
  SupportsSolved() = default;
};
class FastIntegrator::ContactSolved {
  friend ContactSolved FastIntegrator::finish_contact(Forces, SupportsSolved);
  ContactSolved() = default;
};

void FastIntegrator::solve_forces(Forces forces) {
  finish_supports(forces, finish_contact(forces, solve_supports(forces, evaluate(forces))));
}

void FastIntegrator::start_from_state() {
  for (int j = 0; j < 2; ++j) rails_[j].set_state(state_.track.q[j], state_.track.qdot[j]);
  sleeper_ = supports_->to_harmonics(state_.track.sleeper);
  sleeper_rate_ = supports_->to_harmonics(state_.track.sleeper_rate);
  track_current_ = true;
  solve_forces(Forces::at_state);
}

FastIntegrator::Evaluated FastIntegrator::evaluate(Forces forces) {
  const bool advance = forces == Forces::step;
  CoupledState& s = state_;
  Evaluation& e = evaluation_;
  const auto t0 = now(phase_timing_);
  std::array<track::RailMotion, 2> rail;
  for (Side w : geometry::kSides) {
    const int j = geometry::index(w);
    rail[j] = rails_[j].sample(model_.rail_position_m(w, s.t_s), advance, station_u_, station_v_);
  }
  const auto t1 = now(phase_timing_);
  e.qdd = model_.inertial_force();
  for (Side w : geometry::kSides) {
    const int k = geometry::index(w);  // wheel k rolls on rail k (one Side)
    rail_load_[k] = model_.evaluate_contact(w, s, rail[k], e.wheels[k], e.qdd, e.workspace, &contact_inputs_[k]);
  }
  s.penetration_started = true;
  const auto t2 = now(phase_timing_);
  model_.add_seat_forces(s, e, e.qdd);
  wheelset_coordinates_.resize(2 * s.q.size());
  wheelset_coordinates_ << s.q, s.qd;
  coupling_off_.subtract_product(wheelset_coordinates_, e.qdd);
  const auto t3 = now(phase_timing_);
  timing_.track_s += seconds(t0, t1);
  timing_.rails_s += seconds(t0, t1);
  timing_.contact_s += seconds(t1, t2);
  timing_.wheelset_s += seconds(t2, t3);
  return {};
}

FastIntegrator::ContactSolved FastIntegrator::finish_contact(Forces forces, SupportsSolved) {
  const bool implicit = forces == Forces::step;
  Evaluation& e = evaluation_;
  const auto t0 = now(phase_timing_);
  if (implicit) {
    ImplicitContactSystem sys;
    std::array<double, 2> primary_y{};
    for (Side w : geometry::kSides) {
      const int k = geometry::index(w);  // wheel k rolls on rail k (one Side)
      sys.jacobian[k] = contact_jacobian(model_, w, e.wheels[k], contact_inputs_[k].input);
      primary_y[k] = contact_inputs_[k].primary_surface_y_m;
      // The residual moves the contact at once under the step's load change (the predicted state
      // carries it under the last step's load, CoupledModel::evaluate_contact).
      sys.rail_position[k] = rails_[k].point_compliance()[0] + residual_at_contact_[k];
      if (!support_loop_[k].empty())
        sys.rail_position[k].topLeftCorner<3, 3>() +=
            model_.track_dynamics().residual()->support_loop_at(w, e.wheels[k].rail_position_m, support_loop_[k]);
      sys.rail_velocity[k] = rails_[k].point_compliance()[1];
      // The supports' step moves the rail at the contact too (solved first, solve_supports).
      track::AxisVector du, dv;
      rails_[k].support_response(du, dv);
      if (const track::RailResidual* residual = model_.track_dynamics().residual()) {
        // and, through the residual flexibility, at once by the change of the supports' forces
        // (the predicted state carries the last step's).
        support_change_.station = support_force_.middleRows(3 * k, 3) - state_.track.residual_loads[k].station;
        du.head<3>() += residual->at_contact(w, e.wheels[k].rail_position_m, support_change_);
      }
      for (int i = 0; i < kPoints; ++i) {
        const contact::PointForce& f = e.wheels[k].forces.points[i];
        sys.in_contact[k][i] = f.in_contact;
        sys.predicted_minus_old[k][i] = f.on_wheel_N - contact_force_old_[k][i];
        sys.rail_offset_m[k][i] = contact_inputs_[k].rail_offset_m[i];
        const auto E = track::offset_matrix(sys.rail_offset_m[k][i]);
        sys.known_displacement[k][i] = -(E * du);
        sys.known_velocity[k][i] = -(E * dv);
      }
    }
    wheel_compliance_.update(primary_y);
    sys.wheel_position = wheel_compliance_.position();
    sys.wheel_velocity = wheel_compliance_.velocity();
    const ContactIncrements d = solve_contact_increments(sys);
    // F_{n+1} - F* into the generalised forces: on the wheel at its primary point, on the rail at
    // each point's offset.
    Eigen::Matrix<double, 6, 1> wheel_change = Eigen::Matrix<double, 6, 1>::Zero();
    for (Side w : geometry::kSides) {
      const int k = geometry::index(w);
      for (int i = 0; i < kPoints; ++i) {
        if (!sys.in_contact[k][i]) continue;
        wheel_change.segment<3>(3 * k) += d.force_change[k][i];
        rail_load_[k].noalias() -= track::offset_matrix(sys.rail_offset_m[k][i]).transpose() * d.force_change[k][i];
      }
      apply_increments(w, d, e.wheels[k]);
      e.qdd.noalias() += contact_inputs_[k].phi * wheel_change.segment<3>(3 * k);
    }
  }
  for (Side w : geometry::kSides) {
    const int k = geometry::index(w);
    for (int i = 0; i < kPoints; ++i) contact_force_old_[k][i] = e.wheels[k].forces.points[i].on_wheel_N;
  }
  timing_.contact_s += seconds(t0, now(phase_timing_));
  return {};
}

FastIntegrator::SupportsSolved FastIntegrator::solve_supports(Forces forces, Evaluated) {
  const bool implicit = forces == Forces::step;
  const auto t0 = now(phase_timing_);
  station_u_.bottomRows(3) = sleeper_;
  station_v_.bottomRows(3) = sleeper_rate_;
  // The rails' residual flexibility under the contact's load at the step's start (the stations'
  // displacement, not their rates): its change over the step is the implicit contact's
  // (support_loop_, finish_supports); the supports' own part is in supports_ (as TrackDynamics::rates).
  if (const track::RailResidual* residual = model_.track_dynamics().residual()) {
    for (Side w : geometry::kSides) {
      const int j = geometry::index(w);
      // (at the contact's position now: the load moves with it, RailResidual::at_contact)
      if (implicit) state_.track.residual_loads[j].contact_x_m = evaluation_.wheels[j].rail_position_m;
      residual->add_contact_at_stations(w, state_.track.residual_loads[j], station_u_.middleRows(3 * j, 3));
    }
  }
  if (implicit) {
    supports_->implicit_forces(support_force_old_, station_u_, station_v_, support_force_);
  } else {
    supports_->harmonic_forces(station_u_, station_v_, support_force_);
  }
  for (FastRail& rail : rails_) rail.support_forces(support_force_);
  timing_.track_s += seconds(t0, now(phase_timing_));
  return {};
}

void FastIntegrator::finish_supports(Forces forces, ContactSolved) {
  const bool correct = forces == Forces::step;
  const auto t0 = now(phase_timing_);
  // A step's loads only: a (re)start's state carries its own (the steady state's, or the last step's).
  const bool residual = correct && model_.track_dynamics().residual() != nullptr;
  if (residual) {
    // The supports were solved under the contact's load at the step's start, which the residual
    // flexibility carries to the stations at once: the load's change over the step moves them too,
    // and the support forces answer it as their implicit step would have (the implicit contact
    // counted this answer in, support_loop_).
    station_change_.setZero();
    for (Side w : geometry::kSides) {
      const int k = geometry::index(w);
      contact_change_.contact_x_m = evaluation_.wheels[k].rail_position_m;
      contact_change_.contact = rail_load_[k].head<3>() - state_.track.residual_loads[k].contact;
      model_.track_dynamics().residual()->add_contact_at_stations(w, contact_change_, station_change_.middleRows(3 * k, 3));
    }
    supports_->add_displacement_response(station_change_, support_force_);
    for (FastRail& rail : rails_) rail.support_forces(support_force_);
  }
  supports_->sleeper_accelerations(support_force_, sleeper_force_);
  for (Side w : geometry::kSides) {
    const int k = geometry::index(w);  // wheel k rolls on rail k (one Side)
    rails_[k].load(rail_load_[k], correct);
    if (residual) {
      model_.record_contact_load(w, evaluation_.wheels[k].rail_position_m, rail_load_[k], state_);
      model_.record_support_loads(w, support_force_.middleRows(3 * k, 3), state_);
    }
  }
  timing_.track_s += seconds(t0, now(phase_timing_));
}

void FastIntegrator::step() {
  if (start_) {
    for (int k = 0; k < start_substeps_; ++k) start_->step();
    ++steps_;
    state_ = start_->state();
    evaluation_ = start_->evaluation();
    if (steps_ == start_steps_) {
      // The substeps' cost is the steps' (start_from_state() times itself).
      timing_.contact_s += start_->timing_.contact_s;
      timing_.wheelset_s += start_->timing_.wheelset_s;
      timing_.track_s += start_->timing_.track_s;
      timing_.rails_s += start_->timing_.rails_s;
      start_.reset();
      start_from_state();
    }
    return;
  }
  CoupledState& s = state_;
  Evaluation& e = evaluation_;
  // f_n moves to the *_old_ buffers (swaps: no copies); evaluate() rebuilds f_{n+1}. The rails
  // predict in evaluate()'s pass over their modes.
  const auto t0 = now(phase_timing_);
  wheelset_force_old_.swap(e.qdd);
  wheelset_.predict(s.q, s.qd, wheelset_force_old_);
  const auto t1 = now(phase_timing_);
  sleeper_force_old_.swap(sleeper_force_);
  support_force_old_.swap(support_force_);
  sleepers_.predict(flat(sleeper_), flat(sleeper_rate_), flat(sleeper_force_old_));
  track_current_ = false;
  const auto t2 = now(phase_timing_);
  s.t_s += h_;
  ++steps_;

  solve_forces(Forces::step);

  const auto t3 = now(phase_timing_);
  wheelset_.correct(s.q, s.qd, wheelset_force_old_, e.qdd);
  const auto t4 = now(phase_timing_);
  sleepers_.correct(flat(sleeper_), flat(sleeper_rate_), flat(sleeper_force_old_), flat(sleeper_force_));
  const auto t5 = now(phase_timing_);
  timing_.wheelset_s += seconds(t0, t1) + seconds(t3, t4);
  timing_.track_s += seconds(t1, t2) + seconds(t4, t5);
  // The whole state now and then (a diverging run leaves the contact table's range first).
  if (steps_ % kFullCheckEvery == 0) {
    check_finite(state(), e, steps_, h_);
  } else if (!e.qdd.allFinite()) {
    check_finite(s, e, steps_, h_);
  }
}

const CoupledState& FastIntegrator::state_for_outputs() const { return state_; }

const CoupledState& FastIntegrator::state() {
  if (!track_current_) {
    for (int j = 0; j < 2; ++j) rails_[j].state(state_.track.q[j], state_.track.qdot[j]);
    supports_->to_stations(sleeper_, state_.track.sleeper);
    supports_->to_stations(sleeper_rate_, state_.track.sleeper_rate);
    track_current_ = true;
  }
  return state_;
}

}  // namespace railvv::simulation
