// The frequency response of the coupled rail-pad-sleeper-ballast system, solved from the modal rail
// model and the discrete support stations (the same Track the time integration uses).
//
// Method. With support reactions R_i at the N sleepers, the rail response is the free-rail modal
// receptance H times (loads - reactions), and R_i = Z(omega) u_i with Z the 6x6 station stiffness
// (sleeper condensed). Because the sleeper index is a symmetry of the cyclic track (sleeper i sits
// at i d_j on rail j for both rails), H between supports is block-circulant and the discrete
// Fourier transform over the sleeper index splits the 6N support system into N systems of 6
// unknowns: (I + H~(p) Z) u~(p) = F~(p). H~(p) is the alias sum of the modal coefficients over the
// wavenumbers n = +-p (mod N), so one frequency costs O(modes + 6^3 N). The rigid modes (omega = 0)
// are kept apart as bordered unknowns of the p = 0 system, so that omega = 0 (static) is exact.
// With options().residual_flexibility the quasi-static terms A^2/omega_r^2 of the dropped modes
// (their exact kernel, CyclicRail::residual_compliance, as the time domain uses it) and their
// omega^2 terms A^2 omega^2/omega_r^4 (CyclicRail::residual_coefficients) join the modal
// coefficients; their alias sums are formed once, in the constructor.
//
// Loads and probes act on the three rail-axis coordinates the supports see, (w_y, w_z, psi_x):
//
//   auto load = track::AxisLoad::force(track::Side::outer, x0, {0.0, z_head}, {0, 0, 1});  // F_z at head
//   auto probe = track::AxisProbe::displacement(track::Side::outer, x0, {0.0, z_head}, {0, 0, 1});
//   track::CoupledReceptance rec(track, {load}, {probe});
//   std::complex<double> alpha = rec.solve(f_Hz)[0];    // m/N
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "model/track/track.hpp"

namespace railvv::track {

// A unit load at x on a rail: its generalised components on (w_y, w_z, psi_x).
struct AxisLoad {
  Side side = Side::outer;
  double x_m = 0.0;
  Eigen::Vector3d components = Eigen::Vector3d::Zero();
  // Force along `direction` (X_T, Y_T, Z_T; X ignored) at an offset (e_y, e_z) from the rail axis.
  static AxisLoad force(Side side, double x_m, const Eigen::Vector2d& offset_yz_m,
                        const Eigen::Vector3d& direction);
};

// A response: weights . (w_y, w_z, psi_x) at x on a rail.
struct AxisProbe {
  Side side = Side::outer;
  double x_m = 0.0;
  Eigen::Vector3d weights = Eigen::Vector3d::Zero();
  // Displacement along `direction` of the point at offset (e_y, e_z).
  static AxisProbe displacement(Side side, double x_m, const Eigen::Vector2d& offset_yz_m,
                                const Eigen::Vector3d& direction);
};

class CoupledReceptance {
 public:
  CoupledReceptance(const Track& track, std::vector<AxisLoad> loads, std::vector<AxisProbe> probes);
  // Complex response of every probe to all loads acting together, in phase, each of unit size.
  std::vector<std::complex<double>> solve(double f_Hz) const { return solve(f_Hz, track_.station()); }
  // The same rails on other support stations (same sleepers and positions): what a calibration of
  // the pads, sleepers and ballast evaluates, without repeating the rail set-up per candidate.
  std::vector<std::complex<double>> solve(double f_Hz, const SupportStation& station) const;

 private:
  struct Branch {
    double omega2 = 0.0;
    double two_xi_omega = 0.0;
    double amplitude2 = 0.0;
  };
  // The modes of one (rail, family) grouped by wavenumber index n (cosine parity; the sine mode of
  // the same n and branch has the same amplitude, so the pair contributes A^2 cos(k (x - x'))).
  struct FamilyModes {
    std::vector<std::vector<Branch>> by_n;  // flexible branches only
    std::vector<double> k;                  // wavenumber of each n
    double rigid_amplitude = 0.0;           // A of the omega = 0 mode (n = 0)
  };
  using cd = std::complex<double>;

  const FamilyModes& modes(int rail, int family) const { return family_modes_[3 * rail + family]; }
  std::vector<cd> phases(int rail, int family, double x) const;  // e^{i k_n x}

  const Track& track_;
  std::vector<AxisLoad> loads_;
  std::vector<AxisProbe> probes_;
  FamilyModes family_modes_[6];
  // Precomputed e^{i k_n x} per load and per probe, and cos(k_n (x_probe - x_load)).
  std::vector<std::vector<std::vector<cd>>> load_phase_;   // [load][family][n]
  std::vector<std::vector<std::vector<cd>>> probe_phase_;  // [probe][family][n]
  std::vector<std::vector<std::vector<double>>> direct_cos_;  // [probe][load*3+family][n]
  // Residual flexibility, frequency independent: its parts of H~, F~, the probes' reaction sums
  // (reaction = sum_p probe_residual_(jf, p) R~(p)) and the direct terms.
  // Index [order - 1]: the static part, and the part that multiplies omega^2.
  struct Residual {
    Eigen::MatrixXd Ht;                       // 6 x N
    Eigen::MatrixXcd Ft;                      // 6 x N
    std::vector<Eigen::MatrixXcd> probe;      // [probe] 6 x N
    std::vector<Eigen::Matrix<double, 6, 1>> direct;  // [probe] per (rail, family)
  };
  Residual residual_[2];
  void add_residual_flexibility(int order, Residual& r);
  void add_static_residual(Residual& r);  // order 1, from the exact kernel
};

}  // namespace railvv::track
