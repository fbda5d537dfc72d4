#include "model/contact/contact_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <boost/math/tools/roots.hpp>

#include "model/contact/hertz.hpp"
#include "model/geometry/profile_io.hpp"
#include "model/geometry/s1002.hpp"
#include "model/geometry/uic60_rail.hpp"

namespace railvv::contact {

using geometry::GapMinimum;
using geometry::Profile;
using geometry::ProfileKind;
using geometry::Side;

const char* to_string(PointKind kind) {
  switch (kind) {
    case PointKind::tread: return "tread";
    case PointKind::flange_root: return "flange_root";
    case PointKind::flange: return "flange";
  }
  return "?";
}

PointKind classify(double gamma_rad) {
  if (gamma_rad < 0.1) return PointKind::tread;
  if (gamma_rad > 0.9) return PointKind::flange;
  return PointKind::flange_root;
}

std::string ContactOptions::summary() const {
  std::ostringstream s;
  s << "contact: wheel " << wheel_profile << ", rail " << rail_profile << " (inclination "
    << rail_inclination << "), gauge " << layout.gauge_m << " m, flange back "
    << layout.flange_back_m << " m, taping radius " << layout.taping_radius_m << " m, E "
    << youngs_modulus_Pa << " Pa, nu " << poisson_ratio << ", friction " << friction << ", law "
    << (creep_law == CreepLaw::fastsim ? "fastsim" : "shen-hedrick-elkins") << ", table y "
    << lateral_min_m << " .. " << lateral_max_m << " step " << lateral_step_m << " m"
    << (penetration == PenetrationIncrement::material_points ? ", penetration increments on material points" : "");
  return s.str();
}

Profile load_wheel_profile(const ContactOptions& o) {
  if (o.wheel_profile == "S1002") return geometry::make_s1002_wheel();
  geometry::ProfileFitOptions fit;
  fit.bandwidth_m = o.wheel_profile_smoothing_m;
  return geometry::read_profile(o.wheel_profile, ProfileKind::wheel, fit);
}

Profile load_rail_profile(const ContactOptions& o) {
  if (o.rail_profile == "UIC60") return geometry::make_uic60_rail(o.rail_inclination);
  return geometry::read_profile(o.rail_profile, ProfileKind::rail);
}

ContactTable ContactTable::build(const ContactOptions& options) {
  return build(options, load_wheel_profile(options), load_rail_profile(options));
}

namespace {

struct Builder {
  const ContactOptions& o;
  const geometry::WheelRailPair& pair;
  const KalkerTable& kalker;
  double e_star;

  // Roll that gives both wheels the same minimum gap at wheelset displacement y.
  double solve_roll(double y) const {
    auto f = [&](double roll) {
      return pair.global_minimum(y, roll).gap_m - pair.global_minimum(-y, -roll).gap_m;
    };
    double lo = -0.05, hi = 0.05;
    const double flo = f(lo), fhi = f(hi);
    if (!(flo < 0.0 && fhi > 0.0)) {
      throw std::runtime_error("contact table: no wheelset roll in [-0.05, 0.05] rad brings both "
                               "wheels into contact at y = " + std::to_string(y * 1e3) + " mm");
    }
    boost::math::tools::eps_tolerance<double> tol(44);
    std::uintmax_t iters = 100;
    const auto r = boost::math::tools::toms748_solve(f, lo, hi, flo, fhi, tol, iters);
    return 0.5 * (r.first + r.second);
  }

  // The point data of one normal-gap minimum, `gap` its distance beyond the geometric point's.
  bool point(const GapMinimum& m, double gap, ContactPoint& p) const {
    const geometry::ProfileSample rail = pair.rail().evaluate(m.s_rail_m);
    const geometry::ProfileSample wheel = pair.wheel().evaluate(m.s_wheel_m);
    p.active = true;
    p.gamma_rad = std::atan(rail.dz);
    p.kind = classify(p.gamma_rad);
    p.delta_m = gap;
    p.y_wheel_m = m.s_wheel_m;
    p.y_rail_m = m.s_rail_m - pair.rail_top_s();
    p.eta_m = m.eta_m;
    p.rolling_radius_m = pair.wheel_radius(m.s_wheel_m);
    p.wheel_transverse_curvature = Profile::convex_curvature(wheel);
    p.rail_transverse_curvature = Profile::convex_curvature(rail);
    p.wheel_longitudinal_curvature =
        1.0 / (p.rolling_radius_m * std::sqrt(1.0 + wheel.dz * wheel.dz));
    const double A = 0.5 * p.wheel_longitudinal_curvature;
    const double B = 0.5 * (p.wheel_transverse_curvature + p.rail_transverse_curvature);
    // A local minimum of the gap has B >= 0; B ~ 0 is a point just born at an inflection of the
    // gap, where the surfaces are conformal and Hertz does not apply: not a potential point yet.
    if (!(B > 1e-3 * A)) return false;
    const HertzShape shape = hertz_shape(A, B);
    const HertzContact h = hertz_contact(shape, A, B, e_star, o.reference_load_N);
    p.hertz_C = h.stiffness_C;
    p.a_ref_m = h.a_m;
    p.b_ref_m = h.b_m;
    p.approach_ref_m = h.approach_m;
    const KalkerCoefficients k = kalker.at(h.a_m / h.b_m, o.poisson_ratio);
    p.c11 = k.c11;
    p.c22 = k.c22;
    p.c23 = k.c23;
    return true;
  }
};

// Keeps each branch of local minima in the same slot from row to row.
void assign_slots(const std::vector<ContactPoint>& found, const WheelContactGeometry* previous,
                  WheelContactGeometry& out, int& dropped) {
  out = WheelContactGeometry{};
  std::vector<int> slot_of(found.size(), -1);
  std::array<bool, kMaxContactPoints> taken{};
  if (previous) {
    struct Pair {
      double d;
      int f, s;
    };
    std::vector<Pair> pairs;
    for (int f = 0; f < static_cast<int>(found.size()); ++f) {
      for (int s = 0; s < kMaxContactPoints; ++s) {
        if (!previous->points[s].active) continue;
        const double d = std::abs(found[f].y_wheel_m - previous->points[s].y_wheel_m);
        if (d < 5e-3) pairs.push_back({d, f, s});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    for (const auto& p : pairs) {
      if (slot_of[p.f] < 0 && !taken[p.s]) {
        slot_of[p.f] = p.s;
        taken[p.s] = true;
      }
    }
  }
  // New branches, deepest first, into free slots.
  std::vector<int> order(found.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return found[a].delta_m < found[b].delta_m; });
  for (int f : order) {
    if (slot_of[f] >= 0) continue;
    int s = 0;
    while (s < kMaxContactPoints && taken[s]) ++s;
    if (s == kMaxContactPoints) {
      ++dropped;
      continue;
    }
    slot_of[f] = s;
    taken[s] = true;
  }
  for (size_t f = 0; f < found.size(); ++f) {
    if (slot_of[f] < 0) continue;
    out.points[slot_of[f]] = found[f];
    out.sin_gamma[slot_of[f]] = std::sin(found[f].gamma_rad);
    out.cos_gamma[slot_of[f]] = std::cos(found[f].gamma_rad);
  }
}

ContactPoint lerp(const ContactPoint& a, const ContactPoint& b, double t) {
  auto l = [t](double x, double y) { return x + t * (y - x); };
  ContactPoint p;
  p.active = true;
  p.kind = t < 0.5 ? a.kind : b.kind;
  p.gamma_rad = l(a.gamma_rad, b.gamma_rad);
  p.dR_m = l(a.dR_m, b.dR_m);
  p.delta_m = l(a.delta_m, b.delta_m);
  p.y_wheel_m = l(a.y_wheel_m, b.y_wheel_m);
  p.y_rail_m = l(a.y_rail_m, b.y_rail_m);
  p.eta_m = l(a.eta_m, b.eta_m);
  p.rolling_radius_m = l(a.rolling_radius_m, b.rolling_radius_m);
  p.wheel_transverse_curvature = l(a.wheel_transverse_curvature, b.wheel_transverse_curvature);
  p.rail_transverse_curvature = l(a.rail_transverse_curvature, b.rail_transverse_curvature);
  p.wheel_longitudinal_curvature =
      l(a.wheel_longitudinal_curvature, b.wheel_longitudinal_curvature);
  p.hertz_C = l(a.hertz_C, b.hertz_C);
  p.a_ref_m = l(a.a_ref_m, b.a_ref_m);
  p.b_ref_m = l(a.b_ref_m, b.b_ref_m);
  p.approach_ref_m = l(a.approach_ref_m, b.approach_ref_m);
  p.c11 = l(a.c11, b.c11);
  p.c22 = l(a.c22, b.c22);
  p.c23 = l(a.c23, b.c23);
  return p;
}

}  // namespace

ContactTable ContactTable::build(const ContactOptions& o, Profile wheel, Profile rail) {
  if (!(o.lateral_step_m > 0.0) || !(o.lateral_max_m > o.lateral_min_m)) {
    throw std::invalid_argument("contact table: need lateral_max_m > lateral_min_m and a positive step");
  }
  const double span = (o.lateral_max_m - o.lateral_min_m) / o.lateral_step_m;
  const int cells = static_cast<int>(std::lround(span));
  if (std::abs(span - cells) > 1e-6 || cells < 1) {
    throw std::invalid_argument("contact table: the range " + std::to_string(o.lateral_min_m) +
                                " .. " + std::to_string(o.lateral_max_m) +
                                " m is not a whole number of steps of " +
                                std::to_string(o.lateral_step_m) + " m");
  }
  ContactTable t;
  t.options_ = o;
  t.pair_ = std::make_shared<geometry::WheelRailPair>(std::move(wheel), std::move(rail), o.layout,
                                                      o.search_step_m);
  if (o.kalker_table_file.empty()) {
    throw std::invalid_argument("contact table: no Kalker table file (ContactOptions::kalker_table_file, set by the deck)");
  }
  const KalkerTable kalker = KalkerTable::load(o.kalker_table_file);
  const Builder b{o, *t.pair_, kalker, plane_strain_modulus(o.youngs_modulus_Pa, o.poisson_ratio)};
  t.y0_ = o.lateral_min_m;
  t.dy_ = o.lateral_step_m;
  t.inv_dy_ = 1.0 / t.dy_;

  // The rolling radius of the centred wheelset, the reference of dR.
  {
    const double roll0 = b.solve_roll(0.0);
    t.centred_radius_ = t.pair_->wheel_radius(t.pair_->global_minimum(0.0, roll0).s_wheel_m);
  }
  t.rows_.resize(cells + 1);
  for (int k = 0; k <= cells; ++k) {
    ContactTableRow& row = t.rows_[k];
    row.y_m = o.lateral_min_m + k * o.lateral_step_m;
    row.roll_rad = b.solve_roll(row.y_m);
    const double g0 = t.pair_->global_minimum(row.y_m, row.roll_rad).gap_m;
    row.centre_height_m = -g0;
    for (Side w : geometry::kSides) {
      const double sigma = geometry::side_sign(w);
      const auto minima =
          t.pair_->contact_candidates(sigma * row.y_m, sigma * row.roll_rad, -g0, o.min_prominence_m);
      double closest = std::numeric_limits<double>::infinity();
      for (const auto& m : minima) closest = std::min(closest, m.gap_m);
      std::vector<ContactPoint> found;
      for (const auto& m : minima) {
        ContactPoint p;
        if (b.point(m, m.gap_m - closest, p)) {
          p.dR_m = p.rolling_radius_m - t.centred_radius_;
          found.push_back(p);
        }
      }
      if (found.empty()) {
        throw std::runtime_error("contact table: no contact point on the " +
                                 std::string(geometry::name(w)) + " wheel at y = " +
                                 std::to_string(row.y_m * 1e3) + " mm");
      }
      auto& geo = row.wheels[geometry::index(w)];
      assign_slots(found, k > 0 ? &t.rows_[k - 1].wheels[geometry::index(w)] : nullptr, geo,
                   t.dropped_);
      row.primary[geometry::index(w)] = primary_point(geo);
    }
  }
  return t;
}

void ContactTable::interpolate(Side wheel, double y_m, WheelContactGeometry& out) const {
  const double u = (y_m - y0_) * inv_dy_;
  const int last = static_cast<int>(rows_.size()) - 1;
  if (!(u >= -1e-9 && u <= last + 1e-9)) {
    throw std::out_of_range("contact table: lateral displacement " + std::to_string(y_m * 1e3) +
                            " mm outside the table [" + std::to_string(lateral_min_m() * 1e3) +
                            ", " + std::to_string(lateral_max_m() * 1e3) + "] mm");
  }
  int k = static_cast<int>(u);
  if (k > last - 1) k = last - 1;
  if (k < 0) k = 0;
  const double t = u - k;
  const auto& a = rows_[k].wheels[geometry::index(wheel)];
  const auto& b = rows_[k + 1].wheels[geometry::index(wheel)];
  out.count = kMaxContactPoints;
  for (int i = 0; i < kMaxContactPoints; ++i) {
    if (a.points[i].active && b.points[i].active) {
      out.points[i] = lerp(a.points[i], b.points[i], t);
      out.slopes[i] = {(b.points[i].delta_m - a.points[i].delta_m) * inv_dy_, (b.points[i].hertz_C - a.points[i].hertz_C) * inv_dy_};
      out.sin_gamma[i] = std::sin(out.points[i].gamma_rad);
      out.cos_gamma[i] = std::cos(out.points[i].gamma_rad);
    } else {
      out.points[i].active = false;
      out.slopes[i] = {};
    }
  }
}

void ContactTable::interpolate_fading(Side wheel, double y_m, WheelContactGeometry& out,
                                      std::array<double, kMaxContactPoints>& weight) const {
  interpolate(wheel, y_m, out);
  const int last = static_cast<int>(rows_.size()) - 1;
  const double u = (y_m - y0_) * inv_dy_;
  const int k = std::clamp(static_cast<int>(u), 0, last - 1);
  const double t = u - k;
  const auto& a = rows_[k].wheels[geometry::index(wheel)];
  const auto& b = rows_[k + 1].wheels[geometry::index(wheel)];
  for (int i = 0; i < kMaxContactPoints; ++i) {
    weight[i] = out.points[i].active ? 1.0 : 0.0;
    if (out.points[i].active || a.points[i].active == b.points[i].active) continue;
    const bool at_a = a.points[i].active;
    out.points[i] = at_a ? a.points[i] : b.points[i];
    out.slopes[i] = {};
    out.sin_gamma[i] = std::sin(out.points[i].gamma_rad);
    out.cos_gamma[i] = std::cos(out.points[i].gamma_rad);
    weight[i] = at_a ? 1.0 - t : t;
  }
  // The slopes, piecewise constant in y, blended linearly between the midpoints of this interval
  // and its neighbour on the near side, so that the slope force is continuous across the rows.
  const int j = t < 0.5 ? k - 1 : k + 1;
  if (j < 0 || j + 1 > last) return;
  const double w = t < 0.5 ? 0.5 - t : t - 0.5;  // the neighbour's share, 0 at the midpoint
  const auto& near = rows_[t < 0.5 ? k - 1 : k + 2].wheels[geometry::index(wheel)];  // the neighbour's far row
  const auto& shared = t < 0.5 ? a : b;  // the row this interval shares with it
  for (int i = 0; i < kMaxContactPoints; ++i) {
    if (weight[i] != 1.0 || !near.points[i].active || !shared.points[i].active) continue;
    const double sign = t < 0.5 ? -1.0 : 1.0;  // the neighbour's slope: (far - shared) / (sign dy)
    const PointSlopes neighbour{sign * (near.points[i].delta_m - shared.points[i].delta_m) * inv_dy_,
                                sign * (near.points[i].hertz_C - shared.points[i].hertz_C) * inv_dy_};
    out.slopes[i].delta += w * (neighbour.delta - out.slopes[i].delta);
    out.slopes[i].hertz_C += w * (neighbour.hertz_C - out.slopes[i].hertz_C);
  }
}

namespace {
// Linear interpolation of one row field over the table's lateral grid.
template <class Field>
double interpolate_row(const std::vector<ContactTableRow>& rows, double y0, double inv_dy, double y_m, Field field) {
  const double u = (y_m - y0) * inv_dy;
  const int last = static_cast<int>(rows.size()) - 1;
  if (!(u >= -1e-9 && u <= last + 1e-9)) {
    throw std::out_of_range("contact table: lateral displacement " + std::to_string(y_m * 1e3) +
                            " mm outside the table");
  }
  const int k = std::clamp(static_cast<int>(u), 0, last - 1);
  const double t = u - k;
  return field(rows[k]) + t * (field(rows[k + 1]) - field(rows[k]));
}
}  // namespace

int primary_point(const WheelContactGeometry& g) {
  int primary = -1;
  for (int i = 0; i < kMaxContactPoints; ++i) {
    if (g.points[i].active && (primary < 0 || g.points[i].delta_m < g.points[primary].delta_m)) primary = i;
  }
  return primary;
}

double ContactTable::roll(double y_m) const {
  return interpolate_row(rows_, y0_, inv_dy_, y_m, [](const ContactTableRow& r) { return r.roll_rad; });
}

double ContactTable::centre_height(double y_m) const {
  return interpolate_row(rows_, y0_, inv_dy_, y_m, [](const ContactTableRow& r) { return r.centre_height_m; });
}

std::string ContactTable::summary() const {
  std::ostringstream s;
  s << "contact table: " << rows_.size() << " positions, y " << lateral_min_m() * 1e3 << " .. "
    << lateral_max_m() * 1e3 << " mm, wheel " << pair_->wheel().name() << ", rail "
    << pair_->rail().name() << ", centred rolling radius " << centred_radius_ << " m (taping "
    << options_.layout.taping_radius_m << " m)";
  if (dropped_ > 0) s << ", " << dropped_ << " minima beyond " << kMaxContactPoints << " slots left out";
  return s.str();
}

}  // namespace railvv::contact
