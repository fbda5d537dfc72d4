#include "verification/sleeper_passing_force.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace railvv::verification {

using cd = std::complex<double>;

double SleeperPassingEstimate::amplitude_N(int k) const { return 2.0 * std::abs(force_N.at(k)); }

double SleeperPassingEstimate::force_N_at(double x_m) const {
  double f = force_N[0].real();
  for (std::size_t k = 1; k < force_N.size(); ++k)
    f += 2.0 * (force_N[k] * std::polar(1.0, 2.0 * std::numbers::pi * double(k) * x_m / bay_m)).real();
  return f;
}

double SleeperPassingEstimate::peak_to_peak_N(int samples) const {
  double lo = force_N_at(0.0), hi = lo;
  for (int i = 1; i < samples; ++i) {
    const double f = force_N_at(bay_m * i / samples);
    lo = std::min(lo, f), hi = std::max(hi, f);
  }
  return hi - lo;
}

SleeperPassingEstimate estimate_sleeper_passing(const SleeperPassingInputs& in) {
  const int K = in.harmonics, S = in.bay_samples;
  if (K < 1 || S <= 4 * K || !(in.bay_m > 0.0) || !(in.speed_m_s > 0.0) || !(in.contact_stiffness_N_per_m > 0.0))
    throw std::invalid_argument("estimate_sleeper_passing: need harmonics >= 1, bay_samples > 4 harmonics, bay, speed and contact stiffness > 0");
  const double w0 = 2.0 * std::numbers::pi * in.speed_m_s / in.bay_m;
  // coefficient[j][n + 2K] = alpha_n(j w0), j = 0..K, n = -2K..2K.
  std::vector<std::vector<cd>> coefficient(K + 1, std::vector<cd>(4 * K + 1));
  std::vector<cd> samples(S);
  for (int j = 0; j <= K; ++j) {
    for (int s = 0; s < S; ++s) samples[s] = in.rail_receptance(in.bay_m * s / S, j * w0);
    for (int n = -2 * K; n <= 2 * K; ++n) {
      cd sum = 0.0;
      for (int s = 0; s < S; ++s) sum += samples[s] * std::polar(1.0, -2.0 * std::numbers::pi * n * s / S);
      coefficient[j][n + 2 * K] = sum / double(S);
    }
  }
  // alpha_n(j w0) for negative j: the receptance of a real system, alpha(x, -w) = conj(alpha(x, w)).
  const auto alpha = [&](int n, int j) {
    return j >= 0 ? coefficient[j][n + 2 * K] : std::conj(coefficient[-j][-n + 2 * K]);
  };
  const auto harmonic = [K](int row) { return row < K ? row - K : row - K + 1; };  // -K..-1, 1..K
  // Unknowns: F_z at rows 0..2K-1, F_y (with `lateral`) at 2K..4K-1, both ordered by harmonic().
  const int n = in.lateral ? 4 * K : 2 * K;
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(n, n);
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(n);
  for (int r = 0; r < 2 * K; ++r) {
    const int k = harmonic(r);
    const double w = k * w0;
    const auto at = [k](auto f, double omega) { return k > 0 ? f(omega) : std::conj(f(-omega)); };
    for (int c = 0; c < 2 * K; ++c) A(r, c) = alpha(k - harmonic(c), harmonic(c));
    A(r, r) += 1.0 / in.contact_stiffness_N_per_m;
    if (in.lateral) {
      // (K_c^-1 + D^-1) on (F_z, F_y), D the wheel's 2x2 dynamic stiffness; the rail's lateral
      // receptance on the diagonal.
      const Eigen::Matrix2cd D = k > 0 ? in.lateral->wheel_dynamic_stiffness(w) : Eigen::Matrix2cd(in.lateral->wheel_dynamic_stiffness(-w).conjugate());
      const Eigen::Matrix2cd Dinv = D.inverse();
      A(r, r) += Dinv(0, 0);
      A(r, 2 * K + r) += Dinv(0, 1);
      A(2 * K + r, r) += Dinv(1, 0);
      A(2 * K + r, 2 * K + r) += Dinv(1, 1) + in.speed_m_s / (cd(0.0, w) * in.lateral->creep_coefficient_N) +
                                 at(in.lateral->rail_receptance, w);
    } else {
      A(r, r) += 1.0 / at(in.wheel_dynamic_stiffness, w);
    }
    b(r) = -alpha(k, 0) * in.static_load_N;
  }
  const Eigen::VectorXcd F = A.partialPivLu().solve(b);
  SleeperPassingEstimate e;
  e.bay_m = in.bay_m;
  e.force_N.assign(K + 1, cd(0.0));
  e.force_N[0] = in.static_load_N;
  for (int k = 1; k <= K; ++k) e.force_N[k] = F(k + K - 1);
  if (in.lateral) {
    e.lateral_force_N.assign(K + 1, cd(0.0));
    for (int k = 1; k <= K; ++k) e.lateral_force_N[k] = F(2 * K + k + K - 1);
  }
  return e;
}

}  // namespace railvv::verification
