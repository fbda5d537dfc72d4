// The support forces of the cyclic track in O(81 N) per step instead of the O(N x modes) dense
// products of TrackDynamics::rates: the same equations, summed through the Bloch structure of the
// equally spaced sleepers (the fast path, FastIntegrator with FastRail).
//
// Sleeper i sits at x_i = i L / N on each rail and every free-rail mode is A cos or A sin(2 pi n
// x / L), so at the sleepers a mode only sees the Bloch index p = n mod N, and p and N - p give the
// same cos and opposite sin. In the N real station harmonics (columns of W: cos 2 pi p i / N,
// p = 0..N/2, and sin 2 pi p i / N, 0 < p < N/2; W^T W = D diagonal) the rail's station motion is
// the folded modal coordinates themselves,
//     u = W Z,     Z = sum over modes of w_r q_r e_{col(r)},
// and with the sleepers in the same harmonics (s = W s^) every support element, being the same at
// every station, acts harmonic by harmonic: F^ = -(K U^ + C V^), and the generalised forces are
// Q_r = w_r D_col(r) F^_col(r). No transform at all per step.
//
//   track::BlochSupports supports(track);
//   Eigen::MatrixXd s_h = supports.to_harmonics(state.sleeper);   // 3 x N
//   supports.fold_row(cos_sums, sin_sums, row, U);    // a rail row of U from its modes' sums by p
//   supports.harmonic_forces(U, V, F);                // 9 x N harmonic support forces
//   supports.unfold_row(F, row, cos_factor, sin_factor);   // their generalised forces, by p
//
// For an implicit step, implicit_forces() gives the forces at the end of a step, solved harmonic
// by harmonic against the rails' and sleepers' responses over the step (set_step_response).
//
// Equal, to round-off, to the support terms of TrackDynamics::rates (tests/test_fast_path.cpp,
// through FastRail).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "model/track/track.hpp"
#include "model/track/track_dynamics.hpp"  // Matrix9d

namespace railvv::track {

class BlochSupports {
 public:
  // `static_compliance` (9 x N harmonics, or empty: none): a displacement of the stations that
  // follows their forces at once, the rails' residual flexibility (RailResidual::
  // harmonic_compliance). Every force below then includes it: the station motion U, V given to
  // them is without its share, and F = -(K (U + G F) + C V) is solved per harmonic.
  explicit BlochSupports(const Track& track, const Eigen::MatrixXd& static_compliance = {});

  int sleepers() const { return N_; }
  // The basis: W (N x N, harmonic column at station i: cos 2 pi p i / N for p = 0..N/2, then sin
  // for 0 < p < N/2) and D = W^T W.
  const Eigen::MatrixXd& harmonics() const { return W_; }
  const Eigen::VectorXd& harmonic_norms() const { return D_; }
  // Rows of 3 x N station values to their station harmonics (s^ = s W D^-1) and back (s = s^ W^T).
  Eigen::MatrixXd to_harmonics(const Eigen::MatrixXd& station_rows) const;
  Eigen::MatrixXd to_stations(const Eigen::MatrixXd& harmonic_rows) const;
  // The same into `station_rows`, whose storage is kept when it has the size: a step's whole-state
  // check (FastIntegrator::state) allocates nothing.
  void to_stations(const Eigen::MatrixXd& harmonic_rows, Eigen::MatrixXd& station_rows) const;
  // The support forces in harmonics F (9 x N) from the station harmonics' motion U, V (9 x N:
  // rows 0..2 outer rail w_y, w_z, psi_x, 3..5 inner, 6..8 sleeper y, z, phi).
  void harmonic_forces(const Eigen::MatrixXd& U, const Eigen::MatrixXd& V, Eigen::MatrixXd& F) const;
  // F <- (I + K G)^-1 F per harmonic: forces -(K U + C V) of a motion without the static
  // compliance's share made to include it (nothing without a static compliance).
  void add_static_compliance(Eigen::MatrixXd& F) const;
  // The folding by Bloch index, for kernels that sum the modes by wavenumber (FastRail):
  // `cosine` and `sine` hold, per Bloch index p = n mod N, the sums of A q over the cosine and
  // the sine modes; fold_row() writes row `row` of the harmonics from them (p and N - p meet in
  // one harmonic, the sine ones with opposite signs; sin vanishes at every station for p = 0,
  // N/2). unfold_row() is its transpose with D: per p, the factor of a mode's A in its generalised
  // force under the harmonic forces F (so Q_r = A_r factor[p]).
  void fold_row(const double* cosine, const double* sine, int row, Eigen::MatrixXd& U) const;
  void unfold_row(const Eigen::MatrixXd& F, int row, double* cosine, double* sine) const;
  // The sleepers' accelerations (3 x N, harmonics) under harmonic forces F.
  void sleeper_accelerations(const Eigen::MatrixXd& F, Eigen::MatrixXd& sleeper_acceleration) const;
  // The step's responses: displacement and rate of each rail mode per unit generalised force
  // ramped in over the step, and of a free sleeper per unit acceleration (ExactOscillators'
  // position_ramp() and velocity_ramp()). Precomputes, per Bloch index (its cos and sin harmonics
  // share it), the implicit step's matrix (I + K (G_q + G) + C G_v)^-1, G_q and G_v the station
  // coordinates' response to a harmonic force increment, G the static compliance. Throws
  // std::logic_error where the two differ.
  void set_step_response(const std::array<Eigen::ArrayXd, 2>& rail_position, const std::array<Eigen::ArrayXd, 2>& rail_velocity,
                         double sleeper_position, double sleeper_velocity);
  // F = F_n + M (F* - F_n), M = (I + K (G_q + G) + C G_v)^-1, F* = -(K (U + G F_n) + C V): the
  // forces at the end of the step (linear in the state) from the station harmonics' predicted
  // motion U, V (9 x N) and the forces at the step's start F_n, as one 9 x 27 product per
  // harmonic [I - M - M K G, -M K, -M C] [F_n; U; V].
  void implicit_forces(const Eigen::MatrixXd& old, const Eigen::MatrixXd& U, const Eigen::MatrixXd& V, Eigen::MatrixXd& F) const;
  // F += -M K dU per harmonic: implicit_forces()' answer to a change dU (9 x N) of the predicted
  // station displacement U, for a displacement known only after the forces were solved.
  void add_displacement_response(const Eigen::MatrixXd& dU, Eigen::MatrixXd& F) const;

 private:
  struct RowFold {  // one rail's modes that move one axis row (one family)
    int first = 0, count = 0;
    Eigen::ArrayXi column;  // the station harmonic of each mode
    Eigen::ArrayXd weight;  // +-A, or 0 where the harmonic vanishes at every station
  };
  int N_;
  std::array<std::array<RowFold, 3>, 2> folds_;  // [rail][axis row]
  struct Folding {  // per Bloch index p: the harmonics of its cos and sin, the sin's sign, and
                    // unfold_row()'s factors (D, signed)
    std::vector<int> cos_column, sin_column;
    std::vector<double> sin_sign, cos_factor, sin_factor;
  };
  Folding folding_;
  Eigen::MatrixXd W_;  // N x N: W(i, col) = harmonic col at station i
  Eigen::VectorXd D_;  // W^T W (diagonal)
  Matrix9d K_, C_;
  Eigen::Vector3d inverse_sleeper_inertia_;
  Eigen::MatrixXd G_;                  // the static compliance (9 x N), or empty
  std::vector<Matrix9d> static_solve_;  // per Bloch index p = 0..N/2: (I + K G_p)^-1, with G_
  // Per Bloch index p = 0..N/2 (its cos and sin harmonics share it), set_step_response(): [I - M
  // - M K G, -M K, -M C] (9 x 27, column-major, p after p).
  static constexpr int kImplicitSize = 9 * 27;
  std::vector<double> implicit_;
};

}  // namespace railvv::track
