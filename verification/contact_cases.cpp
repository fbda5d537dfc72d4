// The wheel-rail contact's verification cases (docs/modelling.md#contact), ids
// verification/contact/<name>: profiles, geometry, flange-jump, hertz, creep, conicity. Hertz also
// judges another code's Hertz solutions of its shapes, creep another code's creep forces on a given
// contact (docs/external-results.md).
#include "bench/case.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_2.hpp>

#include "bench/number_format.hpp"
#include "model/contact/conicity.hpp"
#include "model/contact/contact_table.hpp"
#include "model/contact/creep_force.hpp"
#include "model/contact/hertz.hpp"
#include "model/deck/builtin_data.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/geometry/profile_io.hpp"
#include "model/geometry/s1002.hpp"
#include "model/geometry/uic60_rail.hpp"
#include "model/geometry/wheel_rail_pair.hpp"
#include "verification/contact_outline.hpp"

namespace railvv::verification {

namespace {

using contact::ContactTable;
using geometry::ProfileKind;
using geometry::Side;
constexpr double kPi = 3.14159265358979323846;

// Built once, under the root of the first case that asks: every case of a run shares one root.
const ContactTable& paper_table(const std::filesystem::path& root) {
  static const ContactTable table = [&] {
    contact::ContactOptions o;
    o.kalker_table_file = deck::kalker_table_file(root);
    return ContactTable::build(o);
  }();
  return table;
}

// --- 1. Generated profiles: S1002 against its tabulation, UIC60 against the analytic 60E1 head ---

harness::Outcome profiles(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const auto wheel_pts = geometry::read_profile_points(ctx.reference("profiles/MBench_S1002_v3.prw"), ProfileKind::wheel);
  const auto wheel = geometry::make_s1002_wheel();
  double wheel_dev = 0.0, wheel_dev_all = 0.0;
  int wheel_n = 0;
  harness::Figure fig{"s1002_deviation", "Generated S1002 minus MBench_S1002_v3.prw (normal distance)",
                      "s [mm] (from the taping line, to the field side)", "deviation [um]", harness::Figure::Axes::linear, {}, {}};
  harness::Series sw{"S1002", {}, {}, harness::Series::Style::points};
  for (const auto& p : wheel_pts) {
    // The analytic definition over the whole profile, the model's sampled profile where it exists.
    const auto exact = geometry::s1002_height(p.s);
    wheel_dev_all = std::max(wheel_dev_all, std::abs(p.z - exact.z) / std::sqrt(1 + exact.dz * exact.dz));
    if (!wheel.contains(p.s)) continue;
    const auto g = wheel.evaluate(p.s);
    const double d = (p.z - g.z) / std::sqrt(1 + g.dz * g.dz);
    wheel_dev = std::max(wheel_dev, std::abs(d));
    ++wheel_n;
    sw.x.push_back(p.s * 1e3);
    sw.y.push_back(d * 1e6);
  }
  fig.series.push_back(sw);
  out.measure("s1002_max_deviation_m", wheel_dev);
  out.report("s1002_points_compared", wheel_n, "points");
  out.report("s1002_max_deviation_whole_definition_m", wheel_dev_all, "m");
  out.add_figure(std::move(fig));

  // The rail against the analytic 60E1 head built here from the element list; the MBench rail is
  // only reported (its arcs are not 60E1's: see the check table's header).
  const Uic60Outline outline(ctx.reference("profiles/uic60_60E1_outline_elements.csv"), 0.025);
  const auto rail = geometry::make_uic60_rail(0.025);
  struct Deviation {
    double max = 0.0, sum2 = 0.0;
    int n = 0;
    void add(double d) {
      max = std::max(max, std::abs(d));
      sum2 += d * d;
      ++n;
    }
    double rms() const { return std::sqrt(sum2 / n); }
  };
  // The head down to 30 mm below its top (the part a wheel can touch), at a spacing
  // incommensurate with the profile's grid so that cell interiors are seen, not only nodes.
  constexpr double kHeadDepth_m = 0.030;
  harness::Figure rfig{"uic60_deviation", "UIC60 1:40: generated and MBench_UIC60_v3 minus the analytic 60E1 head",
                       "s [mm] (from the highest point, to the field side)", "normal deviation [um]",
                       harness::Figure::Axes::linear, {}, {}};
  harness::Series sg{"generated", {}, {}, harness::Series::Style::lines},
      sm{"MBench_UIC60_v3", {}, {}, harness::Series::Style::points};
  Deviation generated;
  const double ds = rail.step() / 7.3;
  for (double s = rail.s_min(); s <= rail.s_max(); s += ds) {
    const double z = rail.evaluate(s).z;
    if (z < -kHeadDepth_m) continue;
    const double d = outline.signed_distance(s, z);
    generated.add(d);
    if (generated.n % 50 == 0) {
      sg.x.push_back(s * 1e3);
      sg.y.push_back(d * 1e6);
    }
  }
  const auto rail_pts = geometry::read_profile_points(ctx.reference("profiles/MBench_UIC60_v3.prr"), ProfileKind::rail);
  Deviation mbench, mbench_generated;
  for (const auto& p : rail_pts) {
    if (!rail.contains(p.s) || p.z < -kHeadDepth_m) continue;
    const double d = outline.signed_distance(p.s, p.z);
    mbench.add(d);
    sm.x.push_back(p.s * 1e3);
    sm.y.push_back(d * 1e6);
    const auto g = rail.evaluate(p.s);
    mbench_generated.add((p.z - g.z) / std::sqrt(1 + g.dz * g.dz));
  }
  rfig.series.push_back(sg);
  rfig.series.push_back(sm);
  out.measure("uic60_max_deviation_from_60E1_m", generated.max);
  // Gauge point and radii as the contact geometry sees them: the rail placed by WheelRailPair.
  const geometry::WheelRailPair pair(geometry::make_s1002_wheel(), rail, geometry::TrackLayout{});
  out.measure("uic60_gauge_point_inward_of_top_m", pair.rail_top_s() - pair.rail_gauge_s());
  out.measure("uic60_crown_radius_m", 1.0 / geometry::Profile::convex_curvature(rail.evaluate(pair.rail_top_s())));
  out.measure("uic60_gauge_corner_radius_m",
              1.0 / geometry::Profile::convex_curvature(rail.evaluate(outline.gauge_corner_middle_s())));
  out.report("uic60_rms_deviation_from_60E1_m", generated.rms(), "m");
  out.report("uic60_points_compared", generated.n, "points");
  out.report("uic60_60E1_listed_vs_constructed_m", outline.listed_mismatch_m(), "m");
  out.report("mbench_uic60_max_deviation_from_60E1_m", mbench.max, "m");
  out.report("mbench_uic60_rms_deviation_from_60E1_m", mbench.rms(), "m");
  out.report("uic60_max_deviation_from_mbench_m", mbench_generated.max, "m");
  out.report("uic60_rms_deviation_from_mbench_m", mbench_generated.rms(), "m");
  out.report("mbench_uic60_points_compared", mbench.n, "points");
  out.note("Deviation is measured along the normal: for S1002 along the generated profile's normal at each "
           "tabulated point, over the model's range (flange crest to the field side) and, reported only, over "
           "the whole definition -70..60 mm. For UIC60 1:40 as the exact distance to the analytic 60E1 head "
           "(verification/contact_outline.hpp, built by tangency from the element list), over the head down "
           "to 30 mm below its top; MBench_UIC60_v3 is compared with the same outline and with the generated "
           "rail, reported only: its R80 arcs lie up to 0.04 mm outside 60E1's.");
  out.add_figure(std::move(rfig));
  return out;
}

// --- 2. Geometry: symmetry and an independent brute-force gap minimisation ----------------------

struct BruteForce {
  // Independent of the model's profile sampling and search: the analytic S1002 and 60E1 head,
  // a dense wheel sampling and bisection on the roll.
  geometry::Uic60Head head{0.025};
  double gauge_s = 0.0;
  std::vector<double> s, r;
  double b = 0.75, half_gauge = 0.7175;

  BruteForce() {
    double lo = head.s_min(), hi = 0.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (head(mid).z > -0.014 ? hi : lo) = mid;
    }
    gauge_s = 0.5 * (lo + hi);
    for (double x = -0.055; x <= 0.060; x += 5e-6) {
      s.push_back(x);
      r.push_back(0.46 + geometry::s1002_height(x).z);
    }
  }
  // Minimum vertical gap of one side and where it lies (wheel s, rail s from the top).
  double min_gap(double shift, double roll, double* sw = nullptr, double* sr = nullptr) const {
    const double c = std::cos(roll), sn = std::sin(roll);
    double best = 1e9;
    for (size_t k = 0; k < s.size(); ++k) {
      const double eta = shift + c * (b + s[k]) + sn * r[k];
      const double zeta = sn * (b + s[k]) - c * r[k];
      const double q = eta - half_gauge + gauge_s;
      if (q < head.s_min() || q > head.s_max()) continue;
      const double g = zeta - head(q).z;
      if (g < best) {
        best = g;
        if (sw) *sw = s[k];
        if (sr) *sr = q;
      }
    }
    return best;
  }
  // Contact positions on both wheels at wheelset displacement y.
  void solve(double y, std::array<double, 2>& sw, std::array<double, 2>& sr) const {
    double lo = -0.05, hi = 0.05;
    for (int i = 0; i < 48; ++i) {
      const double mid = 0.5 * (lo + hi);
      (min_gap(y, mid) - min_gap(-y, -mid) > 0 ? hi : lo) = mid;
    }
    const double roll = 0.5 * (lo + hi);
    min_gap(y, roll, &sw[0], &sr[0]);
    min_gap(-y, -roll, &sw[1], &sr[1]);
  }
};

harness::Outcome geometry_case(const harness::CaseContext& ctx) {
  const ContactTable& t = paper_table(ctx.source_dir);
  const auto& rows = t.rows();
  const int n = static_cast<int>(rows.size());
  harness::Outcome out;
  // Symmetry of the rolling-radius difference.
  int centre = 0;
  for (int k = 0; k < n; ++k) {
    if (std::abs(rows[k].y_m) < std::abs(rows[centre].y_m)) centre = k;
  }
  double antisym = 0.0, mirror = 0.0;
  for (int k = 0; k < n; ++k) {
    antisym = std::max(antisym, std::abs(contact::rolling_radius_difference(t, k) +
                                         contact::rolling_radius_difference(t, n - 1 - k)));
    const auto& o = rows[k].wheels[0].points[rows[k].primary[0]];
    const auto& i = rows[n - 1 - k].wheels[1].points[rows[n - 1 - k].primary[1]];
    mirror = std::max(mirror, std::abs(o.dR_m - i.dR_m));
  }
  out.measure("rolling_radius_difference_at_centre_m", contact::rolling_radius_difference(t, centre));
  out.measure("rolling_radius_difference_antisymmetry_m", antisym);
  out.report("outer_inner_mirror_symmetry_m", mirror, "m");
  out.report("centred_rolling_radius_m", t.centred_rolling_radius_m(), "m");
  // Brute force at 50 positions.
  const BruteForce bf;
  double worst = 0.0;
  harness::Table table{"brute_force", "Geometric contact points: table against brute-force minimisation",
                       {"y_mm", "wheel", "table_wheel_mm", "brute_wheel_mm", "table_rail_mm", "brute_rail_mm"}, {}};
  for (int i = 0; i < 50; ++i) {
    const int k = static_cast<int>(std::lround(i * (n - 1) / 49.0));
    std::array<double, 2> sw{}, sr{};
    bf.solve(rows[k].y_m, sw, sr);
    for (int w = 0; w < 2; ++w) {
      // The table point nearest the brute-force one among those at the geometric distance
      // (two can share it exactly at a jump).
      double best = 1e9, tw = 0, tr = 0;
      for (const auto& p : rows[k].wheels[w].points) {
        if (!p.active || p.delta_m > 1e-6) continue;
        const double d = std::max(std::abs(p.y_wheel_m - sw[w]), std::abs(p.y_rail_m - (sr[w] - 0.0)));
        if (d < best) {
          best = d;
          tw = p.y_wheel_m;
          tr = p.y_rail_m;
        }
      }
      worst = std::max(worst, best);
      if (i % 5 == 0) {
        table.rows.push_back({harness::format_fixed(rows[k].y_m * 1e3, 2), w == 0 ? "outer" : "inner", harness::format_fixed(tw * 1e3, 4),
                              harness::format_fixed(sw[w] * 1e3, 4), harness::format_fixed(tr * 1e3, 4), harness::format_fixed(sr[w] * 1e3, 4)});
      }
    }
    ctx.progress((i + 1) / 50.0);
  }
  out.measure("contact_position_max_difference_m", worst);
  out.add_table(std::move(table));
  // Figures: gamma and dR against y, contact points on both profiles.
  harness::Figure gamma{"gamma_vs_y", "Contact angle of every potential contact point", "y [mm]",
                        "gamma [rad]", harness::Figure::Axes::linear, {}, {}};
  harness::Figure dr{"dR_vs_y", "Rolling-radius variation at the geometric contact point", "y [mm]",
                     "dR [mm]", harness::Figure::Axes::linear, {}, {}};
  harness::Figure onw{"contact_points_wheel", "Contact points on the S1002 wheel (y from -12 to 12 mm)",
                      "wheel s [mm]", "z [mm]", harness::Figure::Axes::linear, {}, {}};
  harness::Figure onr{"contact_points_rail", "Contact points on the UIC60 1:40 rail (y from -12 to 12 mm)",
                      "rail s from the top [mm]", "z [mm]", harness::Figure::Axes::linear, {}, {}};
  harness::Series wp{"S1002", {}, {}, harness::Series::Style::lines}, rp{"UIC60 1:40", {}, {}, harness::Series::Style::lines};
  for (const auto& [s, z] : t.pair().wheel().nodes()) {
    wp.x.push_back(s * 1e3);
    wp.y.push_back(z * 1e3);
  }
  for (const auto& [s, z] : t.pair().rail().nodes()) {
    rp.x.push_back((s - t.pair().rail_top_s()) * 1e3);
    rp.y.push_back((z - t.pair().rail_top_z()) * 1e3);
  }
  onw.series.push_back(wp);
  onr.series.push_back(rp);
  for (int w = 0; w < 2; ++w) {
    const std::string name = w == 0 ? "outer" : "inner";
    harness::Series g{name, {}, {}, harness::Series::Style::points}, d{name, {}, {}, harness::Series::Style::lines};
    harness::Series cw{name + " contacts", {}, {}, harness::Series::Style::points}, cr{name + " contacts", {}, {}, harness::Series::Style::points};
    for (const auto& row : rows) {
      for (const auto& p : row.wheels[w].points) {
        if (!p.active) continue;
        g.x.push_back(row.y_m * 1e3);
        g.y.push_back(p.gamma_rad);
        if (p.delta_m > 1e-9) continue;
        cw.x.push_back(p.y_wheel_m * 1e3);
        cw.y.push_back(t.pair().wheel().evaluate(p.y_wheel_m).z * 1e3);
        cr.x.push_back(p.y_rail_m * 1e3);
        cr.y.push_back((t.pair().rail().evaluate(p.y_rail_m + t.pair().rail_top_s()).z - t.pair().rail_top_z()) * 1e3);
      }
      d.x.push_back(row.y_m * 1e3);
      d.y.push_back(row.wheels[w].points[row.primary[w]].dR_m * 1e3);
    }
    gamma.series.push_back(g);
    dr.series.push_back(d);
    onw.series.push_back(cw);
    onr.series.push_back(cr);
  }
  out.add_figure(std::move(gamma));
  out.add_figure(std::move(dr));
  out.add_figure(std::move(onw));
  out.add_figure(std::move(onr));
  return out;
}

// --- 3. The jump of the contact point to the flange root ---------------------------------------

harness::Outcome flange_jump(const harness::CaseContext& ctx) {
  const ContactTable& t = paper_table(ctx.source_dir);
  const auto& rows = t.rows();
  harness::Outcome out;
  harness::Table jumps{"jumps", "Jumps of the outer wheel's geometric contact point (y > 0)",
                       {"y_before_mm", "y_after_mm", "wheel_s_before_mm", "wheel_s_after_mm", "gamma_before", "gamma_after", "secondary_points_at_jump"}, {}};
  int first = -1;
  for (size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].y_m <= 0.0) continue;
    const auto& a = rows[k - 1].wheels[0].points[rows[k - 1].primary[0]];
    const auto& b = rows[k].wheels[0].points[rows[k].primary[0]];
    if (std::abs(a.y_wheel_m - b.y_wheel_m) < 1e-3) continue;  // continuous motion
    int secondary = 0;
    for (const auto& p : rows[k].wheels[0].points) secondary += p.active && p.delta_m > 0.0;
    jumps.rows.push_back({harness::format_fixed(rows[k - 1].y_m * 1e3, 2), harness::format_fixed(rows[k].y_m * 1e3, 2), harness::format_fixed(a.y_wheel_m * 1e3, 2),
                          harness::format_fixed(b.y_wheel_m * 1e3, 2), harness::format_fixed(a.gamma_rad, 3), harness::format_fixed(b.gamma_rad, 3), std::to_string(secondary)});
    if (first < 0 && rows[k].y_m > 0.001) first = static_cast<int>(k);
  }
  if (first < 0) {
    out.note("no jump of the contact point found for y > 1 mm");
    out.measure("rows_with_secondary_point_near_jump_fraction", 0.0);
    return out;
  }
  // Near the jump to the flange root (+-0.25 mm), the other local minimum must exist on each row.
  int near = 0, with = 0;
  double min_secondary = 1e9;
  for (const auto& row : rows) {
    if (std::abs(row.y_m - 0.5 * (rows[first - 1].y_m + rows[first].y_m)) > 0.25e-3) continue;
    ++near;
    int active = 0;
    for (const auto& p : row.wheels[0].points) {
      if (!p.active) continue;
      ++active;
      if (p.delta_m > 0.0) min_secondary = std::min(min_secondary, p.delta_m);
    }
    with += active >= 2;
  }
  out.measure("rows_with_secondary_point_near_jump_fraction", near ? static_cast<double>(with) / near : 0.0);
  out.report("jump_to_flange_root_y_m", 0.5 * (rows[first - 1].y_m + rows[first].y_m), "m");
  out.report("jump_wheel_position_before_m", rows[first - 1].wheels[0].points[rows[first - 1].primary[0]].y_wheel_m, "m");
  out.report("jump_wheel_position_after_m", rows[first].wheels[0].points[rows[first].primary[0]].y_wheel_m, "m");
  out.report("smallest_secondary_delta_near_jump_m", min_secondary, "m");
  out.add_table(std::move(jumps));
  harness::Figure fig{"delta_near_jump", "Undeformed distance of the outer wheel's points, 3 to 7 mm", "y [mm]",
                      "delta [mm]", harness::Figure::Axes::linear, {}, {}};
  for (int i = 0; i < contact::kMaxContactPoints; ++i) {
    harness::Series s{"slot " + std::to_string(i), {}, {}, harness::Series::Style::points};
    for (const auto& row : rows) {
      if (row.y_m < 0.003 || row.y_m > 0.007 || !row.wheels[0].points[i].active) continue;
      s.x.push_back(row.y_m * 1e3);
      s.y.push_back(row.wheels[0].points[i].delta_m * 1e3);
    }
    if (!s.x.empty()) fig.series.push_back(std::move(s));
  }
  out.add_figure(std::move(fig));
  out.note("The table lists every jump of the outer wheel's geometric point for y > 0. A second jump, from "
           "the flange root to the flange face, follows where the S1002 flange root (R13) conforms to the "
           "rail's R13 gauge corner: the gap there has a single, very flat minimum that sweeps across, "
           "so no secondary point precedes it.");
  return out;
}

// --- 4. Hertz against closed forms -------------------------------------------------------------

// The configured contact: [contact] (and the rolling radius of [wheelset]) of the user's deck over
// the paper's defaults, read from an empty deck of the case so that `bench --deck` reaches it.
contact::ContactOptions configured_contact(const harness::CaseContext& ctx, const std::string& name) {
  return deck::read_scenario(ctx.parse_deck("", name)).contact;
}

// The Hertz case also judges another code's Hertz solutions of the same shapes (docs/external-results.md):
// the request names each shape by its curvatures; railvv's own come from contact::hertz_contact.
struct HertzShapes {
  double sphere_radius_m = 0.3, cylinder_radius_m = 0.46;
  std::vector<double> ellipse_b_over_a;  // the chosen k' = b/a, closed forms forwards
  std::vector<double> ellipse_B_over_A;  // their exact B/A (A = 1 1/m)
};

HertzShapes hertz_shapes() {
  HertzShapes h;
  for (double kp : {1.0, 0.95, 0.8, 0.6, 0.45, 0.3, 0.2, 0.12, 0.08, 0.05, 0.035, 0.026}) {
    const double e = std::sqrt(1 - kp * kp);
    const double K = kp < 1 ? boost::math::ellint_1(e) : kPi / 2, Ee = kp < 1 ? boost::math::ellint_2(e) : kPi / 2;
    const double ratio = kp < 1 ? (Ee / (kp * kp) - K) / (K - Ee) : 1.0;
    if (ratio > 100.0) continue;
    h.ellipse_b_over_a.push_back(kp);
    h.ellipse_B_over_A.push_back(ratio);
  }
  return h;
}

// The worked example of contact_formulas.md, with its own inputs (R_w 0.46, crown 0.30, 100 kN,
// E 210 GPa, nu 0.3).
constexpr double kWorkedWheelRadius_m = 0.46, kWorkedCrownRadius_m = 0.30, kWorkedLoad_N = 100e3;

// Two correct codes of Hertz's solution evaluate the same closed form: only the accuracy of the
// elliptic integrals and of inverting B/A separates them (docs/external-results.md#code-to-code-comparison).
const harness::CodeToCodeTolerance kHertzSolution{
    1e-6, 0.0,
    "1e-6: the same closed form on the same shape, steel and load; what separates two codes is the accuracy "
    "of their elliptic integrals and of the inversion of B/A, which the case holds railvv's to (1e-6)"};

std::string shortest(double v) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

std::string ellipse_name(std::size_t i) { return "ellipse_" + std::to_string(i + 1); }

harness::ResultsRequest hertz_request(const harness::CaseContext& ctx) {
  const contact::ContactOptions o = configured_contact(ctx, "verification/contact/hertz");
  const HertzShapes shapes = hertz_shapes();
  const std::string steel = ", both bodies of the scenario's steel, under its reference_load_N";
  auto column = [](std::string quantity, std::string unit, std::string unit_text, std::string meaning) {
    return harness::ResultsColumn{std::move(quantity), std::move(unit), std::move(unit_text), std::move(meaning), kHertzSolution};
  };
  const std::string sphere = "an elastic sphere of radius " + shortest(shapes.sphere_radius_m) + " m on an elastic half-space" + steel;
  harness::ResultsRequest r;
  r.summary = "Hertz's solution: the contact circle of a sphere on a plane and of two equal crossed cylinders, the "
              "semi-axis ratio and the stiffness C (N = C p^1.5) of ellipses with B/A from 1 to 100, and the worked "
              "example of references/contact/contact_formulas.md, against the closed forms.";
  r.scenarios = {{"hertz.toml",
                  "# the steel and load of Hertz's problems; each results column names its shape\n[contact]\n"
                  "youngs_modulus_Pa = " + shortest(o.youngs_modulus_Pa) + "\npoisson_ratio = " + shortest(o.poisson_ratio) +
                      "\nreference_load_N = " + shortest(o.reference_load_N) + "\n",
                  "the configured steel and reference load ([contact]); the shapes are the closed forms' own", {}}};
  harness::ResultsFile circles{"circles.csv", "hertz.toml", "one row", {}};
  circles.columns = {
      column("sphere_on_plane_a", "m", "m", "radius of the contact circle of " + sphere),
      column("sphere_on_plane_approach", "m", "m", "normal approach (the two bodies' centres come closer by it) of " + sphere),
      column("sphere_on_plane_C", "N_per_m1p5", "N/m^1.5", "the stiffness C in N = C p^1.5 (p the approach) of " + sphere),
      column("crossed_cylinders_b", "m", "m", "radius of the contact circle of two elastic cylinders of radius " +
                                                   shortest(shapes.cylinder_radius_m) + " m crossed at right angles" + steel)};
  harness::ResultsFile ellipses{"ellipses.csv", "hertz.toml", "one row", {}};
  for (std::size_t i = 0; i < shapes.ellipse_B_over_A.size(); ++i) {
    const std::string shape = " of the Hertz ellipse of the gap A x^2 + B y^2, A = 1 1/m, B = " +
                              shortest(shapes.ellipse_B_over_A[i]) + " 1/m" + steel;
    ellipses.columns.push_back(column(ellipse_name(i) + "_b_over_a", "1", "-", "semi-axis b (along y) over a (along x)" + shape));
    ellipses.columns.push_back(column(ellipse_name(i) + "_C", "N_per_m1p5", "N/m^1.5", "the stiffness C in N = C p^1.5" + shape));
  }
  harness::ResultsFile worked{"worked_example.csv", "hertz.toml", "one row",
                              {column("worked_example_C", "N_per_m1p5", "N/m^1.5",
                                      "the stiffness C in N = C p^1.5 of a wheel of rolling radius 0.46 m on a rail crown of "
                                      "radius 0.30 m (A = 0.5/0.46, B = 0.5/0.30 1/m), E 210 GPa, nu 0.3, 100 kN: its own "
                                      "inputs, not the scenario's")}};
  r.files = {circles, ellipses, worked};
  return r;
}

// railvv's Hertz solutions of the request's shapes.
harness::ResultTables hertz_tables(const contact::ContactOptions& o, const HertzShapes& shapes) {
  const double es = contact::plane_strain_modulus(o.youngs_modulus_Pa, o.poisson_ratio), N = o.reference_load_N;
  auto solve = [&](double A, double B, double e_star, double load) {
    return contact::hertz_contact(contact::hertz_shape(A, B), A, B, e_star, load);
  };
  harness::ResultsTable circles, ellipses, worked;
  const double As = 0.5 / shapes.sphere_radius_m, Ac = 0.5 / shapes.cylinder_radius_m;
  const contact::HertzContact sphere = solve(As, As, es, N);
  circles.add_column("sphere_on_plane_a_m", {sphere.a_m});
  circles.add_column("sphere_on_plane_approach_m", {sphere.approach_m});
  circles.add_column("sphere_on_plane_C_N_per_m1p5", {sphere.stiffness_C});
  circles.add_column("crossed_cylinders_b_m", {solve(Ac, Ac, es, N).b_m});
  for (std::size_t i = 0; i < shapes.ellipse_B_over_A.size(); ++i) {
    const contact::HertzContact h = solve(1.0, shapes.ellipse_B_over_A[i], es, N);
    ellipses.add_column(ellipse_name(i) + "_b_over_a_1", {h.b_m / h.a_m});
    ellipses.add_column(ellipse_name(i) + "_C_N_per_m1p5", {h.stiffness_C});
  }
  worked.add_column("worked_example_C_N_per_m1p5",
                    {solve(0.5 / kWorkedWheelRadius_m, 0.5 / kWorkedCrownRadius_m, contact::plane_strain_modulus(210e9, 0.3),
                           kWorkedLoad_N).stiffness_C});
  return {{"circles.csv", circles}, {"ellipses.csv", ellipses}, {"worked_example.csv", worked}};
}

harness::Outcome hertz(const harness::CaseContext& ctx) {
  harness::Outcome out;
  // The configured steel and reference load; the shapes are the closed forms' own.
  const contact::ContactOptions o = configured_contact(ctx, "verification/contact/hertz");
  const double N = o.reference_load_N;
  const double es = contact::plane_strain_modulus(o.youngs_modulus_Pa, o.poisson_ratio);
  const HertzShapes shapes = hertz_shapes();
  const harness::ResultTables results = ctx.results([&] { return hertz_tables(o, shapes); });
  const harness::ResultsTable &circles = results.at("circles.csv"), &ellipses = results.at("ellipses.csv");
  // Sphere of radius R on a plane: a = (3 N R / (4 E*))^(1/3), p = a^2 / R, C = (4/3) E* sqrt(R).
  const double R = shapes.sphere_radius_m, a = std::cbrt(3 * N * R / (4 * es));
  out.measure("sphere_on_plane_a_m", circles.value("sphere_on_plane_a_m"), a);
  out.measure("sphere_on_plane_approach_m", circles.value("sphere_on_plane_approach_m"), a * a / R);
  out.measure("sphere_on_plane_C", circles.value("sphere_on_plane_C_N_per_m1p5"), 4.0 / 3.0 * es * std::sqrt(R));
  // Two equal cylinders crossed at right angles: the gap is (x^2 + y^2) / (2R), a circle of radius
  // (3 N R / (4 E*))^(1/3) as for a sphere of radius R.
  out.measure("crossed_cylinders_b_m", circles.value("crossed_cylinders_b_m"),
              std::cbrt(3 * N * shapes.cylinder_radius_m / (4 * es)));
  // Ellipses: for k' = b/a, B/A = (E/k'^2 - K)/(K - E) (forward, exact), m = (2E/(pi k'^2))^(1/3),
  // r = 2K/(pi m), C = (4E*/3)/(r^1.5 sqrt(A+B)); the model inverts the ratio.
  double worst_ratio = 0.0, worst_c = 0.0;
  const std::string judged = ctx.external() ? "supplied" : "model";
  harness::Table table{"ellipses", "Hertz ellipse against exact elliptic integrals",
                       {"B/A", "b/a exact", "b/a " + judged, "C exact", "C " + judged}, {}};
  for (std::size_t i = 0; i < shapes.ellipse_b_over_a.size(); ++i) {
    const double kp = shapes.ellipse_b_over_a[i], ratio = shapes.ellipse_B_over_A[i];
    const double e = std::sqrt(1 - kp * kp);
    const double K = kp < 1 ? boost::math::ellint_1(e) : kPi / 2, Ee = kp < 1 ? boost::math::ellint_2(e) : kPi / 2;
    const double m = std::cbrt(2 * Ee / (kPi * kp * kp)), r = 2 * K / (kPi * m);
    const double C = (4 * es / 3) / (std::pow(r, 1.5) * std::sqrt(1.0 + ratio));
    const double ratio_ab = ellipses.value(ellipse_name(i) + "_b_over_a_1");
    const double c = ellipses.value(ellipse_name(i) + "_C_N_per_m1p5");
    worst_ratio = std::max(worst_ratio, std::abs(ratio_ab / kp - 1));
    worst_c = std::max(worst_c, std::abs(c / C - 1));
    table.rows.push_back({harness::format_fixed(ratio, 3), harness::format_fixed(kp, 6), harness::format_fixed(ratio_ab, 6),
                          harness::format_fixed(C * 1e-9, 4) + "e9", harness::format_fixed(c * 1e-9, 4) + "e9"});
  }
  out.measure("ellipse_ratio_max_relative_error", worst_ratio);
  out.measure("hertz_C_max_relative_error", worst_c);
  out.measure("worked_example_C", results.at("worked_example.csv").value("worked_example_C_N_per_m1p5"));
  out.add_table(std::move(table));
  return out;
}

// --- 5. Kalker, saturation and FASTSIM ---------------------------------------------------------

// The creep case also judges another code's creep forces (docs/external-results.md): the contact is
// the scenario's input (the centred contact of the configured table, its ellipse and Kalker's
// coefficients written out), so that what is judged is the tangential problem alone, against the
// closed forms of references/verification/contact/creep.csv.
struct CreepProblem {
  contact::EllipticContact contact;
  double youngs_modulus_Pa = 0.0, poisson_ratio = 0.0, G = 0.0, mu = 0.0;
  int fastsim_cells = 0;
};

CreepProblem creep_problem(const harness::CaseContext& ctx) {
  const ContactTable t = ContactTable::build(configured_contact(ctx, "verification/contact/creep"));
  const auto& o = t.options();
  const auto& row = t.rows()[t.rows().size() / 2];
  const auto& p = row.wheels[0].points[row.primary[0]];
  return {{p.a_ref_m, p.b_ref_m, o.reference_load_N, {p.c11, p.c22, p.c23}},
          o.youngs_modulus_Pa, o.poisson_ratio, o.shear_modulus_Pa(), o.friction, o.fastsim_cells};
}

// The creepages the checks read, by the name their columns carry: 1e-6 is deep in Kalker's linear
// range (beta ~ 1e-3); 0.01 and the spun state lie beyond beta = 3 (beta 6 to 15 on the default
// contact), where Shen-Hedrick-Elkins gives mu N.
struct NamedCreepage {
  const char* name;
  contact::Creepage xi;
  const char* text;
};
constexpr NamedCreepage kLinearX{"linear_x", {1e-6, 0, 0}, "xi_x = 1e-6, xi_y = 0, phi = 0"};
constexpr NamedCreepage kLinearY{"linear_y", {0, 1e-6, 0}, "xi_x = 0, xi_y = 1e-6, phi = 0"};
constexpr NamedCreepage kLinearXY{"linear_xy", {1e-6, 1e-6, 0}, "xi_x = xi_y = 1e-6, phi = 0"};
constexpr NamedCreepage kSpun{"saturated_spin", {0.02, 0.01, 0.5}, "xi_x = 0.02, xi_y = 0.01, phi = 0.5 1/m"};
constexpr NamedCreepage kSaturated[] = {{"saturated_x", {0.01, 0, 0}, "xi_x = 0.01, xi_y = 0, phi = 0"},
                                        {"saturated_y", {0, 0.01, 0}, "xi_x = 0, xi_y = 0.01, phi = 0"},
                                        {"saturated_xy", {0.01, 0.01, 0}, "xi_x = xi_y = 0.01, phi = 0"}};

double resultant_N(const contact::CreepForce& f) { return std::hypot(f.longitudinal_N, f.lateral_N); }

// Shen-Hedrick-Elkins is a closed form on the given ellipse, coefficients, G, mu and N: two correct
// codes differ by rounding only.
const harness::CodeToCodeTolerance kCreepClosedForm{
    1e-6, 0.0,
    "1e-6: Kalker's linear forces and Shen-Hedrick-Elkins' cubic saturation are closed forms on the scenario's "
    "ellipse, coefficients, G, mu and N (written out exactly); only rounding separates two codes"};
// FASTSIM on the same 30 x 30 cells: codes may lay the cells out differently (strip positions, where
// a cell's traction is sampled). railvv's resultant lies 6e-4 from Kalker's linear theory at 1e-6
// and from Shen-Hedrick-Elkins at 0.01 on this grid, its discretisation error; 1 % leaves another
// layout's error an order above that.
const harness::CodeToCodeTolerance kFastsimCells{
    0.01, 0.0,
    "1 %: FASTSIM on the scenario's cells, another code's cell layout (strip positions, traction sampling); "
    "railvv's resultant lies 6e-4 from the linear theory and from SHE on this grid"};

harness::ResultsRequest creep_request(const harness::CaseContext& ctx) {
  const CreepProblem q = creep_problem(ctx);
  const contact::EllipticContact& c = q.contact;
  const std::string on = ", on the wheel from the rail, in the contact frame of docs/conventions.md (x rolling "
                         "direction, y lateral, z into the wheel), creepages of the wheel relative to the rail, ";
  auto she = [&](const NamedCreepage& k, const std::string& what, const std::string& meaning) {
    return harness::ResultsColumn{std::string(k.name) + "_" + what, "N", "N",
                                  meaning + " of Shen-Hedrick-Elkins" + on + k.text, kCreepClosedForm};
  };
  auto fastsim = [&](const NamedCreepage& k) {
    return harness::ResultsColumn{std::string(k.name) + "_resultant", "N", "N",
                                  "the resultant |F| = hypot(Fx, Fy) of FASTSIM" + on + k.text, kFastsimCells};
  };
  harness::ResultsRequest r;
  r.summary = "The tangential problem of one elliptic contact (the configured table's centred contact, given): Kalker's "
              "linear limit and the mu N saturation of Shen-Hedrick-Elkins, and FASTSIM against both.";
  r.scenarios = {{"creep.toml",
                  "# the tangential problem of one given contact, its ellipse and Kalker coefficients in\n"
                  "# contact_ellipse.csv; G = E / (2 (1 + nu)); Shen-Hedrick-Elkins: Kalker's linear forces scaled so that their resultant\n"
                  "# F_R becomes mu N (beta - beta^2/3 + beta^3/27), beta = F_R / (mu N), for beta <= 3, mu N beyond\n"
                  "[contact]\nyoungs_modulus_Pa = " + shortest(q.youngs_modulus_Pa) + "\npoisson_ratio = " + shortest(q.poisson_ratio) +
                      "\nfriction = " + shortest(q.mu) +
                      "\nreference_load_N = " + shortest(c.normal_N) + "\nfastsim_cells = " + std::to_string(q.fastsim_cells) +
                      "  # along x and strips along y\n",
                  "the configured table's centred contact (outer wheel, y = 0) at the reference load, given rather than "
                  "computed: the steel, friction, load and FASTSIM's cells ([contact]) and contact_ellipse.csv",
                  {},
                  {{"contact_ellipse.csv", "a_m,b_m,normal_N,c11_1,c22_1,c23_1\n" + shortest(c.a_m) + "," + shortest(c.b_m) +
                                               "," + shortest(c.normal_N) + "," + shortest(c.kalker.c11) + "," +
                                               shortest(c.kalker.c22) + "," + shortest(c.kalker.c23) + "\n"}}}};
  harness::ResultsFile she_file{"she_forces.csv", "creep.toml", "one row", {}};
  she_file.columns = {she(kLinearX, "longitudinal", "the longitudinal force Fx (negative: it opposes xi_x)"),
                      she(kLinearY, "lateral", "the lateral force Fy (negative: it opposes xi_y)"),
                      she(kSpun, "resultant", "the resultant |F| = hypot(Fx, Fy)")};
  for (const NamedCreepage& k : kSaturated) she_file.columns.push_back(she(k, "resultant", "the resultant |F| = hypot(Fx, Fy)"));
  harness::ResultsFile fastsim_file{"fastsim_forces.csv", "creep.toml", "one row", {fastsim(kLinearXY)}};
  for (const NamedCreepage& k : kSaturated) fastsim_file.columns.push_back(fastsim(k));
  r.files = {she_file, fastsim_file};
  return r;
}

// railvv's creep forces on the request's creepages.
harness::ResultTables creep_tables(const CreepProblem& q) {
  const contact::Fastsim fastsim(q.fastsim_cells, q.fastsim_cells);
  auto she = [&](const NamedCreepage& k) { return contact::shen_hedrick_elkins(q.contact, k.xi, q.G, q.mu); };
  auto column = [](const NamedCreepage& k, const char* what) { return std::string(k.name) + "_" + what + "_N"; };
  harness::ResultsTable s, f;
  s.add_column(column(kLinearX, "longitudinal"), {she(kLinearX).longitudinal_N});
  s.add_column(column(kLinearY, "lateral"), {she(kLinearY).lateral_N});
  s.add_column(column(kSpun, "resultant"), {resultant_N(she(kSpun))});
  for (const NamedCreepage& k : kSaturated) s.add_column(column(k, "resultant"), {resultant_N(she(k))});
  f.add_column(column(kLinearXY, "resultant"), {resultant_N(fastsim.solve(q.contact, kLinearXY.xi, q.G, q.mu))});
  for (const NamedCreepage& k : kSaturated) f.add_column(column(k, "resultant"), {resultant_N(fastsim.solve(q.contact, k.xi, q.G, q.mu))});
  return {{"she_forces.csv", s}, {"fastsim_forces.csv", f}};
}

harness::Outcome creep(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const CreepProblem q = creep_problem(ctx);
  const contact::EllipticContact& c = q.contact;
  const double G = q.G, mu = q.mu, N = c.normal_N;
  const harness::ResultTables results = ctx.results([&] { return creep_tables(q); });
  const harness::ResultsTable &she = results.at("she_forces.csv"), &fs = results.at("fastsim_forces.csv");
  auto force = [](const harness::ResultsTable& t, const NamedCreepage& k, const char* what) {
    return t.value(std::string(k.name) + "_" + what + "_N");
  };
  // Linear range: Fx = -G a b C11 xi_x, Fy = -G a b C22 xi_y.
  out.measure("she_longitudinal_at_1e-6_N", -force(she, kLinearX, "longitudinal"), G * c.a_m * c.b_m * c.kalker.c11 * kLinearX.xi.longitudinal);
  out.measure("she_lateral_at_1e-6_N", -force(she, kLinearY, "lateral"), G * c.a_m * c.b_m * c.kalker.c22 * kLinearY.xi.lateral);
  out.measure("fastsim_over_linear_small_creepage",
              force(fs, kLinearXY, "resultant") / resultant_N(contact::kalker_linear(c, kLinearXY.xi, G)));
  // Saturation.
  out.measure("she_resultant_over_mu_N_large_creepage", force(she, kSpun, "resultant") / (mu * N));
  double worst = 0.0;
  for (const NamedCreepage& k : kSaturated) worst = std::max(worst, std::abs(force(fs, k, "resultant") / force(she, k, "resultant") - 1));
  out.measure("fastsim_vs_she_large_creepage_max_relative_difference", worst);
  out.report("contact_a_m", c.a_m, "m");
  out.report("contact_b_m", c.b_m, "m");
  out.report("kalker_c11", c.kalker.c11, "-");
  // The curve is railvv's model's own: left out when another code's forces are judged.
  if (ctx.external()) return out;
  const contact::Fastsim fastsim(q.fastsim_cells, q.fastsim_cells);
  harness::Figure fig{"creep_curve", "Longitudinal creep force, centred contact at the reference load", "creepage [-]",
                      "F / (mu N)", harness::Figure::Axes::linear, {}, {}};
  harness::Series l{"Kalker linear", {}, {}, harness::Series::Style::lines}, sh{"Shen-Hedrick-Elkins", {}, {}, harness::Series::Style::lines},
      fa{"FASTSIM", {}, {}, harness::Series::Style::linespoints};
  for (int i = 0; i <= 40; ++i) {
    const double x = 0.004 * i / 40.0;
    const double lin = -contact::kalker_linear(c, {x, 0, 0}, G).longitudinal_N / (mu * N);
    if (lin < 1.5) {
      l.x.push_back(x);
      l.y.push_back(lin);
    }
    sh.x.push_back(x);
    sh.y.push_back(-contact::shen_hedrick_elkins(c, {x, 0, 0}, G, mu).longitudinal_N / (mu * N));
    fa.x.push_back(x);
    fa.y.push_back(-fastsim.solve(c, {x, 0, 0}, G, mu).longitudinal_N / (mu * N));
  }
  fig.series = {l, sh, fa};
  out.add_figure(std::move(fig));
  return out;
}

// --- 6. Equivalent conicity ---------------------------------------------------------------------

harness::Outcome conicity(const harness::CaseContext& ctx) {
  harness::Outcome out;
  // The method on a conical wheelset: dr = 2 lambda y must give lambda back.
  const double lambda = 0.2, dy = 5e-5;
  std::vector<double> dr;
  for (int k = 0; k <= 480; ++k) dr.push_back(2 * lambda * (-0.012 + k * dy));
  out.measure("conical_wheelset_conicity", contact::equivalent_conicity(-0.012, dy, dr, 0.75, 0.46, 0.003), lambda);
  const ContactTable& t = paper_table(ctx.source_dir);
  out.report("equivalent_conicity_3mm", contact::equivalent_conicity(t, 0.003), "-");
  harness::Figure fig{"conicity", "Equivalent conicity (EN 15302 definition), S1002 / UIC60 1:40 / 1435 / 1360",
                      "amplitude [mm]", "tan gamma_e [-]", harness::Figure::Axes::linear, {}, {}};
  harness::Series s{"S1002 / UIC60 1:40", {}, {}, harness::Series::Style::linespoints};
  for (double a = 0.5; a <= 10.0 + 1e-9; a += 0.25) {
    s.x.push_back(a);
    s.y.push_back(contact::equivalent_conicity(t, a * 1e-3));
  }
  fig.series.push_back(s);
  out.add_figure(std::move(fig));
  out.note("tan gamma_e is the conicity of the conical wheelset whose kinematic oscillation of the same "
           "amplitude has the same wavelength, with the table's rolling-radius difference at the geometric "
           "contact points (e = 0.75 m, r0 = centred rolling radius).");
  return out;
}

}  // namespace

harness::CaseTable contact_cases() {
  return {
      {"verification/contact/profiles",
       "Generated S1002 against MBench_S1002_v3, UIC60 1:40 against the analytic 60E1 head (MBench rail reported)",
       true, profiles},
      {"verification/contact/geometry",
       "Contact table: rolling-radius symmetry and contact points against a brute-force gap minimisation",
       true, geometry_case},
      {"verification/contact/flange-jump", "Jump of the contact point to the flange root, with secondary points",
       true, flange_jump},
      {"verification/contact/hertz", "Hertz: sphere on plane, crossed cylinders, ellipses for B/A 1..100",
       true, hertz, {}, hertz_request},
      {"verification/contact/creep", "Kalker linear limit, Shen-Hedrick-Elkins saturation, FASTSIM",
       true, creep, {}, creep_request},
      {"verification/contact/conicity", "Equivalent conicity of S1002 / UIC60 1:40 / 1435 / 1360",
       true, conicity},
  };
}

}  // namespace railvv::verification
