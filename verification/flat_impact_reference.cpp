#include "verification/flat_impact_reference.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace railvv::verification {

namespace {

struct State {
  double y = 0.0, v = 0.0;
};

double normal_force(const FlatImpactInputs::Point& p, double approach_m) {
  const double delta = approach_m * std::cos(p.gamma_rad) - p.gap_m;
  return delta > 0.0 ? p.hertz_C * std::pow(delta, 1.5) : 0.0;
}

}  // namespace

StaticContact static_contact(const std::vector<FlatImpactInputs::Point>& points, double load_N) {
  const auto vertical = [&](double a) {
    double F = 0.0;
    for (const auto& p : points) F += normal_force(p, a) * std::cos(p.gamma_rad);
    return F;
  };
  // F(a) increases with a: bisection on [0, hi] with F(hi) > load.
  double lo = 0.0, hi = 1e-6;
  while (vertical(hi) < load_N) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) (vertical(0.5 * (lo + hi)) < load_N ? lo : hi) = 0.5 * (lo + hi);
  StaticContact c;
  c.approach_m = 0.5 * (lo + hi);
  for (const auto& p : points) c.normal_N.push_back(normal_force(p, c.approach_m));
  return c;
}

FlatImpactResult simulate_flat_impact(const FlatImpactInputs& in) {
  bool points_ok = !in.points.empty();
  for (const auto& p : in.points) points_ok = points_ok && p.hertz_C > 0.0 && p.gap_m >= 0.0;
  if (!(in.mass_kg > 0.0) || !(in.static_load_N > 0.0) || !points_ok || !(in.speed_m_s > 0.0) || !(in.step_s > 0.0) ||
      !(in.duration_s > 0.0))
    throw std::invalid_argument("simulate_flat_impact: mass, static load, every point's Hertz C, speed, step and duration must be > 0 (gaps >= 0)");
  const auto vertical_force = [&](double a) {
    double F = 0.0;
    for (const auto& p : in.points) F += normal_force(p, a) * std::cos(p.gamma_rad);
    return F;
  };
  const double y0 = static_contact(in.points, in.static_load_N).approach_m;
  const double centre_m = in.wheel_radius_m * in.flat_angle_rad;
  const auto deviation = [&](double t) {
    const double c = in.speed_m_s * t - centre_m;
    return std::abs(c) > 0.5 * in.flat_length_m ? 0.0
                                                 : -0.5 * in.flat_depth_m * (1.0 + std::cos(2.0 * std::numbers::pi * c / in.flat_length_m));
  };
  const auto force = [&](double t, double y) { return vertical_force(y + deviation(t)); };
  const auto rate = [&](double t, const State& s) {
    const double a = (in.static_load_N - force(t, s.y) - in.suspension_stiffness_N_per_m * (s.y - y0) -
                      in.suspension_damping_Ns_per_m * s.v) / in.mass_kg;
    return State{s.v, a};
  };
  FlatImpactResult r;
  State s{y0, 0.0};
  const double h = in.step_s;
  const long steps = std::lround(in.duration_s / h);
  for (long i = 0; i <= steps; ++i) {
    const double t = i * h, F = force(t, s.y);
    if (r.loss_s < 0.0 && F == 0.0) r.loss_s = t;
    if (r.loss_s >= 0.0 && r.recontact_s < 0.0 && F > 0.0) r.recontact_s = t;
    if (r.loss_s >= 0.0 && F > r.peak_N) r.peak_N = F, r.peak_s = t;
    if (i % 10 == 0) r.t_s.push_back(t), r.force_N.push_back(F);
    const State k1 = rate(t, s);
    const State k2 = rate(t + 0.5 * h, {s.y + 0.5 * h * k1.y, s.v + 0.5 * h * k1.v});
    const State k3 = rate(t + 0.5 * h, {s.y + 0.5 * h * k2.y, s.v + 0.5 * h * k2.v});
    const State k4 = rate(t + h, {s.y + h * k3.y, s.v + h * k3.v});
    s.y += h / 6.0 * (k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y);
    s.v += h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  }
  return r;
}

}  // namespace railvv::verification
