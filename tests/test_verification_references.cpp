#define BOOST_TEST_MODULE verification_references
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "verification/flat_impact_reference.hpp"
#include "verification/sleeper_passing_force.hpp"

using namespace railvv::verification;
using cd = std::complex<double>;

namespace {

// A track-like receptance (mass on a spring with damping) and a rigid wheel of 700 kg.
cd track_receptance(double w) { return 1.0 / cd(2.5e8 - 150.0 * w * w, 4e4 * w); }
cd wheel(double w) { return cd(-700.0 * w * w, 0.0); }

SleeperPassingInputs inputs() {
  SleeperPassingInputs in;
  in.contact_stiffness_N_per_m = 1.5e9;
  in.wheel_dynamic_stiffness = wheel;
  in.harmonics = 8;
  in.bay_samples = 64;
  return in;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(sleeper_passing_estimate)

BOOST_AUTO_TEST_CASE(uniform_receptance_gives_no_sleeper_passing) {
  SleeperPassingInputs in = inputs();
  in.rail_receptance = [](double, double w) { return track_receptance(w); };
  const SleeperPassingEstimate e = estimate_sleeper_passing(in);
  for (int k = 1; k <= in.harmonics; ++k) BOOST_TEST(e.amplitude_N(k) < 1e-9 * in.static_load_N);
  BOOST_TEST(std::abs(e.force_N_at(0.3) - in.static_load_N) < 1e-6);
}

BOOST_AUTO_TEST_CASE(small_modulation_matches_first_order) {
  // alpha = alpha0(w) (1 + eps cos(2 pi x / d)): to first order in eps only F_1 responds,
  // F_1 = -(eps / 2) alpha0(0) P / (1 / k_H + 1 / D_w(w0) + alpha0(w0)); the neglected couplings are O(eps^2).
  SleeperPassingInputs in = inputs();
  const double eps = 1e-4, d = in.bay_m;
  in.rail_receptance = [&](double x, double w) { return track_receptance(w) * (1.0 + eps * std::cos(2.0 * std::numbers::pi * x / d)); };
  const SleeperPassingEstimate e = estimate_sleeper_passing(in);
  const double w0 = 2.0 * std::numbers::pi * in.speed_m_s / d;
  const cd F1 = -0.5 * eps * track_receptance(0.0) * in.static_load_N /
                (1.0 / in.contact_stiffness_N_per_m + 1.0 / wheel(w0) + track_receptance(w0));
  BOOST_TEST(std::abs(e.force_N[1] - F1) < 1e-3 * std::abs(F1));
  BOOST_TEST(e.amplitude_N(2) < 1e-3 * e.amplitude_N(1));
  BOOST_TEST(std::abs(e.peak_to_peak_N() - 2.0 * e.amplitude_N(1)) < 2e-3 * e.amplitude_N(1));
}

BOOST_AUTO_TEST_CASE(bad_inputs_throw) {
  SleeperPassingInputs in = inputs();
  in.rail_receptance = [](double, double w) { return track_receptance(w); };
  in.bay_samples = 4 * in.harmonics;
  BOOST_CHECK_THROW(estimate_sleeper_passing(in), std::invalid_argument);
  in = inputs();
  in.rail_receptance = [](double, double w) { return track_receptance(w); };
  in.contact_stiffness_N_per_m = 0.0;
  BOOST_CHECK_THROW(estimate_sleeper_passing(in), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(flat_impact_reference)

FlatImpactInputs flat_inputs() {
  FlatImpactInputs in;
  in.mass_kg = 687.5;
  in.static_load_N = 60e3;
  in.points = {{1.4e11, 0.0, 0.0}};
  in.speed_m_s = 150.0 / 3.6;
  in.flat_angle_rad = 0.5;
  in.flat_length_m = 0.05;
  in.flat_depth_m = 0.34e-3;
  in.duration_s = 7e-3;
  return in;
}

BOOST_AUTO_TEST_CASE(no_flat_stays_in_static_equilibrium) {
  FlatImpactInputs in = flat_inputs();
  in.flat_depth_m = 0.0;
  const FlatImpactResult r = simulate_flat_impact(in);
  BOOST_TEST(r.loss_s < 0.0);
  for (double F : r.force_N) BOOST_TEST(std::abs(F - in.static_load_N) < 1e-6 * in.static_load_N);
}

BOOST_AUTO_TEST_CASE(immovable_wheel_loses_contact_where_the_flat_reaches_the_static_approach) {
  // A wheel too heavy to move keeps y = y0 = (P / C)^(2/3): the contact goes where z(c) = -y0,
  // c = -(l / 2 pi) acos(2 y0 / d - 1).
  FlatImpactInputs in = flat_inputs();
  in.mass_kg = 1e12;
  const double y0 = std::pow(in.static_load_N / in.points[0].hertz_C, 2.0 / 3.0);
  const double c = -in.flat_length_m / (2.0 * std::numbers::pi) * std::acos(2.0 * y0 / in.flat_depth_m - 1.0);
  const double t = (in.wheel_radius_m * in.flat_angle_rad + c) / in.speed_m_s;
  const FlatImpactResult r = simulate_flat_impact(in);
  BOOST_TEST(std::abs(r.loss_s - t) <= 1.01 * in.step_s);
}

BOOST_AUTO_TEST_CASE(two_points_share_the_static_load) {
  // Two equal points, the second 10 um off: the static approach y0 solves C y0^1.5 + C (y0 - g)^1.5 = P.
  FlatImpactInputs in = flat_inputs();
  in.flat_depth_m = 0.0;
  in.points = {{1e11, 0.0, 0.0}, {1e11, 10e-6, 0.0}};
  const FlatImpactResult r = simulate_flat_impact(in);
  BOOST_TEST(std::abs(r.force_N.front() - in.static_load_N) < 1e-6 * in.static_load_N);
}

BOOST_AUTO_TEST_CASE(bad_inputs_throw) {
  FlatImpactInputs in = flat_inputs();
  in.points.clear();
  BOOST_CHECK_THROW(simulate_flat_impact(in), std::invalid_argument);
  in = flat_inputs();
  in.mass_kg = 0.0;
  BOOST_CHECK_THROW(simulate_flat_impact(in), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
