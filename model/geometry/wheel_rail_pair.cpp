#include "model/geometry/wheel_rail_pair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/math/tools/minima.hpp>

#include "model/io/input_error.hpp"

namespace railvv::geometry {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

WheelRailPair::WheelRailPair(Profile wheel, Profile rail, const TrackLayout& layout,
                             double search_step_m)
    : wheel_(std::move(wheel)), rail_(std::move(rail)), layout_(layout), step_(search_step_m) {
  if (wheel_.kind() != ProfileKind::wheel || rail_.kind() != ProfileKind::rail) {
    throw std::invalid_argument("WheelRailPair: expected a wheel and a rail profile");
  }
  samples_ = std::max(3, static_cast<int>(std::ceil((wheel_.s_max() - wheel_.s_min()) / step_)) + 1);
  step_ = (wheel_.s_max() - wheel_.s_min()) / (samples_ - 1);
  // Top of the rail: best grid node, then refined.
  double best = -kInf;
  for (const auto& [s, z] : rail_.nodes()) {
    if (z > best) {
      best = z;
      rail_top_s_ = s;
    }
  }
  const double h = rail_.step();
  const auto top = boost::math::tools::brent_find_minima(
      [&](double s) { return -rail_.evaluate(s).z; }, std::max(rail_.s_min(), rail_top_s_ - 2 * h),
      std::min(rail_.s_max(), rail_top_s_ + 2 * h), 50);
  rail_top_s_ = top.first;
  rail_top_z_ = -top.second;
  // Gauge point: the outermost-to-the-gauge-side... i.e. the point on the gauge side (s < top)
  // where the head is gauge_depth below the top, by bisection between the gauge-side end and the
  // top (the head falls monotonically towards the gauge side there).
  const double target = rail_top_z_ - layout_.gauge_depth_m;
  double lo = rail_.s_min(), hi = rail_top_s_;
  if (rail_.evaluate(lo).z > target) {
    throw std::invalid_argument("rail profile " + rail_.name() + " does not reach " +
                                std::to_string(layout_.gauge_depth_m * 1e3) +
                                " mm below its top on the gauge side: no gauge point");
  }
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    (rail_.evaluate(mid).z > target ? hi : lo) = mid;
  }
  rail_gauge_s_ = 0.5 * (lo + hi);
}

bool WheelRailPair::rail_height(double eta, ProfileSample& out) const {
  const double s = rail_s(eta);
  if (!rail_.contains(s)) return false;
  out = rail_.evaluate(s);
  out.z -= rail_top_z_;
  return true;
}

void WheelRailPair::wheel_point(double s, double eta_shift, double roll, double& eta,
                                double& zeta) const {
  const double c = std::cos(roll), sn = std::sin(roll);
  const double lateral = layout_.taping_half_distance_m() + s;
  const double r = wheel_radius(s);
  eta = eta_shift + c * lateral + sn * r;
  zeta = sn * lateral - c * r;
}

double WheelRailPair::gap(double s, double eta_shift, double roll) const {
  double eta, zeta;
  wheel_point(s, eta_shift, roll, eta, zeta);
  ProfileSample rail;
  if (!rail_height(eta, rail)) return kInf;
  return zeta - rail.z;
}

std::vector<double> WheelRailPair::sample(double eta_shift, double roll) const {
  std::vector<double> g(samples_);
  const double c = std::cos(roll), sn = std::sin(roll);
  const double base = layout_.taping_half_distance_m(), r0 = layout_.taping_radius_m;
  for (int k = 0; k < samples_; ++k) {
    const double s = wheel_.s_min() + k * step_;
    const double lateral = base + s;
    const double r = r0 + wheel_.evaluate(s).z;
    const double eta = eta_shift + c * lateral + sn * r;
    const double zeta = sn * lateral - c * r;
    const double sr = rail_s(eta);
    g[k] = rail_.contains(sr) ? zeta - (rail_.evaluate(sr).z - rail_top_z_) : kInf;
  }
  return g;
}

double WheelRailPair::normal_gap(double s, double eta_shift, double roll, double lift,
                                 double* eta_rail) const {
  const double c = std::cos(roll), sn = std::sin(roll);
  const ProfileSample w = wheel_.evaluate(s);
  const double lateral = layout_.taping_half_distance_m() + s;
  const double r = layout_.taping_radius_m + w.z;
  const double eta_w = eta_shift + c * lateral + sn * r;
  const double zeta_w = sn * lateral - c * r + lift;
  // The wheel's tangent (d eta, d zeta) per unit ds is the rotated (1, -z'); the normal pointing
  // away from the wheel body (down, towards the rail) is the tangent turned clockwise.
  const double te = c + sn * w.dz, tz = sn - c * w.dz;
  const double tn = std::hypot(te, tz);
  const double ne = tz / tn, nz = -te / tn;
  // Newton on f(t) = zeta_w + t nz - rail(eta_w + t ne), from the vertical gap's estimate.
  double t = 0.0;
  ProfileSample rail;
  for (int it = 0; it < 30; ++it) {
    const double eta = eta_w + t * ne;
    if (!rail_height(eta, rail)) return kInf;
    const double f = zeta_w + t * nz - rail.z;
    const double df = nz - rail.dz * ne;
    if (!(std::abs(df) > 1e-12)) return kInf;
    const double step = f / df;
    t -= step;
    if (std::abs(t) > 0.05) return kInf;
    if (std::abs(step) < 1e-13) {
      if (eta_rail) *eta_rail = eta_w + t * ne;
      return t;
    }
  }
  return kInf;
}

GapMinimum WheelRailPair::global_minimum(double eta_shift, double roll) const {
  const auto g = sample(eta_shift, roll);
  const int k = static_cast<int>(std::min_element(g.begin(), g.end()) - g.begin());
  if (!std::isfinite(g[k])) {
    throw InputError("wheel " + wheel_.name() + " is nowhere above rail " + rail_.name() +
                             " (lateral shift " + std::to_string(eta_shift * 1e3) + " mm)");
  }
  const double lo = wheel_.s_min() + std::max(0, k - 1) * step_;
  const double hi = wheel_.s_min() + std::min(samples_ - 1, k + 1) * step_;
  const auto r = boost::math::tools::brent_find_minima(
      [&](double s) { return gap(s, eta_shift, roll); }, lo, hi, 40);
  GapMinimum m;
  m.s_wheel_m = r.first;
  m.gap_m = r.second;
  double zeta;
  wheel_point(m.s_wheel_m, eta_shift, roll, m.eta_m, zeta);
  m.s_rail_m = rail_s(m.eta_m);
  return m;
}

std::vector<GapMinimum> WheelRailPair::contact_candidates(double eta_shift, double roll,
                                                          double lift,
                                                          double min_prominence_m) const {
  std::vector<double> g(samples_);
  for (int k = 0; k < samples_; ++k) {
    g[k] = normal_gap(wheel_.s_min() + k * step_, eta_shift, roll, lift);
  }
  std::vector<GapMinimum> out;
  for (int k = 1; k + 1 < samples_; ++k) {
    if (!(std::isfinite(g[k - 1]) && std::isfinite(g[k + 1]) && g[k] < g[k - 1] &&
          g[k] <= g[k + 1])) {
      continue;
    }
    // Prominence: the lower of the highest gaps met walking each way to a deeper value (no deeper
    // value on a side: that side does not bound it).
    double barrier = kInf;
    for (int dir : {-1, 1}) {
      double top = g[k];
      for (int j = k + dir; j >= 0 && j < samples_; j += dir) {
        top = std::max(top, g[j]);
        if (g[j] < g[k]) {
          barrier = std::min(barrier, top);
          break;
        }
      }
    }
    if (barrier - g[k] < min_prominence_m) continue;
    const double lo = wheel_.s_min() + (k - 1) * step_, hi = wheel_.s_min() + (k + 1) * step_;
    const auto r = boost::math::tools::brent_find_minima(
        [&](double s) { return normal_gap(s, eta_shift, roll, lift); }, lo, hi, 40);
    GapMinimum m;
    m.s_wheel_m = r.first;
    m.gap_m = normal_gap(m.s_wheel_m, eta_shift, roll, lift, &m.eta_m);
    m.s_rail_m = rail_s(m.eta_m);
    if (std::isfinite(m.gap_m)) out.push_back(m);
  }
  return out;
}

}  // namespace railvv::geometry
