#define BOOST_TEST_MODULE wheelset_receptance
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>
#include <sys/wait.h>

#include "model/deck/receptance_deck.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/deck/track_deck.hpp"
#include "model/deck/wheelset_deck.hpp"
#include "model/contact/contact_table.hpp"
#include "model/simulation/contact_patches.hpp"
#include "model/wheelset/contact_patch.hpp"
#include "model/wheelset/harmonic_field.hpp"
#include "model/wheelset/modal_receptance.hpp"
#include "model/wheelset/wheelset_model.hpp"
#include "model/wheelset/wheelset_receptance.hpp"
#include "verification/wheelset_direct_solve.hpp"

using namespace railvv;
using namespace railvv::wheelset;
using cd = std::complex<double>;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr char kModule[] = "wheelset_receptance";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A low cut-off unless a test needs other.
WheelsetOptions coarse(double f_max = 2000.0) { return test::coarse_wheelset(f_max); }

const WheelsetModel& coarse_model() {
  static const WheelsetModel ws = WheelsetModel::build(coarse(), test::cache_dir(kModule));
  return ws;
}

std::string deck_error(const std::string& text, bool wheelset = true) {
  return test::error_of<deck::DeckError>([&] {
    const deck::Deck d = deck::Deck::parse(text, "r.toml");
    if (wheelset) deck::read_wheelset_receptance(d.root());
    else deck::read_receptance(d.root());
  });
}

}  // namespace

BOOST_AUTO_TEST_SUITE(modal_receptance)

BOOST_AUTO_TEST_CASE(two_modes_against_the_closed_form) {
  // Two uncoupled modes: H = sum_i p_i l_i / (k_i - w^2 + i w c_i).
  Eigen::MatrixXd K = Eigen::Vector2d(4.0e6, 9.0e6).asDiagonal(), C = Eigen::Vector2d(3.0, 5.0).asDiagonal();
  const ModalReceptance h(K, C);
  Eigen::MatrixXd probe(1, 2), load(2, 1);
  probe << 0.5, -2.0;
  load << 1.5, 0.25;
  for (double f : {10.0, 300.0, 480.0, 1000.0}) {
    const double w = kTwoPi * f;
    const cd expected = 0.5 * 1.5 / (cd(4.0e6 - w * w, 3.0 * w)) + -2.0 * 0.25 / (cd(9.0e6 - w * w, 5.0 * w));
    BOOST_TEST(std::abs(h.at(f, probe, load)(0, 0) - expected) <= 1e-12 * std::abs(expected));
  }
  BOOST_TEST(contains(test::error_of([&] { h.at(0.0, probe, load); }), "f must be > 0"));
  BOOST_TEST(contains(test::error_of([&] { h.at(10.0, probe.leftCols(1), load); }), "probe"));
}

BOOST_AUTO_TEST_CASE(gyroscopic_reciprocity) {
  // A gyroscopic (skew) damping term breaks symmetry: H(Omega) = H(-Omega)^T, not H(Omega)^T.
  Eigen::MatrixXd K(3, 3), G(3, 3);
  K << 5e6, 1e5, 0, 1e5, 7e6, 2e5, 0, 2e5, 9e6;
  G << 0, 400, -100, -400, 0, 250, 100, -250, 0;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::MatrixXd D = 2.0 * Eigen::Vector3d(1, 2, 3).asDiagonal();
  const ModalReceptance plus(K, G + D), minus(K, -G + D);
  const Eigen::MatrixXcd Hp = plus.at(400.0, I, I), Hm = minus.at(400.0, I, I);
  BOOST_TEST((Hp - Hm.transpose()).norm() <= 1e-12 * Hp.norm());
  BOOST_TEST((Hp - Hp.transpose()).norm() >= 1e-3 * Hp.norm());
}

BOOST_AUTO_TEST_CASE(coupled_model_dynamics_zero_the_spin_mode) {
  const WheelsetModel& ws = coarse_model();
  const FrameMotion m = FrameMotion::steady_curve(150.0 / 3.6, 1000.0, 0.1, 0.46);
  const ModalDynamics d = ModalDynamics::of(ws, m);
  const Eq26 e = ws.equations(m);
  BOOST_TEST(d.stiffness.row(d.spin_mode).norm() == 0.0);
  BOOST_TEST(d.stiffness.col(d.spin_mode).norm() == 0.0);
  Eigen::MatrixXd expected = e.gyroscopic();
  expected.diagonal() += ws.modal_damping_coefficients();
  BOOST_TEST((d.damping - expected).norm() == 0.0);
  BOOST_TEST(d.spin_rad_s == e.spin_rad_s);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(receptance_curve)

BOOST_AUTO_TEST_CASE(rows_labels_and_reciprocity_at_rest) {
  const WheelsetModel& ws = coarse_model();
  WheelsetReceptanceOptions o;
  o.direction = geometry::Direction::both;
  o.cross_direction = true;
  o.f_min_Hz = 50.0;
  o.f_max_Hz = 1500.0;
  o.points = 7;
  const auto rows = wheelset_receptance_curve(ws, ModalDynamics::of(ws, FrameMotion{}), o);
  BOOST_TEST(rows.size() == 4u * 7u);
  BOOST_TEST(rows.front().position == "outer_tread");
  BOOST_TEST(rows.front().response == "point");
  // Rows: (vertical force: vertical, lateral response), (lateral force: vertical, lateral response).
  for (int j = 0; j < 7; ++j) {
    const auto& vl = rows[7 + j];
    const auto& lv = rows[14 + j];
    BOOST_TEST(vl.direction == "vertical");
    BOOST_TEST(vl.response_direction == "lateral");
    BOOST_TEST(lv.direction == "lateral");
    BOOST_TEST(lv.response_direction == "vertical");
    BOOST_TEST(std::abs(vl.receptance_m_per_N - lv.receptance_m_per_N) <= 1e-10 * std::abs(vl.receptance_m_per_N));
  }
  // Far below the first elastic mode the point receptance is mass-like: displacement against the force.
  BOOST_TEST(rows.front().receptance_m_per_N.real() < 0.0);
  o.cross_direction = false;
  BOOST_TEST(wheelset_receptance_curve(ws, ModalDynamics::of(ws, FrameMotion{}), o).size() == 2u * 7u);
}

BOOST_AUTO_TEST_CASE(cross_wheel_and_off_tread_errors) {
  const WheelsetModel& ws = coarse_model();
  WheelsetReceptanceOptions o;
  o.response = WheelReceptanceResponse::cross_wheel;
  o.side = geometry::Side::inner;
  o.points = 3;
  const auto rows = wheelset_receptance_curve(ws, ModalDynamics::of(ws, FrameMotion{}), o);
  BOOST_TEST(rows.front().position == "inner_tread");
  BOOST_TEST(rows.front().response == "cross_wheel");
  o.contact_y_m = 0.4;
  const std::string e = test::error_of<WheelsetError>([&] { wheelset_receptance_curve(ws, ModalDynamics::of(ws, FrameMotion{}), o); });
  BOOST_TEST(contains(e, "receptance.contact_y_m = 0.4"));
  BOOST_TEST(contains(e, "running surface of the inner wheel"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(direct_solve)

BOOST_AUTO_TEST_CASE(low_frequency_limit_is_the_rigid_body_plus_the_static_flexibility) {
  // At 2 Hz, far below the first elastic mode (77 Hz), the free wheelset is a rigid body,
  // -(F/m + (J^-1 (d x F)) x d) / w^2 from the polygon's exact integrals (harmonics 0 and 1 carry
  // the translations and rotations), plus its elastic static flexibility to (2/77)^2 of the latter.
  // Round-off: K - w^2 M at 2 Hz has a condition number of about (w_max / w)^2 > 1e9 on this mesh,
  // so the LU's relative error is some 1e-7 of |H| ~ |rigid| (seen: reading the section's
  // coordinates correctly rounded, a change in their last digit, took the residual from below
  // 6.4e-13 to 7.7e-13, 1.7e-7 of |rigid|); 1e-6 |rigid| bounds it and still holds the elastic
  // term (G ~ 1.4e-4 |rigid|) to about 1 %.
  const WheelsetModel& ws = coarse_model();
  const ModalBasis& b = ws.basis();
  verification::DirectHarmonicSolve direct(b.mesh, b.material, b.highest_harmonic, 0.0);
  const TreadPoint p = tread_point(ws, geometry::Side::outer, 0.0);
  const auto e = ws.section().integrals(b.material.density_kg_per_m3);
  const Eigen::Vector3d u = spatial_point(p.y_m, p.r_m, std::numbers::pi), c(0.0, e.centre_y_m, 0.0);
  const Eigen::Vector3d J(e.diametral_inertia_kg_m2, e.axial_inertia_kg_m2, e.diametral_inertia_kg_m2);
  const double f = 2.0, w = kTwoPi * f;
  BOOST_REQUIRE(b.first_elastic_Hz() > 70.0);
  const std::vector<verification::MeridianForce> forces = {{p.y_m, p.r_m, std::numbers::pi, Eigen::Vector3d::UnitZ()},
                                                           {p.y_m, p.r_m, std::numbers::pi, Eigen::Vector3d::UnitY()}};
  const Eigen::MatrixXcd H = direct.receptance(f, forces, forces);
  const Eigen::MatrixXd G = direct.elastic_static_flexibility(forces, forces);
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d F = forces[k].direction, d = u - c;
      const double rigid = -forces[i].direction.dot(F / e.mass_kg + (d.cross(F)).cwiseQuotient(J).cross(d)) / (w * w);
      BOOST_TEST(std::abs(H(i, k).real() - rigid - G(i, k)) <= 1e-3 * std::sqrt(G(i, i) * G(k, k)) + 1e-6 * std::abs(rigid));
    }
  // Reciprocity of the direct solve, to its round-off.
  BOOST_TEST(std::abs(H(0, 1) - H(1, 0)) <= 1e-6 * H.cwiseAbs().maxCoeff());
}

BOOST_AUTO_TEST_CASE(split_damping_and_the_complex_factorisation_give_one_solution) {
  // The default route factorises K - w^2 M and iterates the damping; the other factorises the
  // complex matrix. Below the first elastic mode the split route holds alone and agrees with the
  // complex one to rounding; at that mode's frequency K - w^2 M is singular, the splitting cannot
  // contract, and the solve must fall back (counted) and still agree.
  const WheelsetModel& ws = coarse_model();
  const ModalBasis& b = ws.basis();
  const double f_mode = b.first_elastic_Hz();
  const double beta = 2.0 * 0.02 / (kTwoPi * f_mode);  // 2 % damping at that mode
  using Route = verification::DirectHarmonicSolve::Route;
  verification::DirectHarmonicSolve split(b.mesh, b.material, b.highest_harmonic, beta);
  verification::DirectHarmonicSolve complex(b.mesh, b.material, b.highest_harmonic, beta, Route::complex_factorisation);
  const TreadPoint p = tread_point(ws, geometry::Side::outer, 0.0);
  const std::vector<verification::MeridianForce> forces = {{p.y_m, p.r_m, std::numbers::pi, Eigen::Vector3d::UnitZ()},
                                                           {p.y_m, p.r_m, std::numbers::pi, Eigen::Vector3d::UnitY()}};
  auto agree = [](const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& c) {
    return (a - c).cwiseAbs().maxCoeff() <= 1e-9 * c.cwiseAbs().maxCoeff();
  };
  const Eigen::MatrixXcd below = split.receptance(0.5 * f_mode, forces, forces);
  BOOST_TEST(split.complex_factorisations() == 0);
  BOOST_TEST(agree(below, complex.receptance(0.5 * f_mode, forces, forces)));
  const Eigen::MatrixXcd at = split.receptance(f_mode, forces, forces);
  BOOST_TEST(split.complex_factorisations() >= 1);
  BOOST_TEST(split.complex_factorisations() < b.highest_harmonic + 1);  // the mode's harmonic, not all
  BOOST_TEST(agree(at, complex.receptance(f_mode, forces, forces)));
  BOOST_TEST(complex.complex_factorisations() == 2 * (b.highest_harmonic + 1));
}

BOOST_AUTO_TEST_CASE(static_flexibility_holds_more_than_the_kept_modes) {
  // The elastic static flexibility is sum_i phi phi / omega_i^2 over every FE mode: symmetric,
  // positive, and larger than the part of the kept modes (the dropped modes add positive terms).
  const WheelsetModel& ws = coarse_model();
  const ModalBasis& b = ws.basis();
  const verification::DirectHarmonicSolve direct(b.mesh, b.material, b.highest_harmonic, 0.0);
  const TreadPoint p = tread_point(ws, geometry::Side::outer, 0.0);
  const std::vector<verification::MeridianForce> forces = {{p.y_m, p.r_m, std::numbers::pi, Eigen::Vector3d::UnitZ()},
                                                           {p.y_m, p.r_m, std::numbers::pi, Eigen::Vector3d::UnitY()}};
  const Eigen::MatrixXd G = direct.elastic_static_flexibility(forces, forces);
  BOOST_TEST(std::abs(G(0, 1) - G(1, 0)) <= 1e-9 * std::sqrt(G(0, 0) * G(1, 1)));
  for (int a = 0; a < 2; ++a) {
    const Eigen::RowVectorXd phi = tread_projection(ws, p, forces[a].direction);
    double kept = 0.0;
    for (int i = 0; i < ws.mode_count(); ++i)
      if (!b.modes[i].rigid) kept += phi(i) * phi(i) / ws.tensors().omega2(i);
    BOOST_TEST(G(a, a) > kept);
    BOOST_TEST(kept > 0.2 * G(a, a));
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(contact_patch)

// Means over the unit disc with the Hertz weight sqrt(1 - rho^2): int rho^(2k+1) sqrt(1 - rho^2) drho
// = B(k + 1, 3/2) / 2, so <rho^2> = (4/15) / (2/3) = 2/5 and <rho^4> = (16/105) / (2/3) = 8/35; with
// <cos^2> = 1/2, <cos^4> = 3/8, <cos^2 sin^2> = 1/8: <xi^2> = 1/5, <xi^4> = 3/35, <xi^2 eta^2> = 1/35.
// (A uniform mean would give <xi^2> = 1/4: the checks tell the pressure weighting from it.)
BOOST_AUTO_TEST_CASE(hertz_mean_of_polynomials_against_the_closed_forms) {
  const ContactPatch e{0.007, 0.004};
  const double a = e.a_m, b = e.b_m;
  auto mean = [&](auto f) { return hertz_mean(e, f); };
  BOOST_TEST(mean([](double, double) { return 1.0; }) == 1.0, boost::test_tools::tolerance(1e-14));
  // A shape linear across the ellipse averages to its centre value.
  BOOST_TEST(std::abs(mean([](double x, double s) { return 2.5 + 300.0 * x - 700.0 * s; }) - 2.5) <= 1e-14);
  // A quadratic: c + (k_xx a^2 + k_ss b^2) / 5; the x s term and the odd ones average out.
  const double c = 1.0, kxx = 4.0e4, kxs = -3.0e5, kss = 9.0e4;
  const double quadratic = mean([&](double x, double s) { return c + 50.0 * x + 20.0 * s + kxx * x * x + kxs * x * s + kss * s * s; });
  BOOST_TEST(std::abs(quadratic - (c + (kxx * a * a + kss * b * b) / 5.0)) <= 1e-14);
  // Degree 4 and 5, where the 12-node rule is still exact.
  BOOST_TEST(mean([](double x, double) { return x * x * x * x; }) == 3.0 * std::pow(a, 4) / 35.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(mean([](double x, double s) { return x * x * s * s; }) == a * a * b * b / 35.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(std::abs(mean([&](double x, double s) { return x * x * x * s * s / (a * a * a * b * b); })) <= 1e-14);
  // Beyond polynomials: the pressure's marginal along x is 3/4 (1 - u^2) (u = x / a), so
  // <cos(k x)> = 3 (sin z - z cos z) / z^3, z = k a; the rule's error starts at z^6 / 15120 (4e-6 at z = 0.5).
  for (double z : {0.2, 0.5}) {
    const double k = z / a, exact = 3.0 * (std::sin(z) - z * std::cos(z)) / (z * z * z);
    BOOST_TEST(std::abs(mean([&](double x, double) { return std::cos(k * x); }) - exact) <= 5e-6 * std::pow(z / 0.5, 6));
  }
}

BOOST_AUTO_TEST_CASE(contact_modes_over_the_ellipse_of_a_real_wheel) {
  const WheelsetModel& ws = coarse_model();
  const TreadPoint p = tread_point(ws, geometry::Side::outer, 0.0);
  const PointModes point = contact_modes(ws.sampler(), ws.section(), p.y_m, std::numbers::pi, nullptr);
  BOOST_TEST((point.phi - ws.sampler().at_meridian(p.y_m, p.r_m, std::numbers::pi).phi).norm() == 0.0);
  const ContactPatch none{0.0, 0.0}, e{0.0065, 0.0045};
  const PointModes collapsed = contact_modes(ws.sampler(), ws.section(), p.y_m, std::numbers::pi, &none);
  BOOST_TEST((collapsed.phi - point.phi).norm() <= 1e-14 * point.phi.norm());
  const PointModes mean = contact_modes(ws.sampler(), ws.section(), p.y_m, std::numbers::pi, &e);
  // An independent mean: a 40 x 64 polar midpoint grid with the Hertz weight, the ellipse laid on
  // the outline by arc length (the outline is straight on the tread at this scale) and on the
  // wheel's circle by angle x / r. Its own error is O(1 / 40^2) of the shapes' curvature term.
  const double h = 0.5e-4;
  const double slope = (ws.section().outer_radius_at(p.y_m + h) - ws.section().outer_radius_at(p.y_m - h)) / (2.0 * h);
  Eigen::Matrix3Xd reference = Eigen::Matrix3Xd::Zero(3, ws.mode_count());
  double total = 0.0;
  for (int i = 0; i < 40; ++i)
    for (int k = 0; k < 64; ++k) {
      const double rho = (i + 0.5) / 40.0, phi = kTwoPi * (k + 0.5) / 64.0;
      const double w = rho * std::sqrt(1.0 - rho * rho);
      const double y = p.y_m + e.b_m * rho * std::sin(phi) / std::sqrt(1.0 + slope * slope);
      reference += w * ws.sampler().at_meridian(y, ws.section().outer_radius_at(y), std::numbers::pi + e.a_m * rho * std::cos(phi) / p.r_m).phi;
      total += w;
    }
  reference /= total;
  // Rigid translations are uniform fields (the same vector at the tread and at the axle-box seat).
  const Eigen::Matrix3Xd seat = ws.sampler().axle_box(1.0).phi;
  int changed = 0, translations = 0;
  for (int m = 0; m < ws.mode_count(); ++m) {
    const double scale = std::max(point.phi.col(m).norm(), reference.col(m).norm());
    BOOST_TEST((mean.phi.col(m) - reference.col(m)).norm() <= 2e-4 * scale, "mode " << m);
    if ((mean.phi.col(m) - point.phi.col(m)).norm() > 1e-6 * scale) ++changed;
    if (ws.basis().modes[m].rigid && (seat.col(m) - point.phi.col(m)).norm() <= 1e-9 * scale) {
      ++translations;  // a uniform field's mean is its value
      BOOST_TEST((mean.phi.col(m) - point.phi.col(m)).norm() <= 1e-12 * scale, "mode " << m);
    }
  }
  BOOST_TEST(translations == 3);
  // The averaging changes the elastic shapes (it is not the point value under another name).
  BOOST_TEST(changed > 0);
  // The coupled model's table rows are these means.
  const double y_row = p.y_m;
  const SurfaceModeTable table(ws.basis(), ws.section(), y_row - 0.01, y_row + 0.01, 0.5e-3, std::numbers::pi,
                               [&](double) { return e; });
  Eigen::Matrix3Xd phi(3, ws.mode_count()), L_phi(3, ws.mode_count());
  table.evaluate(y_row, phi, L_phi);
  BOOST_TEST((phi - mean.phi).norm() <= 1e-12 * mean.phi.norm());
  BOOST_TEST((L_phi - mean.L_phi).norm() <= 1e-12 * mean.L_phi.norm());
}

BOOST_AUTO_TEST_CASE(nominal_patches_are_the_tables_ellipses_at_the_wheel_load) {
  contact::ContactOptions paper;
  paper.kalker_table_file = test::kalker_table_file();
  const contact::ContactTable table = contact::ContactTable::build(paper);
  const double load_N = 0.5 * 120e3, scale = std::cbrt(load_N / table.options().reference_load_N);
  const simulation::NominalContactPatches patches(table, geometry::Side::outer, load_N);
  // The centred wheelset's geometric point on the outer wheel.
  contact::WheelContactGeometry g;
  table.interpolate(geometry::Side::outer, 0.0, g);
  const contact::ContactPoint& c = g.points[contact::primary_point(g)];
  const ContactPatch at = patches.at(c.y_wheel_m);
  BOOST_TEST(at.a_m == scale * c.a_ref_m, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(at.b_m == scale * c.b_ref_m, boost::test_tools::tolerance(1e-9));
  // By the section's y on the outer wheel: y = taping half distance + y_wheel.
  const double s_w = table.options().layout.taping_half_distance_m();
  const ContactPatch by_y = patches.by_surface_y(geometry::Side::outer, s_w)(s_w + c.y_wheel_m);
  BOOST_TEST(by_y.a_m == at.a_m);
  // A few-millimetre ellipse on the tread of a 920 mm wheel at 60 kN.
  BOOST_TEST(at.a_m > 3e-3);
  BOOST_TEST(at.a_m < 1e-2);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(deck_keys)

BOOST_AUTO_TEST_CASE(wheelset_contact_shape_key) {
  auto read = [](const std::string& text) { return deck::read_wheelset_options(deck::Deck::parse(text, "w.toml").root()); };
  BOOST_TEST((read("").contact_shape == ContactShape::point));
  BOOST_TEST((read("[wheelset]\ncontact_shape = \"patch\"\n").contact_shape == ContactShape::patch));
  const std::string e = test::error_of<deck::DeckError>([&] { read("[wheelset]\ncontact_shape = \"ellipse\"\n"); });
  BOOST_TEST(contains(e, "w.toml:2"));
  BOOST_TEST(contains(e, "wheelset.contact_shape"));
  BOOST_TEST(contains(e, "\"point\", \"patch\""));
}

BOOST_AUTO_TEST_CASE(wheelset_receptance_keys) {
  const deck::Deck d = deck::Deck::parse(R"(
[receptance]
structure = "wheelset"
position = "inner_tread"
contact_y_m = -0.005
direction = "both"
response = "cross_wheel"
cross_direction = true
speed = "run"
f_min_Hz = 20
f_max_Hz = 2000
points = 50
)", "r.toml");
  BOOST_TEST((deck::read_receptance_structure(d.root()) == deck::ReceptanceStructure::wheelset));
  const deck::WheelsetReceptanceRequest r = deck::read_wheelset_receptance(d.root());
  BOOST_TEST((r.options.side == geometry::Side::inner));
  BOOST_TEST(r.options.contact_y_m == -0.005);
  BOOST_TEST((r.options.direction == geometry::Direction::both));
  BOOST_TEST((r.options.response == WheelReceptanceResponse::cross_wheel));
  BOOST_TEST(r.options.cross_direction);
  BOOST_TEST(r.at_speed);
  BOOST_TEST(r.options.points == 50);
  // A run deck accepts a wheelset [receptance] beside it.
  BOOST_CHECK_NO_THROW(deck::read_scenario(d));
  // Defaults: outer tread, vertical, point, at rest.
  const deck::Deck e = deck::Deck::parse("[receptance]\nstructure = \"wheelset\"\n", "e.toml");
  const deck::WheelsetReceptanceRequest q = deck::read_wheelset_receptance(e.root());
  BOOST_TEST((q.options.side == geometry::Side::outer));
  BOOST_TEST((q.options.direction == geometry::Direction::vertical));
  BOOST_TEST(!q.at_speed);
  BOOST_TEST((deck::read_receptance_structure(deck::Deck::parse("", "t.toml").root()) == deck::ReceptanceStructure::track));
}

BOOST_AUTO_TEST_CASE(errors_name_the_key_and_the_valid_values) {
  const std::string head = "[receptance]\nstructure = \"wheelset\"\n";
  std::string e = deck_error(head + "position = \"mid_span\"\n");
  BOOST_TEST(contains(e, "r.toml:3"));
  BOOST_TEST(contains(e, "receptance.position"));
  BOOST_TEST(contains(e, "\"outer_tread\", \"inner_tread\""));
  e = deck_error(head + "direction = \"up\"\n");
  BOOST_TEST(contains(e, "\"vertical\", \"lateral\", \"both\""));
  e = deck_error(head + "response = \"transfer\"\n");
  BOOST_TEST(contains(e, "\"point\", \"cross_wheel\""));
  e = deck_error(head + "speed = \"fast\"\n");
  BOOST_TEST(contains(e, "\"rest\", \"run\""));
  e = deck_error(head + "f_min_Hz = 0\n");
  BOOST_TEST(contains(e, "receptance.f_min_Hz"));
  e = deck_error(head + "f_min_Hz = 100\nf_max_Hz = 50\n");
  BOOST_TEST(contains(e, "greater than f_min_Hz"));
  // A track key in a wheelset receptance is unknown there, and the valid keys are listed.
  e = deck_error(head + "loading = \"one_rail\"\n");
  BOOST_TEST(contains(e, "unknown key 'receptance.loading'"));
  BOOST_TEST(contains(e, "contact_y_m"));
  e = test::error_of<deck::DeckError>(
      [] { deck::read_receptance_structure(deck::Deck::parse("[receptance]\nstructure = \"bridge\"\n", "r.toml").root()); });
  BOOST_TEST(contains(e, "\"track\", \"wheelset\""));
  // The track's reader (and so `calibrate track`) refuses a wheelset receptance.
  e = deck_error(head, false);
  BOOST_TEST(contains(e, "receptance.structure"));
  BOOST_TEST(contains(e, "\"track\""));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(command)

BOOST_AUTO_TEST_CASE(receptance_command_writes_the_wheelset_table_and_names_bad_keys) {
  const auto dir = test::scratch_dir(kModule);
  const auto deck = dir / "wheelset_receptance.toml";
  const std::string wheelset = "[wheelset]\nmax_frequency_Hz = 1500.0\nelement_size_m = 0.05\nelements_across_thickness = 1.5\n"
                               "corner_refinement = 0.5\n";
  std::ofstream(deck) << wheelset
                      << "[run]\nspeed_kmh = 150\n[receptance]\nstructure = \"wheelset\"\ndirection = \"both\"\n"
                         "cross_direction = true\nspeed = \"run\"\nf_min_Hz = 100\nf_max_Hz = 1000\npoints = 5\n";
  const auto csv = dir / "wheelset_receptance.csv", log = dir / "wheelset_receptance.log";
  const std::string cache = " --cache " + test::cache_dir(kModule).string();
  const std::string run = railvv::test::railvv_binary() + " receptance " + deck.string() + " --out " + csv.string() + cache +
                          " > " + log.string() + " 2>&1";
  BOOST_REQUIRE(std::system(run.c_str()) == 0);
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  BOOST_TEST(header == "f_Hz,position,direction,response,response_direction,receptance_m_per_N,phase_deg,real_m_per_N,imag_m_per_N");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  BOOST_TEST(rows == 4 * 5);
  std::ofstream(deck) << wheelset << "[receptance]\nstructure = \"wheelset\"\nposition = \"mid_span\"\n";
  const int rc = std::system((railvv::test::railvv_binary() + " receptance " + deck.string() + " --out " + csv.string() + cache +
                              " > " + log.string() + " 2>&1").c_str());
  BOOST_TEST(WEXITSTATUS(rc) == 2);
  std::ifstream l(log);
  const std::string message((std::istreambuf_iterator<char>(l)), std::istreambuf_iterator<char>());
  BOOST_TEST(contains(message, "wheelset_receptance.toml:8"));
  BOOST_TEST(contains(message, "receptance.position"));
  BOOST_TEST(contains(message, "\"outer_tread\", \"inner_tread\""));
}

BOOST_AUTO_TEST_SUITE_END()
