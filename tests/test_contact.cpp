#define BOOST_TEST_MODULE contact
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "model/contact/conicity.hpp"
#include "model/contact/contact_forces.hpp"
#include "model/contact/contact_table.hpp"
#include "model/contact/creep_force.hpp"
#include "model/contact/hertz.hpp"
#include "model/contact/kalker.hpp"
#include "model/deck/contact_deck.hpp"
#include "model/geometry/profile_io.hpp"
#include "model/geometry/s1002.hpp"
#include "model/geometry/uic60_rail.hpp"

using namespace railvv;
using geometry::ProfileError;
using geometry::ProfileKind;
using geometry::Side;

namespace {

constexpr char kModule[] = "contact";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

std::filesystem::path repo() { return deck::source_dir(); }

const contact::ContactTable& default_table() {
  static const contact::ContactTable t = [] {
    contact::ContactOptions o;
    o.kalker_table_file = test::kalker_table_file();
    return contact::ContactTable::build(o);
  }();
  return t;
}

// Writes `text` to a file of this process's scratch folder and returns its path.
std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto p = test::scratch_dir(kModule) / name;
  std::ofstream(p) << text;
  return p;
}

// A plausible wheel in CSV (mm): S1002 sampled every 0.5 mm from the crest to the field side.
std::string s1002_csv(double from_mm = -55.0) {
  std::string s = "y_mm,z_mm\n";
  for (double S = from_mm; S <= 60.0 + 1e-9; S += 0.5) {
    s += std::to_string(S) + "," + std::to_string(geometry::s1002_height(S * 1e-3).z * 1e3) + "\n";
  }
  return s;
}

bool message_has(const std::exception& e, const std::string& what) {
  return std::string(e.what()).find(what) != std::string::npos;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(profiles)

BOOST_AUTO_TEST_CASE(s1002_landmarks) {
  // s1002_coefficients.md: flange height 28.0 mm at S = -55, F(-70) = 9.519, tread slope -0.0336.
  BOOST_TEST(geometry::s1002_height(-0.055).z == 0.028, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(geometry::s1002_height(-0.070).z == 0.009519259302, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(geometry::s1002_height(0.0).dz == -0.03358537058, boost::test_tools::tolerance(1e-9));
  // Continuity across the section ends (C/B and D/C carry the published 3.7e-5 and 1.2e-4 mm).
  for (double S : {32.15796, -26.0, -35.0, -38.426669071, -39.764473993, -49.662510381, -62.764705882}) {
    const double a = geometry::s1002_height((S - 1e-7) * 1e-3).z, b = geometry::s1002_height((S + 1e-7) * 1e-3).z;
    BOOST_TEST(std::abs(a - b) < 2e-7);
  }
  BOOST_CHECK_THROW(geometry::s1002_height(0.061), std::domain_error);
}

BOOST_AUTO_TEST_CASE(uic60_inclined_gauge_point) {
  // The inclined head's top shifts 300 mm * 1/40 = 7.5 mm to the field side of the rail axis, and
  // the gauge point (14 mm below the top) lies 43.03 mm to the gauge side (MBench file header).
  const geometry::Uic60Head head(0.025);
  BOOST_TEST(head(0.0).z == 0.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(std::abs(head(0.0).dz) < 1e-9);
  const contact::ContactTable& t = default_table();
  BOOST_TEST(t.pair().rail_gauge_s() - t.pair().rail_top_s() == -0.04303, boost::test_tools::tolerance(2e-4));
  // Upright: symmetric head.
  const geometry::Uic60Head upright(0.0);
  BOOST_TEST(upright(0.02).z == upright(-0.02).z, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(imports_match_generated) {
  const auto wheel = geometry::read_profile(repo() / "references/profiles/MBench_S1002_v3.prw", ProfileKind::wheel);
  for (double s : {-0.050, -0.030, 0.0, 0.030, 0.055}) {
    BOOST_TEST(std::abs(wheel.evaluate(s).z - geometry::s1002_height(s).z) < 2e-6);
  }
  const auto prr = geometry::read_profile_points(repo() / "references/profiles/MBench_UIC60_v3.prr", ProfileKind::rail);
  const auto ban = geometry::read_profile_points(repo() / "references/profiles/MBench_UIC60_v3.ban", ProfileKind::rail);
  BOOST_REQUIRE_EQUAL(prr.size(), ban.size());
  for (size_t i = 0; i < prr.size(); i += 50) {
    BOOST_TEST(std::abs(prr[i].s - ban[i].s) < 1e-8);
    BOOST_TEST(std::abs(prr[i].z - ban[i].z) < 1e-8);
  }
  // Measured MiniProf wheels: flange crest near S = -55 mm, ~28 mm high.
  for (const char* f : {"Car7216_0001r.whl", "avg_wheel.whl"}) {
    const auto w = geometry::read_profile(repo() / "references/profiles" / f, ProfileKind::wheel);
    BOOST_TEST(w.s_min() > -0.060);
    BOOST_TEST(w.s_min() < -0.050);
    BOOST_TEST(w.evaluate(w.s_min()).z > 0.025);
  }
  const auto csv = geometry::read_profile(temp_file("ok.csv", s1002_csv()), ProfileKind::wheel);
  BOOST_TEST(std::abs(csv.evaluate(-0.010).z - geometry::s1002_height(-0.010).z) < 5e-6);
}

BOOST_AUTO_TEST_CASE(bad_nan) {
  std::string text = s1002_csv();
  text.insert(text.find("\n", 40) + 1, "-10.0,nan\n");
  try {
    geometry::read_profile(temp_file("nan.csv", text), ProfileKind::wheel);
    BOOST_FAIL("no error");
  } catch (const ProfileError& e) {
    BOOST_TEST(message_has(e, "nan.csv:"));
    BOOST_TEST(message_has(e, "NaN"));
  }
}

BOOST_AUTO_TEST_CASE(bad_duplicate) {
  std::string text = "y_mm,z_mm\n";
  text += s1002_csv().substr(10);
  text += "60.0," + std::to_string(geometry::s1002_height(0.060).z * 1e3) + "\n";
  try {
    geometry::read_profile(temp_file("dup.csv", text), ProfileKind::wheel);
    BOOST_FAIL("no error");
  } catch (const ProfileError& e) {
    BOOST_TEST(message_has(e, "dup.csv:"));
    BOOST_TEST(message_has(e, "duplicate point"));
  }
}

BOOST_AUTO_TEST_CASE(bad_self_intersection) {
  // A loop: the outline goes forward, back over itself and forward again.
  std::string text = "y_mm,z_mm\n";
  for (double S = -55; S <= -20; S += 1) text += std::to_string(S) + "," + std::to_string(geometry::s1002_height(S * 1e-3).z * 1e3) + "\n";
  text += "-25.0,-2.0\n-22.0,5.0\n";
  for (double S = -15; S <= 60; S += 1) text += std::to_string(S) + "," + std::to_string(geometry::s1002_height(S * 1e-3).z * 1e3) + "\n";
  try {
    geometry::read_profile(temp_file("loop.csv", text), ProfileKind::wheel);
    BOOST_FAIL("no error");
  } catch (const ProfileError& e) {
    BOOST_TEST(message_has(e, "loop.csv:"));
    BOOST_TEST(message_has(e, "intersects itself"));
  }
}

BOOST_AUTO_TEST_CASE(bad_not_single_valued) {
  // An overhang on the flange face: between the crest and the taping line s turns back.
  std::string text = "y_mm,z_mm\n";
  for (double S = -55; S <= -40; S += 1) text += std::to_string(S) + "," + std::to_string(geometry::s1002_height(S * 1e-3).z * 1e3) + "\n";
  text += "-41.5,10.0\n-39.5,8.0\n";
  for (double S = -38; S <= 60; S += 1) text += std::to_string(S) + "," + std::to_string(geometry::s1002_height(S * 1e-3).z * 1e3) + "\n";
  try {
    geometry::read_profile(temp_file("fold.csv", text), ProfileKind::wheel);
    BOOST_FAIL("no error");
  } catch (const ProfileError& e) {
    BOOST_TEST(message_has(e, "fold.csv:"));
    BOOST_TEST(message_has(e, "not single-valued"));
  }
}

BOOST_AUTO_TEST_CASE(bad_no_flange) {
  std::string text = "y_mm,z_mm\n";
  for (double S = -55; S <= 60; S += 0.5) text += std::to_string(S) + "," + std::to_string(-0.03 * S) + "\n";
  try {
    geometry::read_profile(temp_file("flat.csv", text), ProfileKind::wheel);
    BOOST_FAIL("no error");
  } catch (const ProfileError& e) {
    BOOST_TEST(message_has(e, "flat.csv:"));
    BOOST_TEST(message_has(e, "lacks a flange"));
  }
}

BOOST_AUTO_TEST_CASE(bad_rail_without_gauge_corner) {
  std::string text = "y_mm,z_mm\n";
  for (double s = -30; s <= 30; s += 0.5) text += std::to_string(s) + "," + std::to_string(-s * s / 600.0) + "\n";
  try {
    geometry::read_profile(temp_file("rail.csv", text), ProfileKind::rail);
    BOOST_FAIL("no error");
  } catch (const ProfileError& e) {
    BOOST_TEST(message_has(e, "rail.csv:"));
    BOOST_TEST(message_has(e, "gauge corner"));
  }
}

BOOST_AUTO_TEST_CASE(bad_format) {
  BOOST_CHECK_THROW(geometry::read_profile(temp_file("x.txt", "1 2\n"), ProfileKind::wheel), ProfileError);
  BOOST_CHECK_THROW(geometry::read_profile(repo() / "references/profiles/MBench_UIC60_v3.prr", ProfileKind::wheel), ProfileError);
  try {
    geometry::read_profile(temp_file("hdr.csv", "a,b\n1,2\n"), ProfileKind::wheel);
    BOOST_FAIL("no error");
  } catch (const ProfileError& e) {
    BOOST_TEST(message_has(e, "hdr.csv:1:"));
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(hertz)

BOOST_AUTO_TEST_CASE(worked_example) {
  // references/contact/contact_formulas.md: R_w 0.46 m, crown 0.30 m, N 100 kN, E 210 GPa, nu 0.3.
  const double A = 0.5 / 0.46, B = 0.5 / 0.30;
  const auto shape = contact::hertz_shape(A, B);
  BOOST_TEST(shape.m == 1.1588, boost::test_tools::tolerance(5e-4));
  BOOST_TEST(shape.n == 0.8717, boost::test_tools::tolerance(5e-4));
  BOOST_TEST(shape.r == 0.98996, boost::test_tools::tolerance(1e-4));
  const auto h = contact::hertz_contact(shape, A, B, contact::plane_strain_modulus(210e9, 0.3), 100e3);
  BOOST_TEST(h.a_m == 7.16e-3, boost::test_tools::tolerance(2e-3));
  BOOST_TEST(h.b_m == 5.39e-3, boost::test_tools::tolerance(2e-3));
  BOOST_TEST(h.approach_m == 104.1e-6, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(h.stiffness_C == 9.41e10, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(h.max_pressure_Pa == 1238e6, boost::test_tools::tolerance(2e-3));
  // N = C p^1.5 closes on itself.
  BOOST_TEST(h.stiffness_C * std::pow(h.approach_m, 1.5) == 100e3, boost::test_tools::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(swapped_axes_and_errors) {
  const auto s1 = contact::hertz_shape(1.0, 5.0), s2 = contact::hertz_shape(5.0, 1.0);
  BOOST_TEST(s1.e2 == s2.e2, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s1.major_along_x);
  BOOST_TEST(!s2.major_along_x);
  BOOST_CHECK_THROW(contact::hertz_shape(1.0, 0.0), std::domain_error);
  BOOST_CHECK_THROW(contact::hertz_shape(-1.0, 1.0), std::domain_error);
  BOOST_TEST(contact::hertz_curvature_ratio(contact::hertz_shape(1.0, 37.0).e2) == 37.0,
             boost::test_tools::tolerance(1e-10));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(kalker)

BOOST_AUTO_TEST_CASE(table_nodes_and_nu_interpolation) {
  const auto k = contact::KalkerTable::load(test::kalker_table_file());
  // Nodes reproduce the table; nu = 0.3 reproduces the file's *_nu0.30_q columns.
  BOOST_TEST(k.at(0.1, 0.25).c11 == 3.31, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(k.at(1.0, 0.5).c23 == 1.63, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(k.at(1.0 / 0.2, 0.0).c22 == 6.96, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(k.at(0.1, 0.3).c11 == 3.5348, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(k.at(0.5, 0.3).c23 == 0.9535, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(k.at(1.0 / 0.3, 0.3).c22 == 6.5956, boost::test_tools::tolerance(1e-4));
  // Asymptotes join the table within a few per cent at g = 0.1.
  BOOST_TEST(k.at(0.0999, 0.3).c11 == k.at(0.1, 0.3).c11, boost::test_tools::tolerance(0.02));
  BOOST_TEST(k.at(1.0 / 0.0999, 0.3).c22 == k.at(10.0, 0.3).c22, boost::test_tools::tolerance(0.03));
  BOOST_CHECK_THROW(k.at(0.5, 0.6), std::domain_error);
  BOOST_CHECK_THROW(k.at(0.0, 0.3), std::domain_error);
}

BOOST_AUTO_TEST_CASE(saturation_and_fastsim) {
  const auto k = contact::KalkerTable::load(test::kalker_table_file());
  const double G = 210e9 / 2.6, mu = 0.3;
  const contact::EllipticContact c{6e-3, 4e-3, 80e3, k.at(1.5, 0.3)};
  // Small creepage: linear; large: mu N, along the creepage.
  const auto lin = contact::kalker_linear(c, {1e-7, 0, 0}, G);
  const auto she = contact::shen_hedrick_elkins(c, {1e-7, 0, 0}, G, mu);
  BOOST_TEST(she.longitudinal_N == lin.longitudinal_N, boost::test_tools::tolerance(1e-4));  // beta/3
  BOOST_TEST(lin.longitudinal_N < 0.0);
  const auto big = contact::shen_hedrick_elkins(c, {0.03, 0.04, 0}, G, mu);
  BOOST_TEST(std::hypot(big.longitudinal_N, big.lateral_N) == mu * 80e3, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(big.lateral_N / big.longitudinal_N == 0.04 / 0.03 * c.kalker.c22 / c.kalker.c11, boost::test_tools::tolerance(1e-9));
  const contact::Fastsim fs(40, 40);
  const auto f_small = fs.solve(c, {1e-7, 1e-7, 1e-6}, G, mu);
  const auto l_small = contact::kalker_linear(c, {1e-7, 1e-7, 1e-6}, G);
  BOOST_TEST(f_small.longitudinal_N == l_small.longitudinal_N, boost::test_tools::tolerance(0.01));
  BOOST_TEST(f_small.lateral_N == l_small.lateral_N, boost::test_tools::tolerance(0.01));
  const auto f_big = fs.solve(c, {0.05, 0, 0}, G, mu);
  BOOST_TEST(-f_big.longitudinal_N == mu * 80e3, boost::test_tools::tolerance(0.01));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(table)

BOOST_AUTO_TEST_CASE(symmetry_and_size) {
  const auto& t = default_table();
  BOOST_TEST(t.rows().size() == 481u);
  BOOST_TEST(t.dropped_points() == 0);
  const int mid = 240;
  BOOST_TEST(std::abs(t.rows()[mid].y_m) < 1e-12);
  BOOST_TEST(std::abs(contact::rolling_radius_difference(t, mid)) < 1e-9);
  for (int k = 0; k < 481; k += 7) {
    BOOST_TEST(contact::rolling_radius_difference(t, k) == -contact::rolling_radius_difference(t, 480 - k),
               boost::test_tools::tolerance(1e-7));
    BOOST_TEST(t.rows()[k].roll_rad == -t.rows()[480 - k].roll_rad, boost::test_tools::tolerance(1e-6));
  }
  // Towards the outer rail the outer wheel rolls on a larger radius and the outer side rises.
  BOOST_TEST(contact::rolling_radius_difference(t, 400) > 0.0);
  BOOST_TEST(t.rows()[400].roll_rad > 0.0);
}

BOOST_AUTO_TEST_CASE(interpolation_between_rows) {
  const auto& t = default_table();
  contact::WheelContactGeometry g;
  t.interpolate(Side::outer, 0.002025, g);
  const auto& a = t.rows()[280].wheels[0];
  const auto& b = t.rows()[281].wheels[0];
  bool any = false;
  for (int i = 0; i < contact::kMaxContactPoints; ++i) {
    if (!g.points[i].active) continue;
    any = true;
    BOOST_TEST(g.points[i].gamma_rad == 0.5 * (a.points[i].gamma_rad + b.points[i].gamma_rad), boost::test_tools::tolerance(1e-12));
  }
  BOOST_TEST(any);
  BOOST_CHECK_THROW(t.interpolate(Side::outer, 0.013, g), std::out_of_range);
}

BOOST_AUTO_TEST_CASE(flange_contact_appears) {
  const auto& t = default_table();
  const auto& row = t.rows()[480];  // y = +12 mm
  const auto& p = row.wheels[0].points[row.primary[0]];
  BOOST_TEST(p.gamma_rad > 0.6);
  BOOST_TEST((p.kind != contact::PointKind::tread));
  const auto& q = row.wheels[1].points[row.primary[1]];
  BOOST_TEST((q.kind == contact::PointKind::tread));
}

BOOST_AUTO_TEST_CASE(conicity_is_plausible) {
  const double c = contact::equivalent_conicity(default_table(), 0.003);
  BOOST_TEST(c > 0.05);
  BOOST_TEST(c < 0.5);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(forces)

BOOST_AUTO_TEST_CASE(pure_rolling_load_signs) {
  const auto& t = default_table();
  contact::ContactOptions o;
  const contact::ContactForceModel model(o);
  const contact::RunningConditions run{41.67, t.centred_rolling_radius_m(), 0.0, 0.75};
  for (Side w : geometry::kSides) {
    contact::WheelContactGeometry g;
    t.interpolate(w, 0.0, g);
    contact::PenetrationState pen;
    contact::PenetrationState::Displacements r;
    r.fill(Eigen::Vector3d::Zero());  // Eigen leaves a default-constructed vector uninitialised
    pen.reset(w, g, r, 80e-6);
    contact::WheelInput in;
    for (int i = 0; i < 3; ++i) in.points[i].penetration_m = pen.penetration(i);
    contact::WheelForces f;
    model.evaluate(w, g, in, run, f);
    BOOST_TEST(f.vertical_N > 20e3);
    // The normal leans towards the track centre: it pushes each rail outwards.
    BOOST_TEST(f.lateral_N * geometry::side_sign(w) > 0.0);
    // Lowering the wheel (r_w - r_r down) increases the penetration (eq. 38).
    r[0] = r[1] = r[2] = Eigen::Vector3d(0, 0, -1e-6);
    pen.update(w, g, r);
    for (int i = 0; i < 3; ++i) {
      if (g.points[i].active) BOOST_TEST(pen.penetration(i) > in.points[i].penetration_m);
    }
  }
}

// The table's slope force is the lateral force of the Hertz energy's potential in y:
// -d/dy sum_i 2/5 C_i(y) p_i(y)^(5/2) with p_i = P - delta_i(y) (a common approach P on fixed
// material), by central differences inside a table cell (the table is linear there), over the
// whole table on both wheels (tread, flange root and flange points, two-point contacts).
BOOST_AUTO_TEST_CASE(table_slope_force_is_minus_the_hertz_energy_gradient) {
  const auto& t = default_table();
  contact::ContactOptions o;
  const contact::ContactForceModel model(o);
  const contact::RunningConditions run{41.67, t.centred_rolling_radius_m(), 0.0, 0.75};
  constexpr double approach_m = 200e-6;
  const double dy = t.rows()[1].y_m - t.rows()[0].y_m, h = 1e-3 * dy;  // p^(5/2) is curved where p is small
  auto inputs = [&](const contact::WheelContactGeometry& g) {
    contact::WheelInput in;
    for (int i = 0; i < 3; ++i) in.points[i].penetration_m = g.points[i].active ? approach_m - g.points[i].delta_m : 0.0;
    return in;
  };
  auto energy_J = [&](Side w, double y) {
    contact::WheelContactGeometry g;
    t.interpolate(w, y, g);
    const contact::WheelInput in = inputs(g);
    double V = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double p = in.points[i].penetration_m;
      if (g.points[i].active && p > 0.0) V += 0.4 * g.points[i].hertz_C * p * p * std::sqrt(p);
    }
    return V;
  };
  int loaded = 0;
  for (Side w : geometry::kSides) {
    for (std::size_t k = 0; k + 1 < t.rows().size(); k += 5) {
      const double y = t.rows()[k].y_m + 0.37 * dy;
      contact::WheelContactGeometry g;
      t.interpolate(w, y, g);
      const contact::WheelInput in = inputs(g);
      contact::WheelForces f;
      model.evaluate(w, g, in, run, f);
      const double F = contact::table_slope_force_N(g, in, f);
      const double gradient = (energy_J(w, y + h) - energy_J(w, y - h)) / (2.0 * h);
      BOOST_TEST(std::abs(F + gradient) <= 1e-6 * std::abs(f.vertical_N) + 1e-9,
                 "y = " << y * 1e3 << " mm, " << geometry::name(w) << ": slope force " << F << " N, -dV/dy " << -gradient);
      if (std::abs(F) > 1.0) ++loaded;
    }
  }
  BOOST_TEST(loaded > 10);  // the check is not on a force that is zero everywhere
}

// The force model's derivatives (the implicit contact step's Jacobian) against central differences
// of evaluate() in the same inputs, over states from pure rolling to full sliding (beta from 0 to
// beyond Shen-Hedrick-Elkins' 3), tread and flange points, both wheels. Shen-Hedrick-Elkins is
// closed form: central differences of steps h carry the force's third derivative times h^2 / 6,
// below 1e-7 of the column here, so 1e-6 tells a wrong term from the differences' own error (a
// dropped d(ab)/dp term is 1/3 of the penetration column, a wrong saturation slope 1e-2 or more).
// FASTSIM's are forward differences: their error is the curvature over half a step, up to 1e-4 of
// the column where the traction saturates (the fast path's test's argument), so 1e-3.
BOOST_AUTO_TEST_CASE(derivatives_are_the_forces_derivatives) {
  const auto& t = default_table();
  int checked = 0, saturated = 0;
  for (const contact::CreepLaw law : {contact::CreepLaw::shen_hedrick_elkins, contact::CreepLaw::fastsim}) {
    contact::ContactOptions o;
    o.creep_law = law;
    const contact::ContactForceModel model(o);
    const double tolerance = law == contact::CreepLaw::shen_hedrick_elkins ? 1e-6 : 1e-3;
    const contact::RunningConditions run{41.67, t.centred_rolling_radius_m(), 1e-3, 0.75};
    for (Side w : geometry::kSides) {
      for (const double y : {0.0, 4e-3, 6.5e-3}) {  // tread; near and in flange contact (outer)
        contact::WheelContactGeometry g;
        t.interpolate(w, y, g);
        for (const double creep_m_s : {0.0, 0.02, 0.1, 0.6}) {
          contact::WheelInput in;
          in.angle_of_attack_rad = 1e-3;
          for (int i = 0; i < 3; ++i) {
            in.points[i].penetration_m = g.points[i].active ? 90e-6 - g.points[i].delta_m : 0.0;
            in.points[i].relative_velocity_m_s = {creep_m_s, -0.7 * creep_m_s, 0.2 * creep_m_s};
            in.points[i].relative_spin_rad_s = 0.3;
          }
          contact::WheelForces f;
          model.evaluate(w, g, in, run, f);
          contact::WheelForceDerivatives d;
          model.derivatives(w, g, in, run, f, d);
          for (int i = 0; i < 3; ++i) {
            if (!f.points[i].in_contact) {
              BOOST_TEST(d[i].penetration_N_per_m.isZero());
              continue;
            }
            const Eigen::Vector3d tangent = contact::lateral_tangent(w, g.points[i].gamma_rad);
            for (int k = 0; k < 3; ++k) {
              const double h = k == 0 ? 1e-9 : 1e-6;
              std::array<contact::WheelForces, 2> fp;
              for (int sign = 0; sign < 2; ++sign) {
                contact::WheelInput p = in;
                const double step = sign == 0 ? h : -h;
                if (k == 0) p.points[i].penetration_m += step;
                if (k == 1) p.points[i].relative_velocity_m_s.x() += step;
                if (k == 2) p.points[i].relative_velocity_m_s += step * tangent;
                model.evaluate(w, g, p, run, fp[sign]);
              }
              const Eigen::Vector3d central = (fp[0].points[i].on_wheel_N - fp[1].points[i].on_wheel_N) / (2.0 * h);
              const Eigen::Vector3d& analytic = k == 0 ? d[i].penetration_N_per_m
                                                : k == 1 ? d[i].longitudinal_velocity_N_s_per_m
                                                         : d[i].lateral_velocity_N_s_per_m;
              BOOST_TEST((analytic - central).norm() <= tolerance * central.norm() + 1e-9,
                         (law == contact::CreepLaw::fastsim ? "fastsim " : "she ") << geometry::name(w) << " y " << y * 1e3 << " mm, creep " << creep_m_s << " m/s, point "
                                            << i << ", input " << k << ": " << analytic.transpose() << " against " << central.transpose());
              ++checked;
            }
            const double resultant = std::hypot(f.points[i].creep.longitudinal_N, f.points[i].creep.lateral_N);
            if (resultant > 0.99 * o.friction * f.points[i].normal_N) ++saturated;
          }
        }
      }
    }
  }
  BOOST_TEST(checked > 100);
  BOOST_TEST(saturated > 5);  // the sliding branch (beta > 3) is among the states
}

BOOST_AUTO_TEST_CASE(yaw_and_curve_signs) {
  // A wheelset yawed towards the outer rail gets creep forces towards the outside of the curve on
  // both wheels, so it pushes the rails towards the inside (negative lateral on the rail).
  const auto& t = default_table();
  contact::ContactOptions o;
  const contact::ContactForceModel model(o);
  const contact::RunningConditions run{41.67, t.centred_rolling_radius_m(), 0.0, 0.75};
  contact::WheelContactGeometry g;
  t.interpolate(Side::inner, 0.0, g);
  contact::WheelInput in;
  in.angle_of_attack_rad = 0.002;
  for (int i = 0; i < 3; ++i) in.points[i].penetration_m = g.points[i].active ? 80e-6 - g.points[i].delta_m : 0.0;
  contact::WheelForces with, without;
  model.evaluate(Side::inner, g, in, run, with);
  in.angle_of_attack_rad = 0.0;
  model.evaluate(Side::inner, g, in, run, without);
  BOOST_TEST(with.lateral_N < without.lateral_N);
  // In a curve at the centred position the outer wheel slips forward (xi_x = s/R > 0): its creep
  // force on the rail points forward.
  const contact::RunningConditions curve{41.67, t.centred_rolling_radius_m(), 1e-3, 0.75};
  t.interpolate(Side::outer, 0.0, g);
  model.evaluate(Side::outer, g, in, curve, with);
  BOOST_TEST(with.longitudinal_N > 0.0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(deck_keys)

BOOST_AUTO_TEST_CASE(defaults_and_values) {
  auto d = deck::Deck::parse("[contact]\nfriction = 0.25\ncreep_law = \"fastsim\"\ngauge_m = 1.437\n", "t.toml");
  const auto o = deck::read_contact_options(d.root());
  BOOST_TEST(o.friction == 0.25);
  BOOST_TEST((o.creep_law == contact::CreepLaw::fastsim));
  BOOST_TEST(o.layout.gauge_m == 1.437);
  BOOST_TEST(o.wheel_profile == "S1002");
  BOOST_TEST(o.reference_load_N == 60e3);
  const auto e = deck::read_contact_options(deck::Deck::parse("", "empty.toml").root());
  BOOST_TEST(e.lateral_step_m == 5e-5);
}

BOOST_AUTO_TEST_CASE(errors_name_the_key) {
  auto expect = [](const std::string& text, const std::string& what) {
    try {
      deck::read_contact_options(deck::Deck::parse(text, "bad.toml").root());
      BOOST_ERROR("no error for " + text);
    } catch (const deck::DeckError& e) {
      BOOST_TEST(message_has(e, what), e.what());
      BOOST_TEST(message_has(e, "bad.toml"));
    }
  };
  expect("[contact]\nfrictoin = 0.3\n", "unknown key 'contact.frictoin'");
  expect("[contact]\nfriction = -0.1\n", "contact.friction");
  expect("[contact]\ncreep_law = \"polach\"\n", "contact.creep_law");
  expect("[contact]\nwheel_profile = \"nope.csv\"\n", "contact.wheel_profile");
  expect("[contact]\npoisson_ratio = 0.5\n", "contact.poisson_ratio");
  expect("[contact]\ngauge_m = 1.2\nflange_back_m = 1.3\n", "contact.gauge_m");
  expect("[contact]\nlateral_step_m = 7e-5\n", "contact.lateral_step_m");
  expect("[contact]\nlateral_step_m = 1e-9\n", "contact.lateral_step_m");  // was std::bad_alloc
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(command)

BOOST_AUTO_TEST_CASE(contact_table_csv) {
  const auto deck = temp_file("cli.toml", "[contact]\nlateral_min_m = -0.002\nlateral_max_m = 0.002\nlateral_step_m = 1e-4\n");
  const auto csv = test::scratch_dir(kModule) / "cli.csv";
  const std::string cmd = railvv::test::railvv_binary() + " contact-table " + deck.string() + " --out " + csv.string() + " > /dev/null";
  BOOST_REQUIRE_EQUAL(std::system(cmd.c_str()), 0);
  std::ifstream in(csv);
  std::string line, header;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = line;
      continue;
    }
    ++rows;
  }
  BOOST_TEST(header == "y_m,wheel,point,gamma_rad,dR_m,y_wheel_m,y_rail_m,delta_m,a_m,b_m,hertz_C_N_per_m1.5,approach_m");
  BOOST_TEST(rows >= 2 * 41);
  const auto bad = temp_file("cli_bad.toml", "[contact]\nfrction = 0.3\n");
  const std::string cmd2 = railvv::test::railvv_binary() + " contact-table " + bad.string() + " --out " + csv.string() + " 2> /dev/null";
  BOOST_TEST(std::system(cmd2.c_str()) != 0);
}

BOOST_AUTO_TEST_SUITE_END()
