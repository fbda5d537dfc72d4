// An independent frequency-domain estimate of the sleeper-passing contact force on smooth track:
// a wheel (its dynamic stiffness, e.g. the unsprung mass on the primary suspension) on the
// linearised Hertz spring, rolling at speed V over a rail whose point receptance alpha(x, omega)
// varies periodically along the bay d (the parametric excitation of a periodically supported
// rail). The steady response is periodic in x = V t with the bay, so the contact force is a
// Fourier series F(x) = sum_k F_k e^{i 2 pi k x / d}, solved by harmonic balance:
//
//   F_k (1 / k_H + 1 / D_w(k w0)) + sum_{j != 0} alpha_{k-j}(j w0) F_j = -alpha_k(0) P,  k != 0,
//   F_0 = P (the static load), w0 = 2 pi V / d,
//
// where alpha_n(omega) is the n-th Fourier coefficient over the bay of the point receptance at
// frequency omega (the load and the probe at the contact x). This is the quasi-stationary
// (moving-receptance) reading of the moving load: the rail's response to a force of frequency
// omega at the load's current x is alpha(x, omega) F, the load's travel during the response's
// memory being neglected (valid for V well below the rail's lowest wave speeds; the case's header
// argues it for its track). Time factor e^{i omega t}; displacements and the force positive
// downwards on the rail (compression).
//
// With `lateral` set, the wheel also moves laterally at the contact: its dynamic stiffness is a 2x2
// matrix on (down, +Y at the outer tread, the inner wheel mirrored), the contact's lateral law is
// Kalker's linear creep force, f_y = (f22 / V) i omega (u_y - w_y) on the rail, and the rail's
// lateral receptance (x-independent, mirrored loads) takes the lateral force; per harmonic the
// unknowns are (F_z, F_y) and the vertical rows are as above with the 2x2 wheel.
//
//   SleeperPassingInputs in{0.6, 150 / 3.6, 60e3, k_H, D_w, alpha};
//   SleeperPassingEstimate e = estimate_sleeper_passing(in);
//   e.amplitude_N(1);            // first harmonic (at V / d), zero to peak
//   e.peak_to_peak_N();
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <optional>
#include <functional>
#include <vector>

namespace railvv::verification {

struct SleeperPassingInputs {
  double bay_m = 0.6;
  double speed_m_s = 150.0 / 3.6;
  double static_load_N = 60e3;
  double contact_stiffness_N_per_m = 0.0;  // linearised Hertz: 3/2 C^(2/3) P^(1/3)
  // The wheel's force per unit downward displacement at frequency omega (> 0), e.g.
  // k + i omega c - m omega^2 for a mass on a spring-damper.
  std::function<std::complex<double>(double omega)> wheel_dynamic_stiffness;
  // The rail's point receptance at x in [0, d) (0 over a support) and frequency omega >= 0.
  std::function<std::complex<double>(double x_m, double omega)> rail_receptance;
  // The lateral degree of freedom (empty: vertical only).
  struct Lateral {
    std::function<Eigen::Matrix2cd(double omega)> wheel_dynamic_stiffness;  // on (u_down, u_y)
    double creep_coefficient_N = 0.0;                                        // f22 = G a b c22
    std::function<std::complex<double>(double omega)> rail_receptance;      // lateral, m/N
  };
  std::optional<Lateral> lateral;
  int harmonics = 20;     // K: F_1 .. F_K solved (and their conjugates)
  int bay_samples = 128;  // x samples of alpha over the bay (> 4 K: no aliasing of alpha_{k-j})
};

struct SleeperPassingEstimate {
  double bay_m = 0.0;
  std::vector<std::complex<double>> force_N;  // F_0 .. F_K (vertical)
  std::vector<std::complex<double>> lateral_force_N;  // F_y,1 .. F_y,K at index 1.. (lateral set; [0] = 0)
  double amplitude_N(int k) const;            // 2 |F_k|, k >= 1
  double force_N_at(double x_m) const;        // the series at x (0 over a support)
  double peak_to_peak_N(int samples = 2048) const;
};

// Throws std::invalid_argument for inputs out of range (harmonics < 1, too few samples, d or V <= 0).
SleeperPassingEstimate estimate_sleeper_passing(const SleeperPassingInputs& in);

}  // namespace railvv::verification
