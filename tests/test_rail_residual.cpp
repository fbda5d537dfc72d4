// The rails' residual flexibility: the kernel of the modes above the cut-off
// (CyclicRail::residual_compliance, docs/modelling.md#the-rails-residual-flexibility).
#define BOOST_TEST_MODULE rail_residual
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "model/track/bloch_supports.hpp"
#include "model/track/rail_residual.hpp"
#include "model/track/track.hpp"

using namespace railvv;
using namespace railvv::track;

namespace {

const RailSection& uic60() { return test::uic60_section(); }

TrackOptions options(int sleepers, double f_max) {
  TrackOptions o;
  o.rail_file = test::builtin_rail_file();
  o.sleepers = sleepers;
  o.max_frequency_Hz = f_max;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(kernel)

BOOST_AUTO_TEST_CASE(the_closed_form_is_the_sum_of_every_wavenumber) {
  // The static flexibility summed term by term to n = 2e6 (its tail, below 1 / (kGA k^2) summed past
  // it, is 2e-7 of the total) against the Bernoulli-polynomial closed form.
  const CyclicRail rail(uic60(), 42.0, 8000.0, 0.01);
  for (Family f : kFamilies) {
    const FamilyConstants& c = rail.constants(f);
    for (double dx : {0.0, 0.013, 0.3, 7.7}) {
      double sum = 0.0;
      for (int n = 2000000; n >= 1; --n) {
        const double k = 2.0 * std::numbers::pi * n / rail.length_m();
        const double flex = f == Family::torsion ? 1.0 / (c.stiffness_bending * k * k)
                                                 : 1.0 / (c.stiffness_shear * k * k) + 1.0 / (c.stiffness_bending * k * k * k * k);
        sum += 2.0 / rail.length_m() * flex * std::cos(k * dx);
      }
      BOOST_TEST(rail.static_flexibility(f, dx) == sum, boost::test_tools::tolerance(1e-6));
    }
  }
}

BOOST_AUTO_TEST_CASE(a_higher_cut_off_carries_the_difference_in_its_modes) {
  // g at 8 kHz = the static part of the modes between 8 and 30 kHz + g at 30 kHz.
  const CyclicRail low(uic60(), 42.0, 8000.0, 0.01), high(uic60(), 42.0, 30000.0, 0.01);
  for (Family f : kFamilies) {
    for (double dx : {0.0, 0.02, 0.6}) {
      double between = 0.0;
      for (const RailMode& m : high.modes()) {
        if (m.family != f || m.n == 0 || m.parity != Parity::cosine) continue;
        if (m.omega_rad_s < low.max_frequency_rad_s()) continue;
        between += m.displacement_amplitude * m.displacement_amplitude / (m.omega_rad_s * m.omega_rad_s) *
                   std::cos(m.wavenumber_per_m * dx);
      }
      const double g = low.residual_compliance(f, dx);
      // Rounding: g is the closed form (up to 5e-5 m/N at dx = 0, lateral) less the kept modes'
      // sum, cancelling to 5e-11: eps 2e-16 of the former over ~20 large terms is ~2e-19, 4e-9 of g.
      BOOST_TEST(std::abs(g - (between + high.residual_compliance(f, dx))) < 1e-8 * std::abs(low.residual_compliance(f, 0.0)));
    }
  }
  // And it converges: the point compliance at 30 kHz is below a third of that at 8 kHz.
  BOOST_TEST(high.residual_compliance(Family::vertical, 0.0) < low.residual_compliance(Family::vertical, 0.0) / 3.0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(harmonics)

BOOST_AUTO_TEST_CASE(the_harmonic_sums_equal_the_sums_over_the_stations) {
  // Random station forces and a contact load on a 12-bay curved track: at_contact and
  // add_at_stations against the direct sums over the stations of the tabulated kernel.
  Curve curve;
  curve.radius_m = 800.0;
  const Track track(options(12, 4000.0), curve, uic60());
  const BlochSupports supports(track);
  const RailResidual residual(track, supports);
  std::mt19937 rng(7);
  std::normal_distribution<double> force(0.0, 1e4);
  const int N = track.sleepers();
  for (Side side : kSides) {
    Eigen::MatrixXd F(3, N);
    for (int i = 0; i < F.size(); ++i) F.data()[i] = force(rng);
    RailLoads loads = residual.no_loads();
    residual.to_harmonics(F, loads.station);
    loads.contact_x_m = 2.345;
    loads.contact << force(rng), force(rng), 0.01 * force(rng);
    const double d = track.bay_length_m(side);
    // At the contact, whose load acts where it is.
    const double x = 2.5;
    const Eigen::Vector3d u = residual.at_contact(side, x, loads);
    for (int a = 0; a < 3; ++a) {
      double direct = residual.compliance(side, kFamilies[a], 0.0) * loads.contact(a);
      for (int m = 0; m < N; ++m) direct += residual.compliance(side, kFamilies[a], x - m * d) * F(a, m);
      BOOST_TEST(u(a) == direct, boost::test_tools::tolerance(1e-6));
    }
    // At the stations.
    // The supports' part through the harmonic compliance (diagonal per harmonic), the contact's
    // through its weights.
    Eigen::MatrixXd rows = residual.harmonic_compliance().middleRows(3 * geometry::index(side), 3).cwiseProduct(loads.station);
    Eigen::MatrixXd at_stations(3, N);
    residual.add_contact_at_stations(side, loads, rows);
    residual.to_stations(rows, at_stations);
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < N; ++i) {
        double direct = residual.compliance(side, kFamilies[a], i * d - loads.contact_x_m) * loads.contact(a);
        for (int m = 0; m < N; ++m) direct += residual.compliance(side, kFamilies[a], (i - m) * d) * F(a, m);
        BOOST_TEST(at_stations(a, i) == direct, boost::test_tools::tolerance(1e-6));
      }
  }
}

BOOST_AUTO_TEST_CASE(the_table_is_the_kernel) {
  const Track track(options(70, 8000.0), Curve{}, uic60());
  const RailResidual residual(track, BlochSupports(track));
  for (Family f : kFamilies)
    for (double dx : {0.0, 0.0004, 0.05, 0.61, 20.9})
      BOOST_TEST(residual.compliance(Side::outer, f, dx) == track.rail(Side::outer).residual_compliance(f, dx),
                 boost::test_tools::tolerance(2e-3));
}

BOOST_AUTO_TEST_SUITE_END()
