#include "model/excitation/rolling_drop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace railvv::excitation {

namespace {

// Outline samples per node scan: 50 um apart on a 50 mm flat, so that a sampled local maximum
// brackets each of the (at most two) maxima of r(θ) cos(θ - φ), which lie millimetres apart.
constexpr int kScanSamples = 1001;

// The maximum of a unimodal f on [a, b] by golden-section search: the bracket (two scan samples,
// 1e-4 rad) shrinks by 1e13, where f's change from its maximum (~R0 δθ²/2) is far below round-off.
template <class F>
double golden_maximum(F f, double a, double b) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  // Never below a few ulps of the angle, so that the loop ends whatever the bracket.
  const double tolerance =
      std::max(1e-13 * (b - a), 8.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b)));
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  while (b - a > tolerance) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = f(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = f(x1);
    }
  }
  return std::max({f1, f2, f(a), f(b)});
}

}  // namespace

RollingDrop::RollingDrop(const RoundedWheelFlat& flat)
    : flat_(flat), node_spacing_m_(flat.length_m() / (kNodes - 1)), drop_m_(kNodes) {
  const double R0 = flat.radius_m();
  const double half_angle = 0.5 * flat.length_m() / R0;
  auto radius_m = [&](double theta) { return R0 + flat.deviation_at_offset_m(R0 * theta); };
  std::vector<double> theta(kScanSamples), r(kScanSamples), g(kScanSamples);
  for (int i = 0; i < kScanSamples; ++i) {
    theta[i] = half_angle * (2.0 * i / (kScanSamples - 1) - 1.0);
    r[i] = radius_m(theta[i]);
  }
  for (int k = 0; k < kNodes; ++k) {
    const double phi = (-0.5 * flat.length_m() + k * node_spacing_m_) / R0;
    auto height_m = [&](double th) { return radius_m(th) * std::cos(th - phi); };
    for (int i = 0; i < kScanSamples; ++i) g[i] = r[i] * std::cos(theta[i] - phi);
    double h = -INFINITY;
    for (int i = 0; i < kScanSamples; ++i) {
      const bool rises_to = i == 0 || g[i] >= g[i - 1];
      const bool falls_from = i == kScanSamples - 1 || g[i] >= g[i + 1];
      if (!(rises_to && falls_from)) continue;
      const double a = theta[std::max(i - 1, 0)], b = theta[std::min(i + 1, kScanSamples - 1)];
      h = std::max(h, golden_maximum(height_m, a, b));
    }
    drop_m_[k] = R0 - h;
  }
}

double RollingDrop::cell_position(double c, int& cell) const {
  const double u = (c + 0.5 * flat_.length_m()) / node_spacing_m_;
  cell = std::clamp(static_cast<int>(std::floor(u)), 0, kNodes - 2);
  return u - cell;
}

double RollingDrop::deviation_m(double s) const {
  const double c = flat_.circumferential_offset_m(s);
  if (std::abs(c) >= 0.5 * flat_.length_m()) return 0.0;
  int k = 0;
  const double t = cell_position(c, k);
  return -((1.0 - t) * drop_m_[k] + t * drop_m_[k + 1]);
}

double RollingDrop::slope(double s) const {
  const double c = flat_.circumferential_offset_m(s);
  if (std::abs(c) >= 0.5 * flat_.length_m()) return 0.0;
  int k = 0;
  cell_position(c, k);
  return -(drop_m_[k + 1] - drop_m_[k]) / node_spacing_m_;
}

}  // namespace railvv::excitation
