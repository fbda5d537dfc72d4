#include "model/track/cyclic_rail.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace railvv::track {

const char* to_string(Family f) {
  switch (f) {
    case Family::lateral: return "lateral";
    case Family::vertical: return "vertical";
    case Family::torsion: return "torsion";
  }
  return "?";
}

Eigen::Vector2d CyclicRail::bending_eigenvalues(const FamilyConstants& c, double k) {
  // omega^2 solves rhoA rhoI w^4 - (rhoA (EI k^2 + kGA) + rhoI kGA k^2) w^2 + kGA EI k^4 = 0.
  // The small root from the product of the roots, so that it keeps full relative accuracy.
  const double k2 = k * k;
  const double trace = c.stiffness_shear * k2 / c.inertia_translation +
                       (c.stiffness_bending * k2 + c.stiffness_shear) / c.inertia_rotation;
  const double det = c.stiffness_shear * c.stiffness_bending * k2 * k2 /
                     (c.inertia_translation * c.inertia_rotation);
  const double upper = 0.5 * (trace + std::sqrt(std::max(trace * trace - 4.0 * det, 0.0)));
  return {det / upper, upper};
}

CyclicRail::CyclicRail(const RailSection& section, double length_m, double max_frequency_Hz,
                       double modal_damping)
    : section_(section), length_m_(length_m), modal_damping_(modal_damping) {
  if (!(length_m > 0.0)) throw std::invalid_argument("cyclic rail length must be > 0");
  const double E = section.youngs_modulus_Pa, G = section.shear_modulus_Pa();
  const double rho = section.density_kg_per_m3, A = section.area_m2;
  constants_[index_of(Family::vertical)] = {E * section.second_moment_vertical_m4,
                                            section.shear_coefficient_vertical * G * A, rho * A,
                                            rho * section.second_moment_vertical_m4};
  constants_[index_of(Family::lateral)] = {E * section.second_moment_lateral_m4,
                                           section.shear_coefficient_lateral * G * A, rho * A,
                                           rho * section.second_moment_lateral_m4};
  constants_[index_of(Family::torsion)] = {G * section.torsion_constant_m4, 0.0,
                                           rho * section.polar_moment_m4, 0.0};
  const double omega_max = 2.0 * std::numbers::pi * max_frequency_Hz;
  omega_max_ = omega_max;
  add_bending(Family::lateral, omega_max);
  add_bending(Family::vertical, omega_max);
  add_torsion(omega_max);
  // The first flexible mode (n = 1, lowest branch of any family) must lie below the cut-off.
  const double k1 = 2.0 * std::numbers::pi / length_m;
  double first = std::sqrt(bending_eigenvalues(constants(Family::lateral), k1)(0));
  first = std::min(first, std::sqrt(bending_eigenvalues(constants(Family::vertical), k1)(0)));
  first = std::min(first, k1 * std::sqrt(constants(Family::torsion).stiffness_bending /
                                         constants(Family::torsion).inertia_translation));
  if (omega_max <= first) {
    std::ostringstream o;
    o << "track.max_frequency_Hz = " << max_frequency_Hz
      << " Hz is below the first flexible mode of the " << length_m << " m cyclic rail ("
      << first / (2.0 * std::numbers::pi) << " Hz)";
    throw std::invalid_argument(o.str());
  }
}

namespace {
// Mass-normalised amplitudes (A, B) of bending branch b at wavenumber index n (cosine parity).
Eigen::Vector2d bending_amplitudes(const FamilyConstants& c, double k, int n, int b,
                                   double lambda, double length_m) {
  double a_amp = 0.0, b_amp = 0.0;
  if (n == 0) {
    (b == 0 ? a_amp : b_amp) = 1.0;
  } else {
    // First row: (kGA k^2 - rhoA w^2) A + kGA k B = 0; pick A = kGA k, B = rhoA w^2 - kGA k^2.
    a_amp = c.stiffness_shear * k;
    b_amp = c.inertia_translation * lambda - c.stiffness_shear * k * k;
  }
  const double norm2 = c.inertia_translation * a_amp * a_amp + c.inertia_rotation * b_amp * b_amp;
  const double scale = std::sqrt((n == 0 ? 1.0 : 2.0) / (length_m * norm2));
  return {a_amp * scale, b_amp * scale};
}
}  // namespace

void CyclicRail::add_bending(Family f, double omega_max) {
  const FamilyConstants& c = constants(f);
  const double two_pi_over_L = 2.0 * std::numbers::pi / length_m_;
  for (int n = 0;; ++n) {
    const double k = two_pi_over_L * n;
    const Eigen::Vector2d lambda = bending_eigenvalues(c, k);
    if (std::sqrt(std::max(lambda(0), 0.0)) >= omega_max) break;
    for (int b = 0; b < 2; ++b) {
      const double omega = n == 0 && b == 0 ? 0.0 : std::sqrt(lambda(b));
      if (omega >= omega_max) continue;
      const Eigen::Vector2d amp = bending_amplitudes(c, k, n, b, lambda(b), length_m_);
      for (Parity p : {Parity::cosine, Parity::sine}) {
        // n = 0: the translation only has a cosine form, the rotation only a sine form.
        if (n == 0 && (b == 0) != (p == Parity::cosine)) continue;
        modes_.push_back({f, n, b, p, k, omega, amp(0), amp(1)});
      }
      max_n_[index_of(f)] = std::max(max_n_[index_of(f)], n);
    }
  }
}

std::vector<double> CyclicRail::residual_coefficients(Family f, int order) const {
  const int n_res = kResidualWavenumberFactor * (max_n_[index_of(f)] + 1);
  std::vector<double> res(n_res + 1, 0.0);
  const FamilyConstants& c = constants(f);
  const double two_pi_over_L = 2.0 * std::numbers::pi / length_m_;
  for (int n = 1; n <= n_res; ++n) {
    const double k = two_pi_over_L * n;
    if (f == Family::torsion) {
      const double omega2 = k * k * c.stiffness_bending / c.inertia_translation;
      if (omega2 >= omega_max_ * omega_max_)
        res[n] = 2.0 / (length_m_ * c.inertia_translation * std::pow(omega2, order));
      continue;
    }
    const Eigen::Vector2d lambda = bending_eigenvalues(c, k);
    for (int b = 0; b < 2; ++b) {
      if (lambda(b) < omega_max_ * omega_max_) continue;
      const double a = bending_amplitudes(c, k, n, b, lambda(b), length_m_)(0);
      res[n] += a * a / std::pow(lambda(b), order);
    }
  }
  return res;
}

namespace {
// The cosine series sum over n >= 1 of cos(n t) / n^2 and cos(n t) / n^4, for t in [0, 2 pi]
// (Bernoulli polynomials: Abramowitz & Stegun 23.1.18).
double cosine_series_2(double t) {
  constexpr double pi = std::numbers::pi;
  return pi * pi / 6.0 - pi * t / 2.0 + t * t / 4.0;
}
double cosine_series_4(double t) {
  constexpr double pi = std::numbers::pi;
  const double t2 = t * t;
  return std::pow(pi, 4) / 90.0 - pi * pi * t2 / 12.0 + pi * t2 * t / 12.0 - t2 * t2 / 48.0;
}
}  // namespace

double CyclicRail::static_flexibility(Family f, double dx) const {
  // Wavenumber n >= 1 holds (2 / L) [K(k)^-1]_ww cos(k dx) of the Timoshenko (or torsion)
  // operator, 1 / (kGA k^2) + 1 / (EI k^4) (torsion: 1 / (GJ k^2)); their sums over n are the
  // cosine series above.
  const double two_pi = 2.0 * std::numbers::pi;
  double t = std::fmod(two_pi * dx / length_m_, two_pi);
  if (t < 0.0) t += two_pi;
  const FamilyConstants& c = constants(f);
  const double a2 = std::pow(length_m_ / two_pi, 2);
  const double series = f == Family::torsion ? a2 * cosine_series_2(t) / c.stiffness_bending
                                             : a2 * cosine_series_2(t) / c.stiffness_shear +
                                                   a2 * a2 * cosine_series_4(t) / c.stiffness_bending;
  return 2.0 / length_m_ * series;
}

double CyclicRail::residual_compliance(Family f, double dx) const {
  double kept = 0.0;
  for (const RailMode& m : modes_) {
    if (m.family != f || m.n == 0 || m.parity != Parity::cosine) continue;
    const double a = m.displacement_amplitude;
    kept += a * a / (m.omega_rad_s * m.omega_rad_s) * std::cos(m.wavenumber_per_m * dx);
  }
  return static_flexibility(f, dx) - kept;
}

void CyclicRail::add_torsion(double omega_max) {
  const FamilyConstants& c = constants(Family::torsion);
  const double wave_speed = std::sqrt(c.stiffness_bending / c.inertia_translation);
  const double two_pi_over_L = 2.0 * std::numbers::pi / length_m_;
  for (int n = 0;; ++n) {
    const double k = two_pi_over_L * n;
    const double omega = k * wave_speed;
    if (omega >= omega_max) break;
    const double amp = std::sqrt((n == 0 ? 1.0 : 2.0) / (length_m_ * c.inertia_translation));
    modes_.push_back({Family::torsion, n, 0, Parity::cosine, k, omega, amp, 0.0});
    if (n > 0) modes_.push_back({Family::torsion, n, 0, Parity::sine, k, omega, amp, 0.0});
    max_n_[index_of(Family::torsion)] = n;
  }
}

void CyclicRail::shapes(double x, ModeShapes& out) const {
  out.value.setZero(5, mode_count());
  out.slope.setZero(5, mode_count());
  for (int r = 0; r < mode_count(); ++r) {
    const RailMode& m = modes_[r];
    const double k = m.wavenumber_per_m;
    const double ck = std::cos(k * x), sk = std::sin(k * x);
    // c(x), s(x) of the header and their derivatives.
    const bool cosine = m.parity == Parity::cosine;
    const double c = cosine ? ck : sk, dc = cosine ? -k * sk : k * ck;
    const double s = cosine ? sk : -ck, ds = cosine ? k * ck : k * sk;
    switch (m.family) {
      case Family::vertical:
        out.value(RailAxis::wz, r) = m.displacement_amplitude * c;
        out.slope(RailAxis::wz, r) = m.displacement_amplitude * dc;
        out.value(RailAxis::psiy, r) = -m.rotation_amplitude * s;
        out.slope(RailAxis::psiy, r) = -m.rotation_amplitude * ds;
        break;
      case Family::lateral:
        out.value(RailAxis::wy, r) = m.displacement_amplitude * c;
        out.slope(RailAxis::wy, r) = m.displacement_amplitude * dc;
        out.value(RailAxis::psiz, r) = m.rotation_amplitude * s;
        out.slope(RailAxis::psiz, r) = m.rotation_amplitude * ds;
        break;
      case Family::torsion:
        out.value(RailAxis::psix, r) = m.displacement_amplitude * c;
        out.slope(RailAxis::psix, r) = m.displacement_amplitude * dc;
        break;
    }
  }
}

AxisVector CyclicRail::axis(double x, const Eigen::VectorXd& q) const {
  ModeShapes phi(mode_count());
  shapes(x, phi);
  return phi.value * q;
}

std::string CyclicRail::summary() const {
  int count[3] = {0, 0, 0};
  for (const auto& m : modes_) ++count[index_of(m.family)];
  std::ostringstream o;
  o << "cyclic rail L = " << length_m_ << " m: " << mode_count() << " modes (lateral "
    << count[0] << ", vertical " << count[1] << ", torsion " << count[2] << "), modal damping "
    << modal_damping_;
  return o.str();
}

}  // namespace railvv::track
