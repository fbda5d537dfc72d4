#include "model/track/track_dynamics.hpp"

#include "model/track/bloch_supports.hpp"
#include "model/track/rail_residual.hpp"

#include <algorithm>
#include <stdexcept>

#include <algorithm>
#include <cmath>

namespace railvv::track {

TrackDynamics::TrackDynamics(const Track& track)
    : track_(track), K_(track.station().stiffness()), C_(track.station().damping()) {
  const int N = track.sleepers();
  for (Side side : kSides) {
    const int j = geometry::index(side);
    const CyclicRail& rail = track.rail(side);
    // Families in the order of the axis rows (w_y: lateral, w_z: vertical, psi_x: torsion).
    constexpr Family row_family[3] = {Family::lateral, Family::vertical, Family::torsion};
    for (int a = 0; a < 3; ++a) {
      int first = -1, count = 0;
      for (int r = 0; r < rail.mode_count(); ++r) {
        if (rail.mode(r).family != row_family[a]) continue;
        if (first < 0) first = r;
        if (r != first + count) throw std::logic_error("TrackDynamics: the rail's mode families are not contiguous");
        ++count;
      }
      support_modes_[j][a].first = std::max(first, 0);
      support_modes_[j][a].shapes.setZero(N, count);
    }
    ModeShapes phi(rail.mode_count());
    for (int i = 0; i < N; ++i) {
      rail.shapes(track.sleeper_position_m(side, i), phi);
      for (int a = 0; a < 3; ++a) {
        FamilyBlock& b = support_modes_[j][a];
        b.shapes.row(i) = phi.value.row(a).segment(b.first, b.shapes.cols());
      }
    }
    omega2_[j].resize(rail.mode_count());
    two_xi_omega_[j].resize(rail.mode_count());
    for (int r = 0; r < rail.mode_count(); ++r) {
      const double w = rail.mode(r).omega_rad_s;
      omega2_[j](r) = w * w;
      two_xi_omega_[j](r) = 2.0 * rail.modal_damping() * w;
    }
  }
  if (track.options().residual_flexibility) {
    residual_ = std::make_shared<const RailResidual>(track, BlochSupports(track));
    residual_supports_ = std::make_shared<const BlochSupports>(track, residual_->harmonic_compliance());
  }
}

TrackState TrackDynamics::rest_state() const {
  TrackState s;
  for (Side side : kSides) {
    const int j = geometry::index(side);
    s.q[j] = Eigen::VectorXd::Zero(track_.rail(side).mode_count());
    s.qdot[j] = s.q[j];
  }
  s.sleeper = Eigen::MatrixXd::Zero(3, track_.sleepers());
  s.sleeper_rate = s.sleeper;
  if (residual_) s.residual_loads = {residual_->no_loads(), residual_->no_loads()};
  return s;
}

Eigen::MatrixXd TrackDynamics::support_displacements(Side side, const Eigen::VectorXd& q) const {
  Eigen::MatrixXd u(3, track_.sleepers());
  for (int a = 0; a < 3; ++a) {
    const FamilyBlock& b = support_modes_[geometry::index(side)][a];
    u.row(a) = (b.shapes * q.segment(b.first, b.shapes.cols())).transpose();
  }
  return u;
}

TrackRates TrackDynamics::rates(const TrackState& s, const std::array<Eigen::VectorXd, 2>& modal_forces) const {
  TrackRates r;
  rates(s, modal_forces, r);
  return r;
}

void TrackDynamics::rates(const TrackState& s, const std::array<Eigen::VectorXd, 2>& modal_forces, TrackRates& r) const {
  const int N = track_.sleepers();
  TrackRates::Scratch& w = r.scratch;
  // Station coordinates (9 x N) and their rates, each row's product into a contiguous vector first
  // (as support_displacements() evaluates it).
  w.U.resize(9, N);
  w.V.resize(9, N);
  for (int j = 0; j < 2; ++j) {
    for (int a = 0; a < 3; ++a) {
      const FamilyBlock& b = support_modes_[j][a];
      w.row.noalias() = b.shapes * s.q[j].segment(b.first, b.shapes.cols());
      w.U.row(3 * j + a) = w.row.transpose();
      w.row.noalias() = b.shapes * s.qdot[j].segment(b.first, b.shapes.cols());
      w.V.row(3 * j + a) = w.row.transpose();
    }
  }
  w.U.bottomRows(3) = s.sleeper;
  w.V.bottomRows(3) = s.sleeper_rate;
  // The forces on the 9 station coordinates, -(K U + C V), each product evaluated apart as the
  // one expression evaluates them.
  w.KU.noalias() = K_ * w.U;
  w.CV.noalias() = C_ * w.V;
  w.F = -(w.KU + w.CV);
  if (residual_) solve_residual(s, w);
  for (int j = 0; j < 2; ++j) {
    r.qddot[j] = modal_forces[j] - two_xi_omega_[j].cwiseProduct(s.qdot[j]) - omega2_[j].cwiseProduct(s.q[j]);
    for (int a = 0; a < 3; ++a) {
      const FamilyBlock& b = support_modes_[j][a];
      r.qddot[j].segment(b.first, b.shapes.cols()).noalias() += b.shapes.transpose() * w.F.row(3 * j + a).transpose();
    }
  }
  r.sleeper_acceleration = track_.station().sleeper_inertia().cwiseInverse().asDiagonal() * w.F.bottomRows(3);
  if (residual_) {
    for (int j = 0; j < 2; ++j) r.support_harmonics[j] = w.H.middleRows(3 * j, 3);
  }
}

void TrackDynamics::solve_residual(const TrackState& s, TrackRates::Scratch& w) const {
  // The rails' residual flexibility moves the stations by G~ F under the supports' own forces F
  // and by the contact's load of the last evaluation (quasi-static: the displacements, not the
  // rates). F = -(K (U + G~ F + u_c) + C V) is solved per station harmonic from F0 = -(K U + C V)
  // as computed: F_p = (I + K G~_p)^-1 (F0_p - K u_c,p) (BlochSupports' static compliance).
  const int N = track_.sleepers();
  w.H.resize(9, N);
  w.contact.setZero(9, N);
  residual_->to_harmonics(w.F, w.H);
  for (Side side : kSides) {
    const int j = geometry::index(side);
    if (s.residual_loads[j].station.size() != 0) residual_->add_contact_at_stations(side, s.residual_loads[j], w.contact.middleRows(3 * j, 3));
  }
  w.H.noalias() -= K_ * w.contact;
  residual_supports_->add_static_compliance(w.H);
  residual_->to_stations(w.H, w.F);
}

void TrackDynamics::step(TrackState& s, double dt,
                         const std::array<Eigen::VectorXd, 2>& modal_forces) const {
  const TrackRates r = rates(s, modal_forces);
  for (int j = 0; j < 2; ++j) {
    s.qdot[j] += dt * r.qddot[j];
    s.q[j] += dt * s.qdot[j];
  }
  s.sleeper_rate += dt * r.sleeper_acceleration;
  s.sleeper += dt * s.sleeper_rate;
}

double TrackDynamics::stable_time_step_s() const {
  // Bound the highest frequency and the fastest damping rate: the top rail mode plus what the
  // supports add to each station coordinate per unit of its inertia (rail: one bay of rail).
  const SupportStation& st = track_.station();
  const RailSection& sec = track_.section();
  const double rho = sec.density_kg_per_m3;
  double w2_max = 0.0, rate_max = 0.0;
  for (int d = 0; d < 9; ++d) {
    double inertia = 0.0;
    if (d < 6) {
      const double bay = track_.bay_length_m(kSides[d / 3]);
      const int row = d % 3;
      inertia = bay * rho * (row == RailAxis::psix ? sec.polar_moment_m4 : sec.area_m2);
    } else {
      inertia = st.sleeper_inertia()(d - 6);
    }
    double k = 0.0, c = 0.0;
    for (const auto& e : st.elements()) {
      k += e.stiffness * std::abs(e.b(d)) * e.b.cwiseAbs().sum();
      c += e.damping * std::abs(e.b(d)) * e.b.cwiseAbs().sum();
    }
    double w2 = k / inertia, rate = c / inertia;
    if (d < 6) {
      w2 += omega2_[d / 3].maxCoeff();
      rate += two_xi_omega_[d / 3].maxCoeff();
    }
    w2_max = std::max(w2_max, w2);
    rate_max = std::max(rate_max, rate);
  }
  return std::min(1.0 / std::sqrt(w2_max), 1.0 / rate_max);
}

}  // namespace railvv::track
