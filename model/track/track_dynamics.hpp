// The time-domain equations of the cyclic track: for each rail the modal equations (32),
//     q_r'' + 2 xi_r w_r q_r' + w_r^2 q_r = Q_r(contact) - sum_i Phi_r(x_i)^T F_i(support),
// and the sleepers' rigid-body equations, coupled by the support elements of SupportStation. The
// coupled simulation adds its contact forces as generalised forces Q (Track::generalised_force).
//
//   track::TrackDynamics dyn(track);
//   track::TrackState s = dyn.rest_state();
//   track::TrackRates r = dyn.rates(s, {Q_outer, Q_inner});   // accelerations of all coordinates
//   dyn.rates(s, {Q_outer, Q_inner}, r);                        // the same into r, allocating
//                                                               // nothing once r is sized
//   dyn.step(s, dt, {Q_outer, Q_inner});                        // one semi-implicit Euler step
//
// The cost of one evaluation is two products with the support-mode matrices (3N x modes per rail).
// With TrackOptions::residual_flexibility the stations' rail displacement adds the residual
// flexibility of the dropped modes (RailResidual): under the supports' own forces, solved with them
// (a 9 x 9 solve per station harmonic, so the pads' loop through the residual is implicit), and
// under the contact's load of the state's residual_loads, the last evaluation's. The caller records
// this evaluation's (support_harmonics, its contact loads) in the state for the next, where the
// contact point sees them (docs/modelling.md#the-rails-residual-flexibility).
#pragma once

#include <Eigen/Dense>
#include <array>

#include <memory>

#include "model/track/rail_loads.hpp"
#include "model/track/track.hpp"

namespace railvv::track {

class BlochSupports;
class RailResidual;

struct TrackState {
  std::array<Eigen::VectorXd, 2> q, qdot;  // rail modal coordinates, [geometry::index(side)]
  Eigen::MatrixXd sleeper, sleeper_rate;   // 3 x N: (y, z, phi) of each sleeper
  // With the rails' residual flexibility (TrackOptions::residual_flexibility): the loads of the
  // last evaluation, to which it responds at the next (rail_residual.hpp); empty without it, or in
  // a state that has recorded none (no residual displacement then).
  std::array<RailLoads, 2> residual_loads;
};

struct TrackRates {
  std::array<Eigen::VectorXd, 2> qddot;
  Eigen::MatrixXd sleeper_acceleration;  // 3 x N
  // With the residual flexibility: the supports' forces on each rail (3 x N station harmonics),
  // what the next evaluation's residual responds to (RailLoads::station).
  std::array<Eigen::MatrixXd, 2> support_harmonics;
  // TrackDynamics::rates' scratch (one station row's product, N; the stations' coordinates, rates,
  // the two products and the forces, 9 x N), kept with the rates it computes so that the reference path's step, which
  // evaluates into the same rates each step, allocates nothing. Meaningless between calls.
  struct Scratch {
    Eigen::VectorXd row;
    Eigen::MatrixXd U, V, KU, CV, F;
    // With the residual flexibility (9 x N harmonics): the forces, the contact's displacement.
    Eigen::MatrixXd H, contact;
  } scratch;
};

class TrackDynamics {
 public:
  explicit TrackDynamics(const Track& track);

  const Track& track() const { return track_; }
  // The rails' residual flexibility; null when TrackOptions::residual_flexibility is off.
  const RailResidual* residual() const { return residual_.get(); }
  // At rest, with no loads for the residual.
  TrackState rest_state() const;
  TrackRates rates(const TrackState& s, const std::array<Eigen::VectorXd, 2>& modal_forces) const;
  // The same into `out`: no allocation once out has been sized by a call of the same track.
  void rates(const TrackState& s, const std::array<Eigen::VectorXd, 2>& modal_forces, TrackRates& out) const;
  // Semi-implicit (symplectic) Euler: velocities first, then positions with the new velocities.
  // Stable for dt * omega_max < 2; see stable_time_step_s().
  void step(TrackState& s, double dt, const std::array<Eigen::VectorXd, 2>& modal_forces) const;
  // A conservative step: 1 / (bound of the highest frequency: top rail mode plus the support
  // stiffness per bay of rail or per sleeper) and 1 / (bound of the fastest damping rate).
  double stable_time_step_s() const;
  // Rail-axis (w_y, w_z, psi_x) at every sleeper: 3 x N.
  Eigen::MatrixXd support_displacements(Side side, const Eigen::VectorXd& q) const;

 private:
  const Track& track_;
  // The rail-axis coordinate a = (w_y, w_z, psi_x) at every sleeper depends on one family of modes
  // only (lateral, vertical, torsion; CyclicRail keeps each family contiguous): per rail and
  // coordinate, the N x (modes of that family) shapes and the family's first mode. A third of the
  // dense (3N x modes) products.
  struct FamilyBlock {
    int first = 0;
    Eigen::MatrixXd shapes;  // N x modes of the family
  };
  std::array<std::array<FamilyBlock, 3>, 2> support_modes_;
  void solve_residual(const TrackState& s, TrackRates::Scratch& w) const;  // the supports' forces w.F with it

  std::shared_ptr<const RailResidual> residual_;
  std::shared_ptr<const BlochSupports> residual_supports_;  // with the residual's static compliance
  std::array<Eigen::VectorXd, 2> omega2_, two_xi_omega_;
  Matrix9d K_, C_;
};

}  // namespace railvv::track
