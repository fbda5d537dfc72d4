// The support forces of the cyclic track in O(N log N + modes) per evaluation instead of the
// O(N x modes) dense products of TrackDynamics::rates: the same equations, summed through the
// Bloch structure of the equally spaced sleepers.
//
// Sleeper i sits at x_i = i L / N on each rail and every free-rail mode is A cos or A sin(2 pi n
// x / L), so at the sleepers a mode only sees the Bloch index p = n mod N, and p and N - p give the
// same cos and opposite sin. Folding the modal coordinates onto the N real station harmonics
// (cos 2 pi p i / N, p = 0..N/2; sin 2 pi p i / N, 0 < p < N/2),
//     Z = sum over modes of w_r q_r e_{col(r)},      u = W Z,      (W: the N x N real DFT)
// is one N x N product for all rails, rows, displacements and rates together; the generalised
// support forces are its adjoint, Q_r = w_r (W^T F)_{col(r)}. O(modes + N^2) per evaluation
// instead of O(N x modes); for the paper's N = 70 a dense real DFT (one GEMM) is faster than an
// FFT of that mixed-radix length.
//
//   track::BlochSupports supports(track);
//   std::array<Eigen::VectorXd, 2> Q = contact_forces;           // rail modal forces
//   Eigen::MatrixXd sleeper_acceleration;                         // 3 x N
//   supports.add_support_forces(state, Q, sleeper_acceleration);  // Q += -Phi^T (K U + C V)
//
// Equal, to round-off, to the support terms of TrackDynamics::rates (tests/test_fast_path.cpp).
// Holds scratch: one object per integrator, not shared between threads.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "model/track/track.hpp"
#include "model/track/track_dynamics.hpp"

namespace railvv::track {

class BlochSupports {
 public:
  explicit BlochSupports(const Track& track);

  int sleepers() const { return N_; }
  // Station coordinates (rows 0..2 outer rail w_y, w_z, psi_x at each sleeper, 3..5 inner, 6..8
  // sleeper y, z, phi) of the state and their rates: 9 x N each.
  void station_motion(const TrackState& s, Eigen::MatrixXd& U, Eigen::MatrixXd& V);
  // Q[side] += the generalised support forces on the rail modes; the sleepers' accelerations.
  void add_support_forces(const TrackState& s, std::array<Eigen::VectorXd, 2>& Q, Eigen::MatrixXd& sleeper_acceleration);

 private:
  struct RowFold {  // one rail's modes that move one axis row (one family)
    int first = 0, count = 0;
    Eigen::ArrayXi column;  // the station harmonic of each mode
    Eigen::ArrayXd weight;  // +-A, or 0 where the harmonic vanishes at every station
  };
  int N_;
  std::array<std::array<RowFold, 3>, 2> folds_;  // [rail][axis row]
  Eigen::MatrixXd W_;  // N x N: W(i, col) = harmonic col at station i
  Matrix9d K_, C_;
  Eigen::Vector3d inverse_sleeper_inertia_;
  // Scratch: folded coordinates (N x 12: rail, row, q | qdot), station motion, forces, spectra.
  Eigen::MatrixXd Z_, S_, U_, V_, F_, G_;
};

}  // namespace railvv::track
