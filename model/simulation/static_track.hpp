// The static response of the cyclic track (rails on pads, sleepers, ballast) to forces on the
// rails: K x = b for the same coordinates and supports as the time integration (TrackDynamics),
// so that a run that starts from it has no start-up transient in the track.
//
//   StaticTrack st(dynamics);
//   track::TrackState x = st.solve({Q_outer, Q_inner});   // generalised rail forces
//
// K is applied through TrackDynamics::rates at zero velocity (K x = -M rates(x, 0)), and the
// system is solved by conjugate gradients preconditioned with the exact diagonal of K (modal
// stiffness plus the support elements' stiffness on each mode at each sleeper). K is symmetric
// positive definite: the supports hold the free ring's rigid-body modes.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "model/track/track_dynamics.hpp"

namespace railvv::simulation {

struct StaticTrackOptions {
  double relative_tolerance = 1e-10;  // on the residual norm, relative to the load's
  int max_iterations = 20000;
};

class StaticTrack {
 public:
  explicit StaticTrack(const track::TrackDynamics& dynamics, StaticTrackOptions options = {});
  // Throws std::runtime_error when conjugate gradients do not converge.
  track::TrackState solve(const std::array<Eigen::VectorXd, 2>& rail_forces) const;
  // The same with the rails' residual flexibility (TrackDynamics::residual()): `contacts` are the
  // point loads behind rail_forces (RailLoads::contact_x_m, contact; their station part is ignored).
  // The supports' forces feed the residual, which moves the stations (solved with them in
  // TrackDynamics::rates); the contacts' residual is an imposed offset. The state carries the
  // loads (TrackState::residual_loads), so that a run starting from it starts in equilibrium.
  track::TrackState solve(const std::array<Eigen::VectorXd, 2>& rail_forces, const std::array<track::RailLoads, 2>& contacts) const;
  int last_iterations() const { return last_iterations_; }

 private:
  Eigen::VectorXd solve_linear(const Eigen::VectorXd& b, Eigen::VectorXd x) const;  // K x = b from x
  Eigen::VectorXd flatten(const track::TrackState& s) const;
  track::TrackState unflatten(const Eigen::VectorXd& x) const;
  Eigen::VectorXd apply(const Eigen::VectorXd& x) const;  // K x
  // The generalised forces of rates (M times the accelerations: the rails' modes are
  // mass-normalised), flattened as x.
  Eigen::VectorXd flatten_forces(const track::TrackRates& r) const;

  const track::TrackDynamics& dynamics_;
  StaticTrackOptions options_;
  Eigen::VectorXd diagonal_;
  std::array<int, 2> modes_{};
  int sleepers_ = 0;
  mutable int last_iterations_ = 0;
};

}  // namespace railvv::simulation
