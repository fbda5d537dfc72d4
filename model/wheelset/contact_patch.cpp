#include "model/wheelset/contact_patch.hpp"

#include <cmath>
#include <numbers>

#include "model/wheelset/mode_sampler.hpp"

namespace railvv::wheelset {

const std::array<PatchNode, kPatchNodes>& hertz_patch_nodes() {
  // On the unit disc the weight is sqrt(1 - rho^2) rho drho dphi. In t = rho^2 the radial weight
  // is sqrt(1 - t) / 2 on [0, 1]; its two-point Gauss-Jacobi rule has the nodes of the orthogonal
  // polynomial t^2 - 8/9 t + 8/63 (from the moments B(k + 1, 3/2) = 2/3, 4/15, 16/105, 32/315),
  // exact to degree 3 in t. Six equally spaced angles integrate cos(k phi), sin(k phi) exactly
  // for k < 6, so every monomial x^i s^j of degree i + j <= 5 is integrated exactly.
  static const std::array<PatchNode, kPatchNodes> nodes = [] {
    const double root = std::sqrt(64.0 / 81.0 - 32.0 / 63.0);
    const double t[2] = {4.0 / 9.0 - 0.5 * root, 4.0 / 9.0 + 0.5 * root};
    // Weights of the rule for the normalised weight 3/2 sqrt(1 - t): w0 + w1 = 1, w0 t0 + w1 t1 = 2/5.
    const double w1 = (0.4 - t[0]) / (t[1] - t[0]), w[2] = {1.0 - w1, w1};
    std::array<PatchNode, kPatchNodes> out{};
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 6; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / 6.0, rho = std::sqrt(t[i]);
        out[6 * i + k] = {rho * std::cos(phi), rho * std::sin(phi), w[i] / 6.0};
      }
    return out;
  }();
  return nodes;
}

PointModes contact_modes(const ModeSampler& sampler, const geometry::WheelsetSection& section, double y_m,
                         double theta_rad, const ContactPatch* patch) {
  if (!patch) return sampler.at_meridian(y_m, section.outer_radius_at(y_m), theta_rad);
  const double r = section.outer_radius_at(y_m);
  // The outline's slope at the centre turns the arc offset s into a y offset (central difference
  // over 0.1 mm: the outline is piecewise smooth at that scale).
  const double h = 0.5e-4;
  const double slope = (section.outer_radius_at(y_m + h) - section.outer_radius_at(y_m - h)) / (2.0 * h);
  const double dy_per_s = 1.0 / std::sqrt(1.0 + slope * slope);
  const auto stacked = hertz_mean(*patch, [&](double x, double s) {
    const double y = y_m + s * dy_per_s;
    const PointModes p = sampler.at_meridian(y, section.outer_radius_at(y), theta_rad + x / r);
    Eigen::Matrix<double, 6, Eigen::Dynamic> both(6, p.phi.cols());
    both << p.phi, p.L_phi;
    return both;
  });
  PointModes out;
  out.phi = stacked.topRows<3>();
  out.L_phi = stacked.bottomRows<3>();
  return out;
}

}  // namespace railvv::wheelset
