#include "model/simulation/fast_integrator.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace railvv::simulation {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

track::Side side_of(Wheel w) { return w == Wheel::outer ? track::Side::outer : track::Side::inner; }

// Eq. (26)'s [stiffness damping] less its diagonals, applied to [q; qd], without the entries at
// round-off of the modal projections: |A_ij| <= kRoundOff sqrt(|A_ii A_jj|) (a mode pair that
// does not couple - the wheelset's circumferential harmonics are orthogonal - leaves ~1e-16
// there). Nine in ten of the dense matrix's entries go; where a diagonal is zero (rigid-body
// modes) every non-zero entry stays.
Eigen::SparseMatrix<double, Eigen::RowMajor> off_diagonal(const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& damping) {
  constexpr double kRoundOff = 1e-14;
  const Eigen::Index n = stiffness.rows();
  std::vector<Eigen::Triplet<double>> entries;
  for (int block = 0; block < 2; ++block) {
    const Eigen::MatrixXd& A = block == 0 ? stiffness : damping;
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index i = 0; i < n; ++i) {
        if (i != j && std::abs(A(i, j)) > kRoundOff * std::sqrt(std::abs(A(i, i) * A(j, j)))) {
          entries.emplace_back(i, block * n + j, A(i, j));
        }
      }
    }
  }
  Eigen::SparseMatrix<double, Eigen::RowMajor> off(n, 2 * n);
  off.setFromTriplets(entries.begin(), entries.end());
  return off;
}

double positive_step(double h) {
  if (!(h > 0.0)) throw std::invalid_argument("time step " + std::to_string(h) + " s: the fast integrator needs h > 0");
  return h;
}

Eigen::Map<Eigen::VectorXd> flat(Eigen::MatrixXd& m) { return {m.data(), m.size()}; }

}  // namespace

std::string StepTiming::summary(long steps) const {
  std::ostringstream s;
  const double per = steps > 0 ? 1e6 / steps : 0.0;
  s << "per step: contact " << contact_s * per << " us, wheelset " << wheelset_s * per << " us, track " << track_s * per << " us";
  return s.str();
}

FastIntegrator::FastIntegrator(const CoupledModel& model, double h, CoupledState initial)
    : model_(model),
      h_(positive_step(h)),
      state_(std::move(initial)),
      wheelset_(model.stiffness().diagonal(), model.damping().diagonal(), h),
      supports_(std::make_unique<track::BlochSupports>(model.track())),
      rails_{FastRail(model.track().rail(track::Side::outer), track::Side::outer, *supports_, h),
             FastRail(model.track().rail(track::Side::inner), track::Side::inner, *supports_, h)},
      sleepers_(Eigen::VectorXd::Zero(3 * model.track().sleepers()), Eigen::VectorXd::Zero(3 * model.track().sleepers()), h),
      coupling_off_(off_diagonal(model.stiffness(), model.damping())) {
  // The spin mode's coordinate moves nothing (CoupledModel::configuration): no compliance.
  wheelset_position_ramp_ = wheelset_.position_ramp();
  wheelset_position_ramp_(model.spin_mode()) = 0.0;
  supports_->set_step_response({rails_[0].oscillators().position_ramp(), rails_[1].oscillators().position_ramp()},
                               {rails_[0].oscillators().velocity_ramp(), rails_[1].oscillators().velocity_ramp()},
                               sleepers_.position_ramp()(0), sleepers_.velocity_ramp()(0));
  for (int j = 0; j < 2; ++j) rails_[j].set_state(state_.track.q[j], state_.track.qdot[j]);
  sleeper_ = supports_->to_harmonics(state_.track.sleeper);
  sleeper_rate_ = supports_->to_harmonics(state_.track.sleeper_rate);
  station_u_.resize(9, model.track().sleepers());
  station_v_.resize(9, model.track().sleepers());
  evaluate(false);
  finish_contact(false);
  finish_supports(false);
  timing_ = {};  // the steps' cost only
}

void FastIntegrator::evaluate(bool advance) {
  CoupledState& s = state_;
  Evaluation& e = evaluation_;
  const auto t0 = Clock::now();
  std::array<track::RailMotion, 2> rail;
  for (Wheel w : geometry::kWheels) {
    const int j = track::index_of(side_of(w));
    rail[j] = rails_[j].sample(model_.rail_position_m(w, s.t_s), advance, station_u_, station_v_);
  }
  const auto t1 = Clock::now();
  e.qdd = model_.inertial_force();
  for (Wheel w : geometry::kWheels) {
    const int k = geometry::index(w), j = track::index_of(side_of(w));
    rail_load_[k] = model_.evaluate_contact(w, s, rail[j], e.wheels[k], e.qdd, &contact_inputs_[k]);
  }
  s.penetration_started = true;
  const auto t2 = Clock::now();
  model_.add_seat_forces(s, e, e.qdd);
  wheelset_coordinates_.resize(2 * s.q.size());
  wheelset_coordinates_ << s.q, s.qd;
  e.qdd.noalias() -= coupling_off_ * wheelset_coordinates_;
  const auto t3 = Clock::now();
  timing_.track_s += seconds(t0, t1);
  timing_.contact_s += seconds(t1, t2);
  timing_.wheelset_s += seconds(t2, t3);
}

void FastIntegrator::finish_contact(bool implicit) {
  Evaluation& e = evaluation_;
  const auto t0 = Clock::now();
  if (implicit) {
    ImplicitContactSystem sys;
    Eigen::Matrix<double, 6, Eigen::Dynamic>& phi = contact_phi_;
    phi.resize(6, state_.q.size());
    for (Wheel w : geometry::kWheels) {
      const int k = geometry::index(w), j = track::index_of(side_of(w));
      sys.jacobian[k] = contact_jacobian(model_, w, e.wheels[k], contact_inputs_[k].input);
      phi.middleRows<3>(3 * k) = contact_inputs_[k].phi;
      sys.rail_position[k] = rails_[j].point_compliance()[0];
      sys.rail_velocity[k] = rails_[j].point_compliance()[1];
      for (int i = 0; i < kPoints; ++i) {
        const contact::PointForce& f = e.wheels[k].forces.points[i];
        sys.in_contact[k][i] = f.in_contact;
        sys.predicted_minus_old[k][i] = f.on_wheel_N - contact_force_old_[k][i];
        sys.rail_offset_m[k][i] = contact_inputs_[k].rail_offset_m[i];
      }
    }
    // 6 x 6 from 6 x modes, both ramps in one pass over the modes: a fixed-size rank-one update
    // per mode (a blocked product's packing costs more here).
    sys.wheel_position.setZero();
    sys.wheel_velocity.setZero();
    const double* position_ramp = wheelset_position_ramp_.data();
    const double* velocity_ramp = wheelset_.velocity_ramp().data();
    for (Eigen::Index m = 0; m < phi.cols(); ++m) {
      const Eigen::Matrix<double, 6, 1> shape = phi.col(m);
      sys.wheel_position.noalias() += (position_ramp[m] * shape) * shape.transpose();
      sys.wheel_velocity.noalias() += (velocity_ramp[m] * shape) * shape.transpose();
    }
    const ContactIncrements d = solve_contact_increments(sys);
    // F_{n+1} - F* into the generalised forces: on the wheel at its primary point, on the rail at
    // each point's offset.
    Eigen::Matrix<double, 6, 1> wheel_change = Eigen::Matrix<double, 6, 1>::Zero();
    for (Wheel w : geometry::kWheels) {
      const int k = geometry::index(w);
      for (int i = 0; i < kPoints; ++i) {
        if (!sys.in_contact[k][i]) continue;
        wheel_change.segment<3>(3 * k) += d.force_change[k][i];
        rail_load_[k].noalias() -= track::offset_matrix(sys.rail_offset_m[k][i]).transpose() * d.force_change[k][i];
      }
      apply_increments(w, d, e.wheels[k]);
    }
    e.qdd.noalias() += phi.transpose() * wheel_change;
  }
  for (Wheel w : geometry::kWheels) {
    const int k = geometry::index(w);
    for (int i = 0; i < kPoints; ++i) contact_force_old_[k][i] = e.wheels[k].forces.points[i].on_wheel_N;
  }
  timing_.contact_s += seconds(t0, Clock::now());
}

void FastIntegrator::finish_supports(bool implicit) {
  const auto t0 = Clock::now();
  station_u_.bottomRows(3) = sleeper_;
  station_v_.bottomRows(3) = sleeper_rate_;
  if (implicit) {
    supports_->implicit_forces(support_force_old_, station_u_, station_v_, support_force_);
  } else {
    supports_->harmonic_forces(station_u_, station_v_, support_force_);
  }
  supports_->sleeper_accelerations(support_force_, sleeper_force_);
  for (Wheel w : geometry::kWheels) {
    const int k = geometry::index(w), j = track::index_of(side_of(w));
    rails_[j].load(rail_load_[k], support_force_, implicit);
  }
  timing_.track_s += seconds(t0, Clock::now());
}

void FastIntegrator::step() {
  CoupledState& s = state_;
  Evaluation& e = evaluation_;
  // f_n moves to the *_old_ buffers (swaps: no copies); evaluate() rebuilds f_{n+1}. The rails
  // predict in evaluate()'s pass over their modes.
  const auto t0 = Clock::now();
  wheelset_force_old_.swap(e.qdd);
  wheelset_.predict(s.q, s.qd, wheelset_force_old_);
  const auto t1 = Clock::now();
  sleeper_force_old_.swap(sleeper_force_);
  support_force_old_.swap(support_force_);
  sleepers_.predict(flat(sleeper_), flat(sleeper_rate_), flat(sleeper_force_old_));
  track_current_ = false;
  const auto t2 = Clock::now();
  s.t_s += h_;
  ++steps_;

  evaluate(true);
  finish_contact(true);
  finish_supports(true);

  const auto t3 = Clock::now();
  wheelset_.correct(s.q, s.qd, wheelset_force_old_, e.qdd);
  const auto t4 = Clock::now();
  sleepers_.correct(flat(sleeper_), flat(sleeper_rate_), flat(sleeper_force_old_), flat(sleeper_force_));
  const auto t5 = Clock::now();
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

const CoupledState& FastIntegrator::state() const {
  if (!track_current_) {
    for (int j = 0; j < 2; ++j) rails_[j].state(state_.track.q[j], state_.track.qdot[j]);
    state_.track.sleeper = supports_->to_stations(sleeper_);
    state_.track.sleeper_rate = supports_->to_stations(sleeper_rate_);
    track_current_ = true;
  }
  return state_;
}

}  // namespace railvv::simulation
