// The support forces of the cyclic track in O(N log N + modes) per evaluation instead of the
// O(N x modes) dense products of TrackDynamics::rates: the same equations, summed through the
// Bloch structure of the equally spaced sleepers.
//
// Sleeper i sits at x_i = i L / N on each rail and every free-rail mode is A cos or A sin(2 pi n
// x / L), so at the sleepers a mode only sees n mod N: folding the modal coordinates onto
// p = n mod N (weight A for cosine parity, -i A for sine parity),
//     Z_p = sum_{n_r = p mod N} w_r q_r,      u_i = Re sum_p Z_p e^{+2 pi i p i / N},
// is one inverse N-point DFT per rail and axis row; the generalised support forces are its
// adjoint, Q_r = Re(conj(w_r) G_{p_r}) with G = the forward DFT of the station forces. Two real
// transforms share each complex FFT (Eigen's unsupported FFT, kissfft).
//
//   track::BlochSupports supports(track);
//   std::array<Eigen::VectorXd, 2> Q = contact_forces;           // rail modal forces
//   Eigen::MatrixXd sleeper_acceleration;                         // 3 x N
//   supports.add_support_forces(state, Q, sleeper_acceleration);  // Q += -Phi^T (K U + C V)
//
// Equal, to round-off, to the support terms of TrackDynamics::rates (tests/test_fast_path.cpp).
// Holds FFT plans and scratch: one object per integrator, not shared between threads.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <complex>
#include <unsupported/Eigen/FFT>
#include <vector>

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
  using Complex = std::complex<double>;
  struct RowFold {  // one rail's modes that move one axis row (one family)
    int first = 0, count = 0;
    Eigen::ArrayXi p;         // n mod N of each mode
    Eigen::ArrayXcd weight;   // A or -i A
  };
  int N_;
  std::array<std::array<RowFold, 3>, 2> folds_;  // [rail][axis row]
  Matrix9d K_, C_;
  Eigen::Vector3d inverse_sleeper_inertia_;
  Eigen::FFT<double> fft_;
  std::vector<Complex> spectrum_, signal_;
  Eigen::MatrixXd U_, V_, F_;
};

}  // namespace railvv::track
