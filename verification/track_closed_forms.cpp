#include "verification/track_closed_forms.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace railvv::verification::track_cf {

using cd = std::complex<double>;

std::pair<double, double> timoshenko_omegas(const Beam& b, double k) {
  const double a = b.rhoA * b.rhoI;
  const double bb = b.rhoA * (b.EI * k * k + b.kGA) + b.rhoI * b.kGA * k * k;
  const double c = b.EI * b.kGA * k * k * k * k;
  const double q = 0.5 * (bb + std::sqrt(bb * bb - 4.0 * a * c));  // no cancellation: bb > 0
  const double w2_upper = q / a, w2_lower = c / q;
  return {std::sqrt(w2_lower), std::sqrt(w2_upper)};
}

double simply_supported_first_Hz(const Beam& b, double d) {
  return timoshenko_omegas(b, std::numbers::pi / d).first / (2.0 * std::numbers::pi);
}

cd Foundation::stiffness(double w) const {
  const cd kp(pad_stiffness, w * pad_damping), kb(ballast_stiffness, w * ballast_damping);
  const cd ms = -w * w * sleeper_mass;
  return kp * (kb + ms) / (kp + kb + ms);
}

cd BeamWaves::operator()(double x) const {
  const double ax = std::abs(x);
  const cd i(0.0, 1.0);
  return amplitude[0] * std::exp(i * wavenumber[0] * ax) + amplitude[1] * std::exp(i * wavenumber[1] * ax);
}

BeamWaves timoshenko_waves(const Beam& b, cd s, double w, double eta) {
  // Fourier transform of the Timoshenko equations with w = W e^{ikx}: W = F Q(k) / P(k),
  // Q = EI k^2 + kGA - rhoI w^2, P = a k^4 + bq k^2 + c.
  const cd EI = b.EI * cd(1.0, eta), kGA = b.kGA * cd(1.0, eta);
  const cd a = kGA * EI;
  const cd q0 = kGA - b.rhoI * w * w;
  const cd sm = s - b.rhoA * w * w;
  const cd bq = -kGA * b.rhoI * w * w + sm * EI;
  const cd c = sm * q0;
  const cd disc = std::sqrt(bq * bq - 4.0 * a * c);
  const cd l1 = (-bq + disc) / (2.0 * a), l2 = (-bq - disc) / (2.0 * a);
  auto root = [](cd l) {
    cd k = std::sqrt(l);
    return k.imag() > 0.0 ? k : -k;
  };
  const cd k1 = root(l1), k2 = root(l2);
  // Q/P = (1/a) [A1/(k^2 - l1) + A2/(k^2 - l2)]; int e^{ik|x|}/(k^2 - l) dk = i pi e^{ik|x|}/k.
  const cd A1 = (EI * l1 + q0) / (l1 - l2), A2 = (EI * l2 + q0) / (l2 - l1);
  const cd i(0.0, 1.0);
  return {{i / (2.0 * a) * A1 / k1, i / (2.0 * a) * A2 / k2}, {k1, k2}};
}

cd timoshenko_foundation_receptance(const Beam& b, cd s, double w, double x) {
  return timoshenko_waves(b, s, w)(x);
}

namespace {

// The Floquet-transformed support problem of periodic_support_receptance at one frequency.
class PeriodicSupports {
 public:
  PeriodicSupports(const Beam& b, double eta, double d, cd k_s, double w, double x_load, double x_probe)
      : g_(timoshenko_waves(b, 0.0, w, eta)), d_(d), k_s_(k_s) {
    if (!(eta > 0.0))
      throw std::invalid_argument("periodic_support_receptance: loss_factor must be > 0 (got " +
                                  std::to_string(eta) + ")");
    // Shift both points by whole bays (the structure is periodic) so that x_load is in [0, d).
    const double shift = d * std::floor(x_load / d);
    x_load_ = x_load - shift;
    const double xp = x_probe - shift;
    probe_bays_ = std::floor(xp / d);
    x_probe_ = xp - d * probe_bays_;
    direct_ = g_(xp - x_load_);
  }
  // The integrand S(mu, x_load) S(-mu, x_probe) / (1 + k_s S(mu, 0)).
  cd operator()(double mu) const {
    // S(-mu, x_probe + j d) = e^{i mu j d} S(-mu, x_probe).
    const cd probe = std::polar(1.0, mu * d_ * probe_bays_) * lattice_sum(-mu, x_probe_);
    return lattice_sum(mu, x_load_) * probe / (1.0 + k_s_ * lattice_sum(mu, 0.0));
  }
  // w(x_probe) from the Floquet integral I = (d / 2 pi) int integrand dmu.
  cd response(cd integral) const { return direct_ - k_s_ * integral; }
  // The free-rail term of a ring of `supports` bays instead: the images of G at multiples of its length.
  cd ring_direct(int supports) const {
    const double L = supports * d_, x = std::fmod(std::abs(x_probe_ + d_ * probe_bays_ - x_load_), L);
    const cd i(0.0, 1.0);
    cd sum(0.0);
    for (int j = 0; j < 2; ++j) {
      const cd k = g_.wavenumber[j], eL = std::exp(i * k * L);
      sum += g_.amplitude[j] * (std::exp(i * k * x) + std::exp(i * k * (L - x))) / (1.0 - eL);
    }
    return sum;
  }
  double bay() const { return d_; }

 private:
  // S(mu, x0) = sum_m G(m d - x0) e^{-i mu m d}, x0 in [0, d): m >= 1 and m <= 0 as geometric series.
  cd lattice_sum(double mu, double x0) const {
    const cd i(0.0, 1.0);
    cd sum(0.0);
    for (int j = 0; j < 2; ++j) {
      const cd k = g_.wavenumber[j];
      const cd q = std::exp(i * (k - mu) * d_);
      sum += g_.amplitude[j] *
             (std::exp(-i * k * x0) * q / (1.0 - q) + std::exp(i * k * x0) / (1.0 - std::exp(i * (k + mu) * d_)));
    }
    return sum;
  }

  BeamWaves g_;
  double d_;
  cd k_s_;
  double x_load_ = 0.0, x_probe_ = 0.0, probe_bays_ = 0.0;
  cd direct_;
};

// Sum of the integrand (period 2 pi / d in mu) at mu_m = 2 pi m / (M d) for m = first,
// first + stride, ... < M: the Bloch wavenumbers of a ring of M bays.
cd trapezoid_sum(const PeriodicSupports& p, int M, int first, int stride) {
  const double two_pi_d = 2.0 * std::numbers::pi / p.bay();
  cd sum(0.0);
  for (int m = first; m < M; m += stride) sum += p(two_pi_d * m / M);
  return sum;
}

}  // namespace

cd periodic_support_receptance(const Beam& b, double eta, double d, cd k_s, double w, double x_load,
                               double x_probe, double rel_tol) {
  const PeriodicSupports p(b, eta, d, k_s, w, x_load, x_probe);
  int M = 64;
  cd sum = trapezoid_sum(p, M, 0, 1);
  cd previous = p.response(sum / double(M));
  for (; M < (1 << 22); M *= 2) {
    sum += trapezoid_sum(p, 2 * M, 1, 2);
    const cd current = p.response(sum / double(2 * M));
    if (std::abs(current - previous) <= rel_tol * std::abs(current)) return current;
    previous = current;
  }
  throw std::runtime_error("periodic_support_receptance: Floquet integral not converged at " +
                           std::to_string(w / (2.0 * std::numbers::pi)) + " Hz");
}

cd periodic_support_receptance_ring(const Beam& b, double eta, double d, cd k_s, double w, double x_load,
                                    double x_probe, int supports) {
  const PeriodicSupports p(b, eta, d, k_s, w, x_load, x_probe);
  return p.ring_direct(supports) - k_s * trapezoid_sum(p, supports, 0, 1) / double(supports);
}

Beam vertical_beam(const track::RailSection& s) {
  const double G = s.youngs_modulus_Pa / (2.0 * (1.0 + s.poisson_ratio));
  return {s.youngs_modulus_Pa * s.second_moment_vertical_m4, s.shear_coefficient_vertical * G * s.area_m2,
          s.density_kg_per_m3 * s.area_m2, s.density_kg_per_m3 * s.second_moment_vertical_m4};
}

Foundation support_per_rail(const track::TrackOptions& o) {
  return {o.per_rail_seat(o.pad_stiffness_N_per_m), o.per_rail_seat(o.pad_damping_Ns_per_m), 0.5 * o.sleeper_mass_kg,
          o.per_rail_seat(o.ballast_stiffness_N_per_m), o.per_rail_seat(o.ballast_damping_Ns_per_m)};
}

double euler_bernoulli_static_receptance(double EI, double s) {
  const double beta = std::pow(s / (4.0 * EI), 0.25);
  return beta / (2.0 * s);
}

double argmax(const std::function<double(double)>& g, double lo, double hi, int points) {
  double best_f = lo, best = g(lo);
  const double step = (hi - lo) / (points - 1);
  for (int i = 1; i < points; ++i) {
    const double f = lo + i * step, v = g(f);
    if (v > best) best = v, best_f = f;
  }
  double a = std::max(lo, best_f - step), c = std::min(hi, best_f + step);
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = c - r * (c - a), x2 = a + r * (c - a), g1 = g(x1), g2 = g(x2);
  for (int it = 0; it < 80 && c - a > 1e-9 * std::abs(best_f); ++it) {
    if (g1 > g2) {
      c = x2, x2 = x1, g2 = g1, x1 = c - r * (c - a), g1 = g(x1);
    } else {
      a = x1, x1 = x2, g1 = g2, x2 = a + r * (c - a), g2 = g(x2);
    }
  }
  return 0.5 * (a + c);
}

double p2_resonance_Hz(const std::function<cd(double)>& alpha, double m, double lo, double hi) {
  return argmax(
      [&](double f) {
        const double w = 2.0 * std::numbers::pi * f;
        return 1.0 / std::abs(alpha(f) - 1.0 / (m * w * w));
      },
      lo, hi);
}

track::TrackOptions smeared_supports(int factor, track::TrackOptions base) {
  track::TrackOptions o = std::move(base);
  o.sleepers *= factor;
  o.sleeper_spacing_m /= factor;
  o.pad_stiffness_N_per_m /= factor;
  o.pad_damping_Ns_per_m /= factor;
  o.ballast_stiffness_N_per_m /= factor;
  o.ballast_damping_Ns_per_m /= factor;
  o.sleeper_mass_kg /= factor;
  o.sleeper_roll_inertia_kg_m2 /= factor;
  o.lateral.pad_stiffness_N_per_m /= factor;
  o.lateral.pad_damping_Ns_per_m /= factor;
  o.lateral.ballast_stiffness_N_per_m /= factor;
  o.lateral.ballast_damping_Ns_per_m /= factor;
  o.lateral.pad_roll_stiffness_Nm_per_rad /= factor;
  o.lateral.pad_roll_damping_Nms_per_rad /= factor;
  return o;
}

}  // namespace railvv::verification::track_cf
