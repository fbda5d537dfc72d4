#define BOOST_TEST_MODULE track
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <cmath>
#include <fstream>
#include <complex>
#include <numbers>

#include "model/deck/track_deck.hpp"
#include "model/track/coupled_receptance.hpp"
#include "model/track/receptance_curve.hpp"
#include "model/track/track.hpp"
#include "model/track/track_dynamics.hpp"
#include "verification/track_closed_forms.hpp"

using namespace railvv;
using namespace railvv::track;
using cd = std::complex<double>;

namespace {

constexpr char kModule[] = "track";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

const RailSection& uic60() { return test::uic60_section(); }

// A small track so that dense reference solves stay cheap.
TrackOptions small_options(int sleepers = 8, double f_max = 3000.0) {
  TrackOptions o;
  o.rail_file = test::builtin_rail_file();
  o.sleepers = sleepers;
  o.max_frequency_Hz = f_max;
  return o;
}

// Dense reference: all modal coordinates of both rails, every station explicit (no Bloch
// transform, no rigid-mode bordering): (diag(D) + sum_i S_i^T Z S_i) q = sum_l Phi_l^T load_l.
cd dense_receptance(const Track& t, const std::vector<AxisLoad>& loads, const AxisProbe& probe,
                    double f_Hz) {
  const double w = 2.0 * std::numbers::pi * f_Hz;
  const int n0 = t.rail(Side::outer).mode_count(), n1 = t.rail(Side::inner).mode_count();
  const int n = n0 + n1;
  auto rows = [&](Side side, double x) {
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(3, n);
    const CyclicRail& rail = t.rail(side);
    ModeShapes phi(rail.mode_count());
    rail.shapes(x, phi);
    R.middleCols(side == Side::outer ? 0 : n0, rail.mode_count()) = phi.value.topRows(3);
    return R;
  };
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(n, n);
  for (int j = 0; j < 2; ++j) {
    const CyclicRail& rail = t.rail(kSides[j]);
    for (int r = 0; r < rail.mode_count(); ++r) {
      const double wr = rail.mode(r).omega_rad_s;
      A(j * n0 + r, j * n0 + r) = cd(wr * wr - w * w, 2.0 * rail.modal_damping() * wr * w);
    }
  }
  const Matrix6c Z = t.station().condensed_dynamic_stiffness(w);
  for (int i = 0; i < t.sleepers(); ++i) {
    Eigen::MatrixXd S(6, n);
    S.topRows(3) = rows(Side::outer, t.sleeper_position_m(Side::outer, i));
    S.bottomRows(3) = rows(Side::inner, t.sleeper_position_m(Side::inner, i));
    A += S.transpose().cast<cd>() * Z * S.cast<cd>();
  }
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(n);
  for (const auto& l : loads) b += (rows(l.side, l.x_m).transpose() * l.components).cast<cd>();
  const Eigen::VectorXcd q = A.partialPivLu().solve(b);
  return ((probe.weights.transpose() * rows(probe.side, probe.x_m)).cast<cd>() * q)(0);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(rail_modes)

BOOST_AUTO_TEST_CASE(every_mode_solves_its_dispersion_relation) {
  const CyclicRail rail(uic60(), 42.0, 8000.0, 0.01);
  BOOST_TEST(rail.mode_count() > 1000);
  for (const RailMode& m : rail.modes()) {
    BOOST_TEST(m.omega_rad_s < 2.0 * std::numbers::pi * 8000.0);
    const FamilyConstants& c = rail.constants(m.family);
    const double k = m.wavenumber_per_m, w2 = m.omega_rad_s * m.omega_rad_s;
    if (m.family == Family::torsion) {
      BOOST_TEST(w2 == k * k * c.stiffness_bending / c.inertia_translation,
                 boost::test_tools::tolerance(1e-12));
      continue;
    }
    // (K - w^2 M)(A, B) = 0 row by row, relative to the size of the terms.
    const double A = m.displacement_amplitude, B = m.rotation_amplitude;
    const double r1 = (c.stiffness_shear * k * k - c.inertia_translation * w2) * A + c.stiffness_shear * k * B;
    const double s1 = std::abs(c.stiffness_shear * k * k * A) + std::abs(c.inertia_translation * w2 * A) +
                      std::abs(c.stiffness_shear * k * B) + 1e-300;
    const double r2 = c.stiffness_shear * k * A +
                      (c.stiffness_bending * k * k + c.stiffness_shear - c.inertia_rotation * w2) * B;
    const double s2 = std::abs(c.stiffness_shear * k * A) +
                      std::abs((c.stiffness_bending * k * k + c.stiffness_shear) * B) +
                      std::abs(c.inertia_rotation * w2 * B) + 1e-300;
    BOOST_TEST(std::abs(r1) / s1 < 1e-12);
    BOOST_TEST(std::abs(r2) / s2 < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(modes_are_mass_orthonormal) {
  const CyclicRail rail(uic60(), 6.0, 8000.0, 0.01);
  // Trapezoidal rule on a periodic trigonometric polynomial is exact above twice the top n.
  int n_top = 0;
  for (Family f : kFamilies) n_top = std::max(n_top, rail.max_wavenumber_index(f));
  const int points = 4 * n_top + 8;
  const double dx = rail.length_m() / points;
  const FamilyConstants& v = rail.constants(Family::vertical);
  const FamilyConstants& l = rail.constants(Family::lateral);
  const FamilyConstants& t = rail.constants(Family::torsion);
  Eigen::VectorXd weight(5);
  weight << l.inertia_translation, v.inertia_translation, t.inertia_translation, v.inertia_rotation,
      l.inertia_rotation;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(rail.mode_count(), rail.mode_count());
  ModeShapes phi(rail.mode_count());
  for (int i = 0; i < points; ++i) {
    rail.shapes(i * dx, phi);
    G += dx * phi.value.transpose() * weight.asDiagonal() * phi.value;
  }
  const double err = (G - Eigen::MatrixXd::Identity(rail.mode_count(), rail.mode_count())).cwiseAbs().maxCoeff();
  BOOST_TEST(err < 1e-10);
}

BOOST_AUTO_TEST_CASE(slopes_are_derivatives) {
  const CyclicRail rail(uic60(), 12.0, 3000.0, 0.01);
  ModeShapes a(rail.mode_count()), b(rail.mode_count()), c(rail.mode_count());
  const double x = 1.234, h = 1e-6;
  rail.shapes(x, a);
  rail.shapes(x + h, b);
  rail.shapes(x - h, c);
  const Eigen::MatrixXd fd = (b.value - c.value) / (2 * h);
  BOOST_TEST((fd - a.slope).cwiseAbs().maxCoeff() < 1e-5 * a.slope.cwiseAbs().maxCoeff());
}

BOOST_AUTO_TEST_CASE(cut_off_below_first_mode_is_an_error) {
  BOOST_CHECK_EXCEPTION(CyclicRail(uic60(), 42.0, 0.1, 0.01), std::invalid_argument,
                        [](const std::invalid_argument& e) {
                          return std::string(e.what()).find("track.max_frequency_Hz") != std::string::npos;
                        });
}

BOOST_AUTO_TEST_CASE(curve_gives_each_rail_its_bay) {
  Curve c;
  c.radius_m = 1000.0;
  const Track t(small_options(), c, uic60());
  BOOST_TEST(t.bay_length_m(Side::outer) == 0.6 * (1000.0 + 0.753) / 1000.0,
             boost::test_tools::tolerance(1e-14));
  BOOST_TEST(t.bay_length_m(Side::inner) == 0.6 * (1000.0 - 0.753) / 1000.0,
             boost::test_tools::tolerance(1e-14));
  BOOST_TEST(t.rail(Side::outer).length_m() == 8 * t.bay_length_m(Side::outer),
             boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(interface)

BOOST_AUTO_TEST_CASE(generalised_force_is_the_work_conjugate_of_the_point_displacement) {
  const Track t(small_options(), Curve{}, uic60());
  const CyclicRail& rail = t.rail(Side::outer);
  Eigen::VectorXd q = Eigen::VectorXd::Random(rail.mode_count());
  const Eigen::Vector2d e{-0.03, 0.08};
  const Eigen::Vector3d F{1e3, -2e3, 5e4};
  const RailPoint p = t.point(Side::outer, 1.1, e, q, q, 0.0);
  const Eigen::VectorXd Q = t.generalised_force(Side::outer, 1.1, e, F);
  BOOST_TEST(Q.dot(q) == F.dot(p.displacement_m), boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(material_velocity_adds_the_convective_term) {
  const Track t(small_options(), Curve{}, uic60());
  const CyclicRail& rail = t.rail(Side::inner);
  const Eigen::VectorXd q = Eigen::VectorXd::Random(rail.mode_count()) * 1e-6;
  const Eigen::VectorXd qdot = Eigen::VectorXd::Zero(rail.mode_count());
  const Eigen::Vector2d e{0.0, 0.09};
  const double V = 40.0, x = 2.0, h = 1e-6;
  const RailPoint p = t.point(Side::inner, x, e, q, qdot, V);
  const Eigen::Vector3d fd = V * (t.point(Side::inner, x + h, e, q, qdot, 0).displacement_m -
                                  t.point(Side::inner, x - h, e, q, qdot, 0).displacement_m) / (2 * h);
  BOOST_TEST((p.material_velocity_m_s - fd).norm() < 1e-6 * fd.norm());
}

BOOST_AUTO_TEST_CASE(offset_matrix_is_a_small_rotation) {
  const auto E = offset_matrix({0.02, 0.09});
  AxisVector a;
  a << 0, 0, 1e-3, 0, 0;  // roll psi_x only
  const Eigen::Vector3d u = E * a;
  BOOST_TEST(u(1) == -0.09e-3, boost::test_tools::tolerance(1e-12));  // head moves to -Y
  BOOST_TEST(u(2) == 0.02e-3, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(receptance)

BOOST_AUTO_TEST_CASE(bloch_solution_equals_dense_solution) {
  Curve c;
  c.radius_m = 150.0;  // rails of clearly different lengths
  TrackOptions o = small_options(8, 3000.0);
  o.residual_flexibility = false;
  const Track t(o, c, uic60());
  const double zh = uic60().head_top_offset_m(), zg = uic60().gauge_point_offset_m();
  std::vector<AxisLoad> loads{AxisLoad::force(Side::outer, 0.21, {0.0, zh}, {0, 0.3, 1}),
                              AxisLoad::force(Side::inner, 0.5, {0.01, zg}, {0, 1, 0})};
  std::vector<AxisProbe> probes{AxisProbe::displacement(Side::outer, 0.21, {0.0, zh}, {0, 0, 1}),
                                AxisProbe::displacement(Side::inner, 1.7, {0.0, zg}, {0, 1, 0.2})};
  const CoupledReceptance rec(t, loads, probes);
  for (double f : {3.0, 80.0, 450.0, 1200.0}) {
    const auto got = rec.solve(f);
    for (std::size_t p = 0; p < probes.size(); ++p) {
      const cd ref = dense_receptance(t, loads, probes[p], f);
      BOOST_TEST(std::abs(got[p] - ref) < 1e-9 * std::abs(ref));
    }
  }
}

BOOST_AUTO_TEST_CASE(static_solution_matches_time_integration_to_rest) {
  // Time domain (TrackDynamics) and frequency domain (CoupledReceptance at 0 Hz) are one model.
  TrackOptions o = small_options(6, 1500.0);
  o.residual_flexibility = false;
  o.rail_modal_damping = 0.6;
  o.pad_damping_Ns_per_m = 4e5;
  o.ballast_damping_Ns_per_m = 4e5;
  const Track t(o, Curve{}, uic60());
  const double x0 = 0.3, zh = uic60().head_top_offset_m();
  const Eigen::Vector3d F{0.0, 0.0, -1e4};
  const CoupledReceptance rec(t, {AxisLoad::force(Side::outer, x0, {0, zh}, {0, 0, 1})},
                              {AxisProbe::displacement(Side::outer, x0, {0, zh}, {0, 0, 1})});
  const double w_static = (rec.solve(0.0)[0] * F(2)).real();
  const TrackDynamics dyn(t);
  TrackState s = dyn.rest_state();
  const std::array<Eigen::VectorXd, 2> Q{t.generalised_force(Side::outer, x0, {0, zh}, F),
                                         Eigen::VectorXd::Zero(t.rail(Side::inner).mode_count())};
  const double dt = dyn.stable_time_step_s();
  for (double time = 0.0; time < 0.6; time += dt) dyn.step(s, dt, Q);
  const double w_dyn = t.point(Side::outer, x0, {0, zh}, s.q[0], s.qdot[0], 0).displacement_m(2);
  BOOST_TEST(w_dyn == w_static, boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(residual_flexibility_converges_the_point_receptance) {
  auto alpha = [](double f_max, bool residual, double f) {
    TrackOptions o = small_options(20, f_max);
    o.residual_flexibility = residual;
    const Track t(o, Curve{}, uic60());
    ReceptanceOptions r;
    const auto s = receptance_setup(t, r, ReceptancePosition::mid_span, geometry::Direction::vertical);
    return CoupledReceptance(t, s.loads, {s.probe}).solve(f)[0];
  };
  for (double f : {0.0, 300.0, 1000.0}) {
    const cd ref = alpha(40000.0, true, f);
    BOOST_TEST(std::abs(alpha(8000.0, true, f) - ref) < 2e-3 * std::abs(ref));
    // Without the correction the truncated modal sum is further off.
    BOOST_TEST(std::abs(alpha(8000.0, false, f) - ref) > 2.0 * std::abs(alpha(8000.0, true, f) - ref));
  }
}

BOOST_AUTO_TEST_CASE(both_rails_in_phase_on_tangent_track_are_symmetric) {
  const Track t(small_options(10, 3000.0), Curve{}, uic60());
  ReceptanceOptions r;
  r.response = RailReceptanceResponse::cross_rail;
  const auto cross = receptance_setup(t, r, ReceptancePosition::mid_span, geometry::Direction::vertical);
  r.response = RailReceptanceResponse::point;
  const auto point = receptance_setup(t, r, ReceptancePosition::mid_span, geometry::Direction::vertical);
  const CoupledReceptance a(t, cross.loads, {cross.probe}), b(t, point.loads, {point.probe});
  for (double f : {10.0, 250.0, 900.0}) {
    BOOST_TEST(std::abs(a.solve(f)[0] - b.solve(f)[0]) < 1e-12 * std::abs(b.solve(f)[0]));
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(support)

BOOST_AUTO_TEST_CASE(condensed_static_stiffness_is_pads_in_series_with_ballast) {
  TrackOptions o;
  const SupportStation st(o, uic60());
  const Matrix6c Z = st.condensed_dynamic_stiffness(0.0);
  // Both rails pushed down together: each sees pad in series with its ballast seat.
  Eigen::Matrix<cd, 6, 1> u = Eigen::Matrix<cd, 6, 1>::Zero();
  u(1) = u(4) = 1.0;
  const cd f = (Z * u)(1);
  const double series = 1.0 / (1.0 / o.pad_stiffness_N_per_m + 1.0 / o.ballast_stiffness_N_per_m);
  BOOST_TEST(f.real() == series, boost::test_tools::tolerance(1e-12));
  BOOST_TEST((Z - Z.transpose()).cwiseAbs().maxCoeff() < 1e-6);
}

// [track] table1_values = "per_sleeper": Table 1's pad and track-bed values are the whole
// sleeper's, so each rail seat's vertical pad and each bed element take half of them; the sleeper's
// inertia and the lateral and roll supports are unchanged.
BOOST_AUTO_TEST_CASE(per_sleeper_halves_each_rail_seats_vertical_pad_and_bed) {
  TrackOptions seat, sleeper;
  sleeper.table1_values = Table1Values::per_sleeper;
  const SupportStation a(seat, uic60()), b(sleeper, uic60());
  const Matrix9d dK = b.stiffness() - a.stiffness(), dC = b.damping() - a.damping();
  // Vertical rail seat (w_z of the outer rail, dof 1): its pad, halved.
  BOOST_TEST(b.stiffness()(1, 1) == 0.5 * seat.pad_stiffness_N_per_m);
  BOOST_TEST(b.damping()(1, 1) == 0.5 * seat.pad_damping_Ns_per_m);
  // Sleeper vertical (dof 7): both pads and both bed elements, halved: the bed alone now gives
  // the Table 1 value.
  BOOST_TEST(b.stiffness()(7, 7) == seat.pad_stiffness_N_per_m + seat.ballast_stiffness_N_per_m);
  BOOST_TEST(a.stiffness()(7, 7) == 2.0 * (seat.pad_stiffness_N_per_m + seat.ballast_stiffness_N_per_m));
  // Lateral (rail w_y dof 0, sleeper y dof 6) and roll (rail psi_x dof 2): unchanged.
  for (int k : {0, 2, 6}) {
    BOOST_TEST(dK.row(k).cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST(dC.row(k).cwiseAbs().maxCoeff() == 0.0);
  }
  // Both rails pushed down together at 0 Hz: pad in series with bed per seat, both halved.
  Eigen::Matrix<cd, 6, 1> u = Eigen::Matrix<cd, 6, 1>::Zero();
  u(1) = u(4) = 1.0;
  const double series = 1.0 / (1.0 / seat.pad_stiffness_N_per_m + 1.0 / seat.ballast_stiffness_N_per_m);
  BOOST_TEST((b.condensed_dynamic_stiffness(0.0) * u)(1).real() == 0.5 * series, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(sleeper.summary().find("(per sleeper)") != std::string::npos, sleeper.summary());
}

BOOST_AUTO_TEST_CASE(table1_values_deck_key) {
  auto read = [](const std::string& text) { return deck::read_track(deck::Deck::parse(text, "t.toml").root()); };
  BOOST_TEST((read("").table1_values == Table1Values::per_rail_seat));
  BOOST_TEST((read("[track]\ntable1_values = \"per_sleeper\"\n").table1_values == Table1Values::per_sleeper));
  // The values stay as the deck gives them (a fitted deck writes them back in the same reading).
  BOOST_TEST(read("[track]\ntable1_values = \"per_sleeper\"\npad_stiffness_N_per_m = 2e9\n").pad_stiffness_N_per_m == 2e9);
  const std::string m = test::error_of([&] { read("[track]\ntable1_values = \"per_pad\"\n"); });
  BOOST_TEST(m.find("'track.table1_values'") != std::string::npos, m);
  BOOST_TEST(m.find("t.toml:2:") != std::string::npos, m);
}

BOOST_AUTO_TEST_SUITE_END()

// The independent reference of the pinned-pinned case: the infinite Timoshenko beam on periodic
// point supports (verification/track_closed_forms.hpp), checked against its known limits.
BOOST_AUTO_TEST_SUITE(periodic_reference)

namespace cf = railvv::verification::track_cf;

cf::Beam uic60_vertical() {
  const RailSection& s = uic60();
  return {s.youngs_modulus_Pa * s.second_moment_vertical_m4,
          s.shear_coefficient_vertical * s.shear_modulus_Pa() * s.area_m2, s.mass_per_m(),
          s.density_kg_per_m3 * s.second_moment_vertical_m4};
}

// Table 1's support per rail with both rails in phase, `factor` times as many per metre.
cf::Foundation table1_support(double factor = 1.0) {
  const TrackOptions o;
  return {o.pad_stiffness_N_per_m / factor, o.pad_damping_Ns_per_m / factor, 0.5 * o.sleeper_mass_kg / factor,
          o.ballast_stiffness_N_per_m / factor, o.ballast_damping_Ns_per_m / factor};
}

constexpr double kEta = 0.02;

BOOST_AUTO_TEST_CASE(model_support_per_rail_in_phase_is_pad_on_half_sleeper_on_ballast) {
  // The convention the reference assumes: with both rails pushed down together, each rail sees its
  // pad in series with half the sleeper mass on its ballast seat.
  const TrackOptions o;
  const SupportStation st(o, uic60());
  for (double f : {0.0, 100.0, 1100.0}) {
    const double w = 2.0 * std::numbers::pi * f;
    Eigen::Matrix<cd, 6, 1> u = Eigen::Matrix<cd, 6, 1>::Zero();
    u(1) = u(4) = 1.0;
    const cd model = (st.condensed_dynamic_stiffness(w) * u)(1);
    const cd ref = table1_support().stiffness(w);
    BOOST_TEST(std::abs(model - ref) < 1e-9 * std::abs(ref));
  }
}

BOOST_AUTO_TEST_CASE(per_sleeper_softens_the_track_as_the_periodic_beam_on_halved_supports) {
  // Quasi-static (1 Hz) mid-span receptance, both rails loaded in phase. per_sleeper is the
  // per_rail_seat track with its four vertical values halved, exactly; and the deflection grows as
  // that of the infinite Timoshenko beam on periodic supports of half the stiffness (the reference
  // above). Not the Winkler beam's 2^(3/4) = 1.68: at mid-span the rail's own bending between the
  // supports (and its shear), which does not scale with them, is about a sixth of the deflection
  // (1.68 x 5/6 + 1/6 ~ 1.56).
  const double w = 2.0 * std::numbers::pi * 1.0;
  auto alpha = [&](const TrackOptions& o) {
    const Track t(o, Curve{}, uic60());
    const auto s = receptance_setup(t, ReceptanceOptions{}, ReceptancePosition::mid_span, geometry::Direction::vertical);
    return std::abs(CoupledReceptance(t, s.loads, {s.probe}).solve(1.0)[0]);
  };
  TrackOptions seat = small_options(20, 3000.0), sleeper = seat, halved = seat;
  sleeper.table1_values = Table1Values::per_sleeper;
  halved.pad_stiffness_N_per_m *= 0.5;
  halved.ballast_stiffness_N_per_m *= 0.5;
  halved.pad_damping_Ns_per_m *= 0.5;
  halved.ballast_damping_Ns_per_m *= 0.5;
  const double a_seat = alpha(seat), a_sleeper = alpha(sleeper);
  BOOST_TEST(a_sleeper == alpha(halved), boost::test_tools::tolerance(1e-12));
  cf::Foundation half = table1_support();
  half.pad_stiffness *= 0.5;
  half.pad_damping *= 0.5;
  half.ballast_stiffness *= 0.5;
  half.ballast_damping *= 0.5;
  const cf::Beam b = uic60_vertical();
  const double cf_seat = std::abs(cf::periodic_support_receptance(b, kEta, 0.6, table1_support().stiffness(w), w, 0.3, 0.3));
  const double cf_sleeper = std::abs(cf::periodic_support_receptance(b, kEta, 0.6, half.stiffness(w), w, 0.3, 0.3));
  BOOST_TEST_MESSAGE("1 Hz mid-span receptance per rail seat " << a_seat << " m/N, per sleeper " << a_sleeper << " m/N: ratio "
                                                              << a_sleeper / a_seat << " against the periodic beam's " << cf_sleeper / cf_seat);
  // The 20-bay ring with modes to 3 kHz and their residual flexibility against the infinite
  // beam: each within ~0.2 % (residual_flexibility_converges_the_point_receptance), their ratio
  // closer still; 1 %.
  BOOST_TEST(a_sleeper / a_seat == cf_sleeper / cf_seat, boost::test_tools::tolerance(0.01));
  BOOST_TEST(a_sleeper / a_seat > 1.4);  // far from unchanged: the supports carry most of the deflection
}

BOOST_AUTO_TEST_CASE(rigid_supports_give_the_simply_supported_span) {
  const cf::Beam b = uic60_vertical();
  const double d = 0.6, f_pp = cf::simply_supported_first_Hz(b, d);
  auto alpha = [&](double f, double x) {
    return cf::periodic_support_receptance(b, kEta, d, 1e13, 2.0 * std::numbers::pi * f, x, x);
  };
  const double f_peak = cf::argmax([&](double f) { return std::abs(alpha(f, 0.5 * d)); }, 0.8 * f_pp, 1.2 * f_pp, 120);
  BOOST_TEST(f_peak == f_pp, boost::test_tools::tolerance(1e-3));
  // The support points move only by the support's compliance.
  BOOST_TEST(std::abs(alpha(f_pp, 0.0)) < 2e-13);
}

BOOST_AUTO_TEST_CASE(closely_spaced_supports_give_the_continuous_foundation) {
  // Supports 8 times closer, each with 1/8 of Table 1's values: the continuous pad-sleeper-ballast
  // foundation (same values per metre), wherever the load is.
  const cf::Beam b = uic60_vertical();
  // The discreteness error falls as d^2: 1 % at 8 times, 0.27 % at 16 times Table 1's density.
  const double d = 0.6 / 16;
  const cf::Foundation support = table1_support(16.0), per_metre = table1_support(0.6);
  for (double f = 50.0; f <= 1500.0; f *= 1.25) {
    const double w = 2.0 * std::numbers::pi * f;
    const cd ref = cf::timoshenko_waves(b, per_metre.stiffness(w), w, kEta)(0.0);
    for (double x : {0.0, 0.5 * d}) {
      const cd got = cf::periodic_support_receptance(b, kEta, d, support.stiffness(w), w, x, x);
      BOOST_TEST(std::abs(got - ref) < 0.005 * std::abs(ref), "f = " << f << " Hz, x = " << x);
    }
  }
}

BOOST_AUTO_TEST_CASE(soft_supports_give_the_free_beam) {
  const cf::Beam b = uic60_vertical();
  const double w = 2.0 * std::numbers::pi * 700.0;
  const cd free = cf::timoshenko_waves(b, 0.0, w, kEta)(0.2);
  const cd got = cf::periodic_support_receptance(b, kEta, 0.6, 1e2, w, 0.1, 0.3);
  BOOST_TEST(std::abs(got - free) < 1e-6 * std::abs(free));
}

BOOST_AUTO_TEST_CASE(reciprocal_and_periodic) {
  const cf::Beam b = uic60_vertical();
  const double d = 0.6, w = 2.0 * std::numbers::pi * 900.0;
  const cd ks = table1_support().stiffness(w);
  const cd ab = cf::periodic_support_receptance(b, kEta, d, ks, w, 0.13, 1.57);
  const cd ba = cf::periodic_support_receptance(b, kEta, d, ks, w, 1.57, 0.13);
  const cd shifted = cf::periodic_support_receptance(b, kEta, d, ks, w, 0.13 - 3 * d, 1.57 - 3 * d);
  BOOST_TEST(std::abs(ab - ba) < 1e-8 * std::abs(ab));
  BOOST_TEST(std::abs(ab - shifted) < 1e-8 * std::abs(ab));
}

BOOST_AUTO_TEST_CASE(ring_of_supports_equals_the_modal_ring_model) {
  // The same sum with the ring's own Bloch wavenumbers is the ring track of the model, up to the
  // model's modal truncation (8 kHz + residual flexibility). Rail damping almost zero, so that its
  // form (modal viscous in the model, hysteretic here) does not matter; near the over-sleeper
  // anti-resonance (1170 Hz) the receptance is small and the truncation shows most (0.9 %).
  TrackOptions o = small_options(20, 8000.0);
  o.rail_modal_damping = 1e-5;
  const Track t(o, Curve{}, uic60());
  const cf::Beam b = uic60_vertical();
  for (auto position : {ReceptancePosition::over_sleeper, ReceptancePosition::mid_span}) {
    ReceptanceOptions r;
    const auto s = receptance_setup(t, r, position, geometry::Direction::vertical);
    const CoupledReceptance model(t, s.loads, {s.probe});
    for (double f : {100.0, 500.0, 1170.0, 1500.0}) {
      const double w = 2.0 * std::numbers::pi * f;
      const cd ref = cf::periodic_support_receptance_ring(b, 2.0 * o.rail_modal_damping, o.sleeper_spacing_m,
                                                          table1_support().stiffness(w), w, s.probe.x_m,
                                                          s.probe.x_m, o.sleepers);
      BOOST_TEST(std::abs(model.solve(f)[0] - ref) < 0.01 * std::abs(ref),
                 "f = " << f << " Hz: model " << model.solve(f)[0] << ", reference " << ref);
    }
  }
}

BOOST_AUTO_TEST_CASE(needs_a_loss_factor) {
  BOOST_CHECK_THROW(cf::periodic_support_receptance(uic60_vertical(), 0.0, 0.6, 1e9, 6000.0, 0.0, 0.0),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(bad_input)

BOOST_AUTO_TEST_CASE(options_name_the_key) {
  auto fails_with = [](TrackOptions o, const std::string& key) {
    try {
      o.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find(key) != std::string::npos;
    }
    return false;
  };
  TrackOptions o;
  o.pad_stiffness_N_per_m = 0.0;
  BOOST_TEST(fails_with(o, "track.pad_stiffness_N_per_m"));
  o = {};
  o.ballast_stiffness_N_per_m = -1.0;
  BOOST_TEST(fails_with(o, "track.ballast_stiffness_N_per_m"));
  o = {};
  o.sleeper_mass_kg = 0.0;
  BOOST_TEST(fails_with(o, "track.sleeper_mass_kg"));
  o = {};
  o.sleeper_spacing_m = -0.6;
  BOOST_TEST(fails_with(o, "track.sleeper_spacing_m"));
  o = {};
  o.sleepers = 1;
  BOOST_TEST(fails_with(o, "track.sleepers"));
  o = {};
  o.lateral.pad_stiffness_N_per_m = 0.0;
  BOOST_TEST(fails_with(o, "track.lateral.pad_stiffness_N_per_m"));
}

BOOST_AUTO_TEST_CASE(cut_off_below_first_mode_names_the_key) {
  TrackOptions o;
  o.rail_file = test::builtin_rail_file();
  o.max_frequency_Hz = 0.2;
  BOOST_CHECK_EXCEPTION(Track::build(o, Curve{}), std::invalid_argument,
                        [](const std::invalid_argument& e) {
                          return std::string(e.what()).find("track.max_frequency_Hz") != std::string::npos;
                        });
}

BOOST_AUTO_TEST_CASE(bad_rail_section_file_names_the_row) {
  const auto file = test::scratch_dir(kModule) / "bad_rail.csv";
  {
    std::ofstream out(file);
    out << "key,value,unit,source\narea_m2,-1,m2,x\n";
  }
  BOOST_CHECK_EXCEPTION(RailSection::load(file), std::runtime_error, [](const std::runtime_error& e) {
    return std::string(e.what()).find("area_m2") != std::string::npos;
  });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(deck_reading)

BOOST_AUTO_TEST_CASE(defaults_are_table_1) {
  const auto d = deck::Deck::parse("", "empty.toml");
  const TrackOptions o = deck::read_track(d.root());
  BOOST_TEST(o.sleeper_spacing_m == 0.6);
  BOOST_TEST(o.sleepers == 70);
  BOOST_TEST(o.sleeper_mass_kg == 324.0);
  BOOST_TEST(o.pad_stiffness_N_per_m == 1e9);
  BOOST_TEST(o.ballast_damping_Ns_per_m == 150e3);
  BOOST_TEST(o.max_frequency_Hz == 8000.0);
  const Curve c = deck::read_curve(d.root());
  BOOST_TEST(c.tangent());
}

BOOST_AUTO_TEST_CASE(sections_are_read) {
  const auto d = deck::Deck::parse(R"([track]
sleepers = 40
[track.lateral]
pad_stiffness_N_per_m = 2e8
[curve]
radius_m = 1000.0
cant_m = 0.15
[receptance]
position = "both"
direction = "lateral"
loading = "one_rail"
points = 10
)", "deck.toml");
  const TrackOptions o = deck::read_track(d.root());
  BOOST_TEST(o.sleepers == 40);
  BOOST_TEST(o.lateral.pad_stiffness_N_per_m == 2e8);
  const Curve c = deck::read_curve(d.root());
  BOOST_TEST(*c.radius_m == 1000.0);
  BOOST_TEST(c.cant_m == 0.15);
  const ReceptanceOptions r = deck::read_receptance(d.root());
  BOOST_TEST((r.position == ReceptancePosition::both));
  BOOST_TEST((r.loading == ReceptanceLoading::one_rail));
  BOOST_TEST(r.points == 10);
}

BOOST_AUTO_TEST_CASE(errors_name_file_line_and_key) {
  auto message = [](const std::string& text, auto reader) {
    try {
      const auto d = deck::Deck::parse(text, "bad.toml");
      reader(d.root());
    } catch (const deck::DeckError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const auto track = [](deck::DeckTable t) { deck::read_track(t); };
  BOOST_TEST(message("[track]\npad_stiffness_N_per_m = 0.0\n", track).find("pad_stiffness_N_per_m") != std::string::npos);
  BOOST_TEST(message("[track]\nsleepers = 1\n", track).find("sleepers") != std::string::npos);
  BOOST_TEST(message("[track]\nsleeper_mass_kg = -3\n", track).find("sleeper_mass_kg") != std::string::npos);
  BOOST_TEST(message("[track]\nsleeper_spacing_m = 0\n", track).find("sleeper_spacing_m") != std::string::npos);
  BOOST_TEST(message("[track.lateral]\nballast_stiffness_N_per_m = 0\n", track).find("ballast_stiffness_N_per_m") != std::string::npos);
  const std::string unknown = message("[track]\npad_stifness = 1e9\n", track);
  BOOST_TEST(unknown.find("bad.toml:2") != std::string::npos);
  BOOST_TEST(unknown.find("pad_stifness") != std::string::npos);
  const auto rec = [](deck::DeckTable t) { deck::read_receptance(t); };
  BOOST_TEST(message("[receptance]\nf_min_Hz = 100\nf_max_Hz = 50\n", rec).find("f_max_Hz") != std::string::npos);
  BOOST_TEST(message("[receptance]\nposition = \"middle\"\n", rec).find("position") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
