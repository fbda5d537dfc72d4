#include "euler_ring.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

namespace railvv_independent {

namespace {

using cd = std::complex<double>;

double ring_length_m(const EulerRingTrack& t) { return t.bay_m * t.supports; }

// Distance along the ring folded into [0, L).
double ring_distance_m(double x_m, double L_m) { return std::fmod(std::abs(x_m), L_m); }

// w(x)/F of the free damped ring, from the infinite beam's Green's function summed over its images
// at every multiple of L. The beam's operator EI d4 - i w c d2 - m w^2, c = 2 zeta sqrt(EI m),
// factors as EI (xi^2 + mu1)(xi^2 + mu2) in the wavenumber xi, mu = k^2 (+-sqrt(1 - zeta^2) + i zeta),
// k^4 = m w^2 / EI; by partial fractions G = [e^{-a1|x|}/2a1 - e^{-a2|x|}/2a2] / (EI (mu2 - mu1)),
// a = sqrt(mu) with Re a >= 0 (the outgoing, decaying waves), and each image series is geometric.
class RingGreen {
 public:
  RingGreen(const EulerRingTrack& t, double omega_rad_s) : L_m_(ring_length_m(t)) {
    const double k2 = omega_rad_s * std::sqrt(t.mass_per_length_kg_per_m / t.bending_stiffness_N_m2);
    const double z = t.modal_damping_ratio, c = std::sqrt(1.0 - z * z);
    // Built from its parts so that zeta = 0 keeps Im mu2 = +0: a2 = +i k, the outgoing wave.
    const cd mu1(k2 * c, k2 * z), mu2(-k2 * c, k2 * z);
    a1_ = std::sqrt(mu1);
    a2_ = std::sqrt(mu2);
    scale_ = 1.0 / (t.bending_stiffness_N_m2 * (mu2 - mu1));
  }

  cd operator()(double x_m) const {
    const double r = ring_distance_m(x_m, L_m_);
    return scale_ * (images(a1_, r) / (2.0 * a1_) - images(a2_, r) / (2.0 * a2_));
  }

 private:
  // sum over j of e^{-a |r + j L|}, r in [0, L).
  cd images(cd a, double r) const {
    return (std::exp(-a * r) + std::exp(-a * (L_m_ - r))) / (1.0 - std::exp(-a * L_m_));
  }

  double L_m_;
  cd a1_, a2_, scale_;
};

// The support's dynamic stiffness seen by the rail: pad in series with (sleeper mass on ballast).
cd support_stiffness_N_per_m(const EulerRingTrack& t, double omega_rad_s) {
  const cd pad(t.pad_N_per_m, omega_rad_s * t.pad_Ns_per_m);
  const cd bed = cd(t.ballast_N_per_m, omega_rad_s * t.ballast_Ns_per_m) -
                 omega_rad_s * omega_rad_s * t.sleeper_mass_per_rail_kg;
  return pad * bed / (pad + bed);
}

// Static deflection at x of the free ring under a unit load at 0 with its rigid translation
// taken out (a uniform load -1/L balances it): (2/L) sum_n cos(k_n x) / (EI k_n^4), k_n = 2 pi n / L,
// which is -L^3 B4(x/L) / (24 EI) with the Bernoulli polynomial B4(t) = t^4 - 2t^3 + t^2 - 1/30.
double ring_static_kernel_m_per_N(const EulerRingTrack& t, double x_m) {
  const double L = ring_length_m(t), s = ring_distance_m(x_m, L) / L;
  const double b4 = s * s * (s * s - 2.0 * s + 1.0) - 1.0 / 30.0;
  return -L * L * L * b4 / (24.0 * t.bending_stiffness_N_m2);
}

// The supports paired with their mirror images about the load point, j -> (m - j) mod N with m = 0
// over a support and m = 1 at mid-span: each support's pair, and each pair's first support.
struct MirrorPairs {
  MirrorPairs(int supports, LoadPoint at) : pair_of(supports, -1) {
    const int m = at == LoadPoint::mid_span ? 1 : 0;
    for (int j = 0; j < supports; ++j) {
      if (pair_of[j] >= 0) continue;
      pair_of[j] = pair_of[((m - j) % supports + supports) % supports] = static_cast<int>(first.size());
      first.push_back(j);
    }
  }
  std::vector<int> pair_of;
  std::vector<int> first;
};

double load_x_m(const EulerRingTrack& t, LoadPoint at) { return at == LoadPoint::mid_span ? 0.5 * t.bay_m : 0.0; }

}  // namespace

cd receptance_m_per_N(const EulerRingTrack& t, LoadPoint at, double f_Hz) {
  const double omega = 2.0 * std::numbers::pi * f_Hz, x_load = load_x_m(t, at);
  const RingGreen g(t, omega);
  const cd k_s = support_stiffness_N_per_m(t, omega);
  const int n = t.supports;
  const MirrorPairs pairs(n, at);
  const int unknowns = static_cast<int>(pairs.first.size());
  // u_i + k_s sum_j G(x_i - x_j) u_j = G(x_i - x_load): the support displacements under a unit load,
  // written at each pair's first support (the pair's supports move alike).
  std::vector<cd> g_between(n), g_load(n);
  for (int j = 0; j < n; ++j) g_between[j] = g(j * t.bay_m), g_load[j] = g(j * t.bay_m - x_load);
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Identity(unknowns, unknowns);
  Eigen::VectorXcd load(unknowns);
  for (int p = 0; p < unknowns; ++p) {
    const int i = pairs.first[p];
    for (int j = 0; j < n; ++j) a(p, pairs.pair_of[j]) += k_s * g_between[std::abs(i - j)];
    load(p) = g_load[i];
  }
  const Eigen::VectorXcd u = a.partialPivLu().solve(load);
  cd w = g(0.0);
  for (int j = 0; j < n; ++j) w -= k_s * g_load[j] * u(pairs.pair_of[j]);  // G(x_load - x_j) = G(x_j - x_load)
  return w;
}

double static_receptance_m_per_N(const EulerRingTrack& t, LoadPoint at) {
  const double x_load = load_x_m(t, at);
  const int n = t.supports;
  const MirrorPairs pairs(n, at);
  const int r = static_cast<int>(pairs.first.size());  // the pairs' unknowns, then the ring's rigid translation u_r
  const double k_s = t.pad_N_per_m * t.ballast_N_per_m / (t.pad_N_per_m + t.ballast_N_per_m);
  // u_i = u_r - k_s sum_j g(x_i - x_j) u_j + g(x_i - x_load); the supports carry the load: k_s sum u = 1.
  std::vector<double> g_load(n);
  for (int j = 0; j < n; ++j) g_load[j] = ring_static_kernel_m_per_N(t, j * t.bay_m - x_load);
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(r + 1, r + 1);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(r + 1);
  for (int p = 0; p < r; ++p) {
    const int i = pairs.first[p];
    for (int j = 0; j < n; ++j) a(p, pairs.pair_of[j]) += k_s * ring_static_kernel_m_per_N(t, (i - j) * t.bay_m);
    a(p, r) = -1.0;
    rhs(p) = g_load[i];
  }
  a(r, r) = 0.0;
  for (int j = 0; j < n; ++j) a(r, pairs.pair_of[j]) += k_s;
  rhs(r) = 1.0;
  const Eigen::VectorXd u = a.partialPivLu().solve(rhs);
  double w = u(r) + ring_static_kernel_m_per_N(t, 0.0);
  for (int j = 0; j < n; ++j) w -= k_s * g_load[j] * u(pairs.pair_of[j]);
  return w;
}

double simply_supported_span_Hz(const EulerRingTrack& t) {
  const double k = std::numbers::pi / t.bay_m;
  return k * k * std::sqrt(t.bending_stiffness_N_m2 / t.mass_per_length_kg_per_m) / (2.0 * std::numbers::pi);
}

}  // namespace railvv_independent
