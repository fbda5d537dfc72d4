#define BOOST_TEST_MODULE fast_path
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "model/deck/scenario_deck.hpp"
#include "model/simulation/block_sparse_matrix.hpp"
#include "model/simulation/central_difference.hpp"
#include "model/simulation/exact_oscillators.hpp"
#include "model/simulation/fast_integrator.hpp"
#include "model/simulation/fast_rail.hpp"
#include "model/simulation/implicit_contact.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"
#include "model/simulation/wheel_compliance.hpp"
#include "model/track/bloch_supports.hpp"
#include "model/track/rail_residual.hpp"
#include "model/track/rail_point_sampler.hpp"

using namespace railvv;
namespace fs = std::filesystem;
namespace tt = boost::test_tools;

namespace {

using test::error_of;

fs::path cache_dir() { return test::cache_dir("fast-path"); }

// A curved track (different bay lengths on the two rails, shared sleeper index).
track::Track curved_track(int sleepers, double max_frequency_Hz) {
  track::TrackOptions o;
  o.rail_file = test::builtin_rail_file();
  o.sleepers = sleepers;
  o.max_frequency_Hz = max_frequency_Hz;
  track::Curve c;
  c.radius_m = 1000.0;
  return track::Track::build(o, c);
}

track::TrackState random_state(const track::Track& t, unsigned seed) {
  std::mt19937 g(seed);
  std::normal_distribution<double> n(0.0, 1e-4);
  track::TrackState s;
  for (track::Side side : track::kSides) {
    const int m = t.rail(side).mode_count();
    s.q[geometry::index(side)] = Eigen::VectorXd::NullaryExpr(m, [&] { return n(g); });
    s.qdot[geometry::index(side)] = Eigen::VectorXd::NullaryExpr(m, [&] { return 1e2 * n(g); });
  }
  s.sleeper = Eigen::MatrixXd::NullaryExpr(3, t.sleepers(), [&] { return n(g); });
  s.sleeper_rate = Eigen::MatrixXd::NullaryExpr(3, t.sleepers(), [&] { return 1e2 * n(g); });
  return s;
}

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// The small scenario of tests/test_simulation.cpp with a wheel flat: rigid wheelset, 20 bays,
// rail modes to 2 kHz, tangent track.
simulation::Scenario small_flat_scenario(const std::string& integrator) {
  const std::string text = R"(
[run]
speed_kmh = 100.0
duration_s = 0.03
output_step_s = 2e-5
integrator = ")" + integrator + R"("
[wheelset]
model = "rigid"
[track]
sleepers = 20
max_frequency_Hz = 2000.0
[excitation]
kind = "wheel_flat"
flat_length_m = 0.050
flat_angle_rad = 3.14159265358979
)";
  return deck::read_scenario(deck::Deck::parse(text, "small.toml"));
}

}  // namespace

// The rails' station harmonics of a state, folded mode by mode in double (each family's sums of
// A q by Bloch index through BlochSupports::fold_row, as FastRail folds them in its pass), and the
// sleepers' rows: the motion BlochSupports' forces act on, apart from FastRail's single precision.
struct StationHarmonics {
  Eigen::MatrixXd U, V;
};
StationHarmonics station_harmonics(const track::Track& t, const track::BlochSupports& bloch, const std::array<Eigen::VectorXd, 2>& q,
                                   const std::array<Eigen::VectorXd, 2>& qdot, const Eigen::MatrixXd& sleeper,
                                   const Eigen::MatrixXd& sleeper_rate) {
  const int N = t.sleepers();
  StationHarmonics h{Eigen::MatrixXd(9, N), Eigen::MatrixXd(9, N)};
  for (track::Side side : track::kSides) {
    const int j = geometry::index(side);
    const track::CyclicRail& rail = t.rail(side);
    for (track::Family f : track::kFamilies) {
      Eigen::ArrayXXd sums = Eigen::ArrayXXd::Zero(N, 4);  // A q (cos, sin), A qdot (cos, sin)
      for (int r = 0; r < rail.mode_count(); ++r) {
        const track::RailMode& m = rail.mode(r);
        if (m.family != f) continue;
        const int column = m.parity == track::Parity::cosine ? 0 : 1;
        sums(m.n % N, column) += m.displacement_amplitude * q[j](r);
        sums(m.n % N, 2 + column) += m.displacement_amplitude * qdot[j](r);
      }
      const int row = 3 * j + track::index_of(f);
      bloch.fold_row(sums.col(0).data(), sums.col(1).data(), row, h.U);
      bloch.fold_row(sums.col(2).data(), sums.col(3).data(), row, h.V);
    }
  }
  h.U.bottomRows(3) = bloch.to_harmonics(sleeper);
  h.V.bottomRows(3) = bloch.to_harmonics(sleeper_rate);
  return h;
}
StationHarmonics station_harmonics(const track::Track& t, const track::BlochSupports& bloch, const track::TrackState& s) {
  return station_harmonics(t, bloch, s.q, s.qdot, s.sleeper, s.sleeper_rate);
}

// The generalised forces on one rail's modes of a load on its axis at x and of the harmonic
// support forces F, from the closed-form shapes (the dense products BlochSupports and FastRail
// replace): sleeper i at i L / N takes the station force of rows (w_y, w_z, psi_x).
Eigen::VectorXd dense_generalised_forces(const track::Track& t, track::Side side, const track::BlochSupports& bloch, double x,
                                         const track::AxisVector& load, const Eigen::MatrixXd& F) {
  const track::CyclicRail& rail = t.rail(side);
  track::ModeShapes phi(rail.mode_count());
  rail.shapes(x, phi);
  Eigen::VectorXd Q = phi.value.transpose() * load;
  const Eigen::MatrixXd f = bloch.to_stations(F.middleRows(3 * geometry::index(side), 3));
  for (int i = 0; i < t.sleepers(); ++i) {
    rail.shapes(i * rail.length_m() / t.sleepers(), phi);
    Q += phi.value.topRows(3).transpose() * f.col(i);
  }
  return Q;
}

BOOST_AUTO_TEST_SUITE(bloch_supports)

BOOST_AUTO_TEST_CASE(support_displacements_equal_the_dense_products) {
  for (int N : {20, 70}) {
    const track::Track t = curved_track(N, N == 20 ? 2000.0 : 8000.0);
    const track::TrackDynamics dense(t);
    track::BlochSupports bloch(t);
    const track::TrackState s = random_state(t, 7);
    const StationHarmonics h = station_harmonics(t, bloch, s);
    for (track::Side side : track::kSides) {
      const int j = geometry::index(side);
      BOOST_TEST(relative_difference(bloch.to_stations(h.U.middleRows(3 * j, 3)), dense.support_displacements(side, s.q[j])) < 1e-12);
      BOOST_TEST(relative_difference(bloch.to_stations(h.V.middleRows(3 * j, 3)), dense.support_displacements(side, s.qdot[j])) < 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(support_forces_equal_the_dense_products) {
  // With the rails' residual flexibility (the track's default): the supports' forces include the
  // residual under their own forces, solved per harmonic in both.
  for (int N : {20, 70}) {
    const track::Track t = curved_track(N, N == 20 ? 2000.0 : 8000.0);
    const track::TrackDynamics dense(t);
    BOOST_REQUIRE(dense.residual() != nullptr);
    track::BlochSupports bloch(t, dense.residual()->harmonic_compliance());
    const track::TrackState s = random_state(t, 11);
    const StationHarmonics h = station_harmonics(t, bloch, s);
    Eigen::MatrixXd F, sleeper_acceleration;
    bloch.harmonic_forces(h.U, h.V, F);
    bloch.sleeper_accelerations(F, sleeper_acceleration);
    std::array<Eigen::VectorXd, 2> zero;
    for (int j = 0; j < 2; ++j) zero[j] = Eigen::VectorXd::Zero(s.q[j].size());
    const track::TrackRates r = dense.rates(s, zero);
    for (track::Side side : track::kSides) {
      const int j = geometry::index(side);
      const track::CyclicRail& rail = t.rail(side);
      // The dense rates less the free rail's own terms are the support forces.
      Eigen::VectorXd support = r.qddot[j];
      for (int m = 0; m < rail.mode_count(); ++m) {
        const double w = rail.mode(m).omega_rad_s;
        support(m) += 2.0 * rail.modal_damping() * w * s.qdot[j](m) + w * w * s.q[j](m);
      }
      BOOST_TEST(relative_difference(dense_generalised_forces(t, side, bloch, 0.0, track::AxisVector::Zero(), F), support) < 1e-10);
    }
    BOOST_TEST(relative_difference(bloch.to_stations(sleeper_acceleration), r.sleeper_acceleration) < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(implicit_support_forces_are_the_forces_at_the_end_of_the_step) {
  // The supports are linear: F_{n+1} from implicit_forces must be the support forces at the state
  // the ramp from F_n to F_{n+1} reaches, exactly (to round-off).
  // With the rails' residual flexibility, which follows the forces at once.
  const track::Track t = curved_track(20, 2000.0);
  const track::TrackDynamics dynamics(t);
  BOOST_REQUIRE(dynamics.residual() != nullptr);
  track::BlochSupports bloch(t, dynamics.residual()->harmonic_compliance());
  const double h = 4e-5;  // well beyond the explicit limit of the pads on the rails' high modes
  std::array<simulation::FastRail, 2> rails{simulation::FastRail(t.rail(track::Side::outer), track::Side::outer, bloch, h),
                                            simulation::FastRail(t.rail(track::Side::inner), track::Side::inner, bloch, h)};
  const simulation::ExactOscillators sleeper(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), h);
  bloch.set_step_response({rails[0].oscillators().position_ramp(), rails[1].oscillators().position_ramp()},
                          {rails[0].oscillators().velocity_ramp(), rails[1].oscillators().velocity_ramp()}, sleeper.position_ramp()(0),
                          sleeper.velocity_ramp()(0));
  const track::TrackState s = random_state(t, 5);
  const StationHarmonics start = station_harmonics(t, bloch, s);
  Eigen::MatrixXd F_predicted, F;
  bloch.harmonic_forces(start.U, start.V, F_predicted);
  const Eigen::MatrixXd F_old = 0.3 * F_predicted;
  bloch.implicit_forces(F_old, start.U, start.V, F);
  // The ramp of F - F_old over the step on the rails (the modes' ramp responses to its generalised
  // forces) and on the sleepers.
  std::array<Eigen::VectorXd, 2> q_end, qdot_end;
  for (track::Side side : track::kSides) {
    const int j = geometry::index(side);
    const Eigen::VectorXd Q = dense_generalised_forces(t, side, bloch, 0.0, track::AxisVector::Zero(), F - F_old);
    q_end[j] = s.q[j] + rails[j].oscillators().position_ramp().matrix().cwiseProduct(Q);
    qdot_end[j] = s.qdot[j] + rails[j].oscillators().velocity_ramp().matrix().cwiseProduct(Q);
  }
  Eigen::MatrixXd ds;
  bloch.sleeper_accelerations(F - F_old, ds);
  StationHarmonics end = station_harmonics(t, bloch, q_end, qdot_end, s.sleeper, s.sleeper_rate);
  end.U.bottomRows(3) += sleeper.position_ramp()(0) * ds;
  end.V.bottomRows(3) += sleeper.velocity_ramp()(0) * ds;
  Eigen::MatrixXd F_end;
  bloch.harmonic_forces(end.U, end.V, F_end);
  BOOST_TEST(relative_difference(F, F_end) < 1e-10);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(rail_point_sampler)

BOOST_AUTO_TEST_CASE(the_point_compliance_equals_the_closed_form_and_is_uniform_along_the_rail) {
  const track::Track t = curved_track(70, 8000.0);
  for (track::Side side : track::kSides) {
    const track::CyclicRail& rail = t.rail(side);
    const track::RailPointSampler sampler(rail);
    track::RailPointSampler::Trig at;
    // Any gain that is a function of the frequency (the exact step's are), so cos / sin pairs share it.
    Eigen::ArrayXd gain(rail.mode_count());
    for (int m = 0; m < rail.mode_count(); ++m) gain(m) = 1.0 / (1.0 + 1e-8 * std::pow(rail.mode(m).omega_rad_s, 2));
    sampler.evaluate(0.0, at);
    const Eigen::Matrix<double, 5, 5> at_zero = sampler.axis_compliance(at, gain);
    for (double x : {0.0, 0.1234, 17.5, 41.99, 250.3}) {
      track::ModeShapes phi(rail.mode_count());
      rail.shapes(x, phi);
      sampler.evaluate(x, at);
      const Eigen::Matrix<double, 5, 5> G = sampler.axis_compliance(at, gain);
      BOOST_TEST(relative_difference(G, phi.value * gain.matrix().asDiagonal() * phi.value.transpose()) < 1e-11);
      // FastIntegrator computes it once.
      BOOST_TEST(relative_difference(G, at_zero) < 1e-11);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(fast_rail)

// FastRail's pass is in single precision (its header says why): its sums and steps agree with the
// per-mode double arithmetic to float's 6e-8 times the cancellation of the sums over ~400-800
// pairs of mixed sign and the coefficients' rounding (measured up to 7e-7 on these random
// states). A wrong term, sign or index gives differences of 1e-3 to 1.
constexpr double kSinglePrecision = 1e-5;

// FastRail's pass against the closed-form shapes and the per-mode exact step: the motion at a
// moving point, the fold onto the stations, and one step (the load's generalised forces, the
// prediction and the correction).
BOOST_AUTO_TEST_CASE(a_step_of_the_paired_modes_equals_the_per_mode_step_with_the_dense_shapes) {
  const track::Track t = curved_track(70, 8000.0);
  const track::TrackState s = random_state(t, 5);
  const track::TrackDynamics dense(t);
  track::BlochSupports bloch(t);
  const double h = 1.4e-5;
  std::mt19937 g(11);
  std::normal_distribution<double> n(0.0, 1e3);
  const Eigen::MatrixXd F0 = Eigen::MatrixXd::NullaryExpr(9, t.sleepers(), [&] { return n(g); });
  const Eigen::MatrixXd F1 = Eigen::MatrixXd::NullaryExpr(9, t.sleepers(), [&] { return n(g); });
  const track::AxisVector load0 = (track::AxisVector() << 1e3, -7e4, 12.0, -30.0, 5.0).finished();
  const track::AxisVector load1 = (track::AxisVector() << -2e3, -6e4, -8.0, 20.0, -4.0).finished();
  for (track::Side side : track::kSides) {
    const int j = geometry::index(side);
    const track::CyclicRail& rail = t.rail(side);
    simulation::FastRail fast(rail, side, bloch, h);
    fast.set_state(s.q[j], s.qdot[j]);
    auto dense_motion = [&](double x, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
      track::ModeShapes phi(rail.mode_count());
      rail.shapes(x, phi);
      return track::motion(phi, q, qdot);
    };
    Eigen::MatrixXd U(9, t.sleepers()), V(9, t.sleepers());
    const double x0 = 3.21, x1 = 3.21 + 41.7 * h;
    const track::RailMotion m0 = fast.sample(x0, false, U, V), r0 = dense_motion(x0, s.q[j], s.qdot[j]);
    BOOST_TEST(relative_difference(m0.axis, r0.axis) < kSinglePrecision);
    BOOST_TEST(relative_difference(m0.slope, r0.slope) < kSinglePrecision);
    BOOST_TEST(relative_difference(m0.rate, r0.rate) < kSinglePrecision);
    BOOST_TEST(relative_difference(bloch.to_stations(U.middleRows(3 * j, 3)), dense.support_displacements(side, s.q[j])) <
               kSinglePrecision);
    BOOST_TEST(relative_difference(bloch.to_stations(V.middleRows(3 * j, 3)), dense.support_displacements(side, s.qdot[j])) <
               kSinglePrecision);
    fast.support_forces(F0);
    fast.load(load0, false);
    const Eigen::VectorXd Q0 = dense_generalised_forces(t, side, bloch, x0, load0, F0);

    // One step: predict under f_0 held, sample at x1, load and correct.
    Eigen::VectorXd q = s.q[j], v = s.qdot[j];
    fast.oscillators().predict(q, v, Q0);
    const track::RailMotion m1 = fast.sample(x1, true, U, V), r1 = dense_motion(x1, q, v);
    BOOST_TEST(relative_difference(m1.axis, r1.axis) < kSinglePrecision);
    BOOST_TEST(relative_difference(m1.rate, r1.rate) < kSinglePrecision);
    fast.oscillators().correct(q, v, Q0, dense_generalised_forces(t, side, bloch, x1, load1, F1));
    fast.support_forces(F1);
    fast.load(load1, true);
    Eigen::VectorXd fq, fv;
    fast.state(fq, fv);
    BOOST_TEST(relative_difference(fq, q) < kSinglePrecision);
    BOOST_TEST(relative_difference(fv, v) < kSinglePrecision);
  }
}

// What the contact's implicit step sees of the supports' step: the ramp's correction under a
// change dF of the support forces (from a load's F0 to F0 + dF), at the sampled point, from the
// pass's sums by Bloch index.
BOOST_AUTO_TEST_CASE(the_support_response_is_the_ramp_correction_at_the_sampled_point) {
  const track::Track t = curved_track(70, 8000.0);
  const track::TrackState s = random_state(t, 9);
  track::BlochSupports bloch(t);
  std::mt19937 g(13);
  std::normal_distribution<double> n(0.0, 1e3);
  const Eigen::MatrixXd F0 = Eigen::MatrixXd::NullaryExpr(9, t.sleepers(), [&] { return n(g); });
  const Eigen::MatrixXd dF = Eigen::MatrixXd::NullaryExpr(9, t.sleepers(), [&] { return n(g); });
  for (track::Side side : track::kSides) {
    const int j = geometry::index(side);
    const track::CyclicRail& rail = t.rail(side);
    simulation::FastRail fast(rail, side, bloch, 1.4e-5);
    fast.set_state(s.q[j], s.qdot[j]);
    Eigen::MatrixXd U(9, t.sleepers()), V(9, t.sleepers());
    const double x = 2.468;
    fast.sample(x, false, U, V);
    fast.support_forces(F0);
    fast.load(track::AxisVector::Zero(), false);
    fast.support_forces(F0 + dF);
    track::AxisVector du, dv;
    fast.support_response(du, dv);
    const Eigen::VectorXd Q = dense_generalised_forces(t, side, bloch, x, track::AxisVector::Zero(), dF);
    track::ModeShapes phi(rail.mode_count());
    rail.shapes(x, phi);
    const Eigen::VectorXd dq = fast.oscillators().position_ramp().matrix().cwiseProduct(Q);
    const Eigen::VectorXd dqdot = fast.oscillators().velocity_ramp().matrix().cwiseProduct(Q);
    BOOST_TEST(relative_difference(du, phi.value * dq) < kSinglePrecision);
    BOOST_TEST(relative_difference(dv, phi.value * dqdot) < kSinglePrecision);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(implicit_contact)

// The contact's Jacobian against central differences of the force model at the steady state:
// the displacement columns through the penetration, p + n . dr (dF/dp n^T), and the velocity
// columns. Tolerance 1e-6 of the column: the Jacobian is the force model's closed-form derivative
// (Shen-Hedrick-Elkins, the deck's law), and central differences of steps 1e-8 m and 1e-5 m/s
// carry the force's third derivative over h^2 / 6, about 1e-8 and 1e-7 of the column at a 1e-4 m
// penetration and a 1e-3 creepage (the finite differences that the Jacobian once was were 1.1e-4
// off here).
BOOST_AUTO_TEST_CASE(the_jacobian_is_the_force_models_derivative) {
  const auto model = simulation::CoupledModel::build(small_flat_scenario("fast"), cache_dir());
  simulation::CoupledState s = simulation::solve_steady_state(model).state;
  for (geometry::Side w : geometry::kSides) {
    const track::Side side = w;
    const track::CyclicRail& rail = model.track().rail(side);
    track::ModeShapes shapes(rail.mode_count());
    rail.shapes(model.rail_position_m(w, s.t_s), shapes);
    const int j = geometry::index(side);
    const track::RailMotion motion = track::motion(shapes, s.track.q[j], s.track.qdot[j]);
    simulation::WheelRail at;
    simulation::ContactInputs inputs;
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(model.wheelset_modes());
    simulation::EvaluationWorkspace workspace;
    model.evaluate_contact(w, s, motion, at, Q, workspace, &inputs);
    const simulation::ContactJacobian J = simulation::contact_jacobian(model, w, at, inputs.input);
    int checked = 0;
    for (int i = 0; i < simulation::kPoints; ++i) {
      if (!at.geometry.points[i].active || !at.forces.points[i].in_contact) continue;
      const Eigen::Vector3d n = contact::normal_into_rail(w, at.geometry.points[i].gamma_rad);
      for (int k = 0; k < 6; ++k) {
        const double step = k < 3 ? 1e-8 : 1e-5;
        std::array<contact::WheelForces, 2> f;
        for (int sign = 0; sign < 2; ++sign) {
          contact::WheelInput p = inputs.input;
          const double d = sign == 0 ? step : -step;
          if (k < 3) {
            p.points[i].penetration_m += d * n(k);
          } else {
            p.points[i].relative_velocity_m_s(k - 3) += d;
          }
          model.contact_forces().evaluate(w, at.geometry, p, model.running_conditions(), f[sign]);
        }
        const Eigen::Vector3d central = (f[0].points[i].on_wheel_N - f[1].points[i].on_wheel_N) / (2.0 * step);
        const double scale = std::max(J.point[i].col(k).norm(), central.norm());
        BOOST_TEST_MESSAGE(geometry::name(w) << " point " << i << " column " << k << ": " << J.point[i].col(k).transpose() << " vs "
                                             << central.transpose());
        BOOST_TEST((J.point[i].col(k) - central).norm() <= 1e-6 * scale + 1e-6);
      }
      ++checked;
    }
    BOOST_TEST(checked >= 1);
  }
}

// The linearised end-of-step force with motion the other forces' ramps add (k): F_{n+1} = F* +
// J (G D + k), D = F_{n+1} - F_n, for one point of each wheel.
BOOST_AUTO_TEST_CASE(known_increments_enter_the_linearisation) {
  simulation::ImplicitContactSystem sys;
  std::mt19937 g(17);
  std::normal_distribution<double> n(0.0, 1.0);
  auto random = [&](auto m, double scale) { return decltype(m)(m.NullaryExpr([&] { return scale * n(g); })); };
  for (int w = 0; w < 2; ++w) {
    sys.in_contact[w][0] = true;
    sys.rail_offset_m[w][0] = Eigen::Vector2d(0.01, 0.07);
    sys.rail_position[w] = 1e-12 * simulation::Matrix5d::Identity();
    sys.rail_velocity[w] = 1e-7 * simulation::Matrix5d::Identity();
    sys.jacobian[w].point[0].leftCols<3>() = random(Eigen::Matrix3d(), 1e9);
    sys.jacobian[w].point[0].rightCols<3>() = random(Eigen::Matrix3d(), 1e5);
    sys.predicted_minus_old[w][0] = random(Eigen::Vector3d(), 1e3);
    sys.known_displacement[w][0] = random(Eigen::Vector3d(), 1e-7);
    sys.known_velocity[w][0] = random(Eigen::Vector3d(), 1e-3);
  }
  const simulation::Matrix6d A = random(simulation::Matrix6d(), 1.0);
  sys.wheel_position = 1e-11 * A * A.transpose();
  sys.wheel_velocity = 1e-6 * A * A.transpose();
  const simulation::ContactIncrements d = simulation::solve_contact_increments(sys);
  Eigen::Matrix<double, 6, 1> D;
  for (int w = 0; w < 2; ++w) D.segment<3>(3 * w) = sys.predicted_minus_old[w][0] + d.force_change[w][0];
  for (int w = 0; w < 2; ++w) {
    // The rail moves against the wheel: its compliance through the point's offset adds.
    const auto E = track::offset_matrix(sys.rail_offset_m[w][0]);
    const Eigen::Vector3d Dw = D.segment<3>(3 * w);
    const Eigen::Vector3d q =
        (sys.wheel_position * D).segment<3>(3 * w) + E * sys.rail_position[w] * E.transpose() * Dw + sys.known_displacement[w][0];
    const Eigen::Vector3d v =
        (sys.wheel_velocity * D).segment<3>(3 * w) + E * sys.rail_velocity[w] * E.transpose() * Dw + sys.known_velocity[w][0];
    const Eigen::Vector3d expected = sys.jacobian[w].point[0].leftCols<3>() * q + sys.jacobian[w].point[0].rightCols<3>() * v;
    BOOST_TEST(relative_difference(d.force_change[w][0], expected) < 1e-9);
    BOOST_TEST(relative_difference(d.displacement[w][0], q) < 1e-12);
    BOOST_TEST(relative_difference(d.velocity[w][0], v) < 1e-12);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(wheel_compliance)

// The step compliance from the cached products of the table's rows against the direct weighted
// sums Phi^T diag(r) Phi at the interpolated shapes, along a walk of both points that stays
// within rows, moves one wheel's point to other rows, or both (each caches differently). Round-
// off only: 1e-13 of the matrix; a wrong weight, row or stale product gives 1e-3 or more.
BOOST_AUTO_TEST_CASE(the_cached_row_products_give_the_direct_sums) {
  const auto model = simulation::CoupledModel::build(small_flat_scenario("fast"), cache_dir());
  const int modes = model.wheelset_modes();
  std::mt19937 g(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::ArrayXd rq = Eigen::ArrayXd::NullaryExpr(modes, [&] { return 1e-6 * (0.5 + u(g)); });
  const Eigen::ArrayXd rv = Eigen::ArrayXd::NullaryExpr(modes, [&] { return 1e-1 * (0.5 + u(g)); });
  std::array<const wheelset::SurfaceModeTable*, 2> tables{&model.surface_table(geometry::Side::outer),
                                                          &model.surface_table(geometry::Side::inner)};
  simulation::WheelCompliance c(tables, rq, rv);
  std::array<double, 2> y{};
  for (int w = 0; w < 2; ++w) y[w] = tables[w]->y_from() + 0.4 * (tables[w]->y_to() - tables[w]->y_from());
  const double row_step = 0.5e-3;
  std::array<int, 2> last_rows{-1, -1};
  std::array<int, 3> walks{};  // steps with no, one, both wheels' rows moved
  for (int n = 0; n < 60; ++n) {
    // In turn: a step within the rows (mostly), one wheel to other rows, both.
    for (int w = 0; w < 2; ++w) {
      const bool jump = (n % 3 == 1 && w == n % 2) || n % 3 == 2;
      const double dy = jump ? (u(g) - 0.5) * 20.0 * row_step : (u(g) - 0.5) * 0.2 * row_step;
      y[w] = std::clamp(y[w] + dy, tables[w]->y_from(), tables[w]->y_to());
    }
    c.update(y);
    Eigen::Matrix<double, Eigen::Dynamic, 6> phi(modes, 6);
    for (int w = 0; w < 2; ++w) {
      Eigen::Matrix<double, Eigen::Dynamic, 3> p(modes, 3);
      tables[w]->shapes(y[w], p);
      phi.middleCols<3>(3 * w) = p;
    }
    const Eigen::MatrixXd Gq = phi.transpose() * rq.matrix().asDiagonal() * phi;
    const Eigen::MatrixXd Gv = phi.transpose() * rv.matrix().asDiagonal() * phi;
    BOOST_TEST(relative_difference(c.position(), Gq) < 1e-13);
    BOOST_TEST(relative_difference(c.velocity(), Gv) < 1e-13);
    int moved = 0;
    for (int w = 0; w < 2; ++w) {
      moved += tables[w]->stencil(y[w]).row != last_rows[w];
      last_rows[w] = tables[w]->stencil(y[w]).row;
    }
    if (n > 0) ++walks[moved];
  }
  for (int k = 0; k < 3; ++k) BOOST_TEST(walks[k] > 0, k << " wheels' rows moved in no step of the walk");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(block_sparse_matrix)

// Groups interleaved in the matrix's order (as the wheelset's modes, sorted by frequency, not by
// harmonic); blocks of zeros and of round-off are dropped, a small but real block is kept.
BOOST_AUTO_TEST_CASE(the_product_is_the_dense_one_without_round_off_blocks) {
  const int rows = 23, cols = 31;
  std::vector<int> row_group(rows), col_group(cols);
  for (int i = 0; i < rows; ++i) row_group[i] = (7 * i) % 4;
  for (int j = 0; j < cols; ++j) col_group[j] = (5 * j) % 6;
  std::mt19937 g(5);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd A(rows, cols), kept(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const int rg = row_group[i], cg = col_group[j];
      // Blocks: dense O(1) where rg + cg is even, 1e-9 (kept) for (1, 2), round-off 1e-15
      // (dropped) for (3, 0), zero otherwise.
      const double scale = (rg + cg) % 2 == 0 ? 1.0 : rg == 1 && cg == 2 ? 1e-9 : rg == 3 && cg == 0 ? 1e-15 : 0.0;
      A(i, j) = scale * n(g);
      kept(i, j) = scale > 1e-12 ? A(i, j) : 0.0;
    }
  }
  const simulation::BlockSparseMatrix B(A, row_group, col_group);
  BOOST_TEST_MESSAGE(B.summary());
  const Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(cols, [&] { return n(g); });
  Eigen::VectorXd y = Eigen::VectorXd::NullaryExpr(rows, [&] { return n(g); });
  const Eigen::VectorXd expected = y - kept * x;
  B.subtract_product(x, y);
  BOOST_TEST(relative_difference(y, expected) < 1e-14);
  // 12 of the 24 blocks carry O(1) values, one 1e-9.
  BOOST_TEST(B.summary().find("13 blocks kept") != std::string::npos, B.summary());
}

BOOST_AUTO_TEST_CASE(groups_of_the_wrong_size_are_refused) {
  const auto m = error_of([] { simulation::BlockSparseMatrix(Eigen::MatrixXd::Zero(3, 4), {0, 1, 2}, {0, 1}); });
  BOOST_TEST(m.find("2 column groups for a 3 x 4 matrix") != std::string::npos, m);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(exact_oscillators)

BOOST_AUTO_TEST_CASE(free_masses_take_the_linear_acceleration_step) {
  const double h = 1e-5;
  const simulation::ExactOscillators o(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), h);
  Eigen::VectorXd q(1), v(1), f(1), g(1);
  q << 0.3;
  v << -2.0;
  f << 5.0;
  g << 7.0;
  o.predict(q, v, f);
  BOOST_TEST(q(0) == 0.3 - 2.0 * h + 0.5 * h * h * 5.0, tt::tolerance(1e-14));
  BOOST_TEST(v(0) == -2.0 + h * 5.0, tt::tolerance(1e-14));
  o.correct(q, v, f, g);
  // Central differences on v, Newmark's linear acceleration (beta = 1/6) on q.
  BOOST_TEST(v(0) == -2.0 + 0.5 * h * (5.0 + 7.0), tt::tolerance(1e-14));
  BOOST_TEST(q(0) == 0.3 - 2.0 * h + h * h * (5.0 / 3.0 + 7.0 / 6.0), tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(a_damped_oscillator_is_stepped_exactly) {
  // q'' + c q' + k q = f0 + f1 t / h from q = 1, v = 0: closed form by superposition of the free
  // response and the particular solution of the ramp, q_p = a + b t.
  const double k = std::pow(2.0 * M_PI * 5000.0, 2), c = 2.0 * 0.02 * std::sqrt(k), h = 4e-5, f0 = 3e4, f1 = -1e4;
  const simulation::ExactOscillators o(Eigen::VectorXd::Constant(1, k), Eigen::VectorXd::Constant(1, c), h);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 1.0), v = Eigen::VectorXd::Zero(1);
  const Eigen::VectorXd fa = Eigen::VectorXd::Constant(1, f0), fb = Eigen::VectorXd::Constant(1, f0 + f1);
  o.predict(q, v, fa);
  o.correct(q, v, fa, fb);
  const double rate = f1 / h, b = rate / k, a = (f0 - c * b) / k;  // particular: k (a + b t) + c b = f0 + rate t
  const double wd = std::sqrt(k - 0.25 * c * c), sigma = 0.5 * c;
  const double A = 1.0 - a, B = (0.0 - b + sigma * A) / wd;  // homogeneous: e^{-sigma t}(A cos + B sin)
  const double e = std::exp(-sigma * h);
  const double v_exact =
      b + e * (-sigma * (A * std::cos(wd * h) + B * std::sin(wd * h)) + wd * (-A * std::sin(wd * h) + B * std::cos(wd * h)));
  const double q_exact = a + b * h + e * (A * std::cos(wd * h) + B * std::sin(wd * h));
  BOOST_TEST(v(0) == v_exact, tt::tolerance(1e-10));
  BOOST_TEST(q(0) == q_exact, tt::tolerance(1e-10));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(fast_run)

BOOST_AUTO_TEST_CASE(fast_path_follows_the_reference_path_through_a_wheel_flat_impact) {
  std::array<simulation::SimulationResult, 2> r;
  for (int k = 0; k < 2; ++k) {
    const auto model = simulation::CoupledModel::build(small_flat_scenario(k == 0 ? "reference" : "fast"), cache_dir());
    r[k] = simulation::simulate(model, simulation::solve_steady_state(model).state);
    BOOST_TEST_MESSAGE((k == 0 ? "reference: " : "fast: ") << r[k].summary());
  }
  for (const std::string ch : {"outer_vertical_N", "inner_vertical_N"}) {
    const auto &a = r[0].signals[ch], &b = r[1].signals[ch];
    BOOST_REQUIRE_EQUAL(a.size(), b.size());
    const double peak_a = *std::max_element(a.begin(), a.end()), peak_b = *std::max_element(b.begin(), b.end());
    double d2 = 0.0, a2 = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d2 += (a[i] - b[i]) * (a[i] - b[i]), a2 += a[i] * a[i];
    BOOST_TEST_MESSAGE(ch << ": peaks " << peak_a << " / " << peak_b << " N, rms difference " << std::sqrt(d2 / a2));
    BOOST_TEST(peak_b == peak_a, tt::tolerance(0.005));
    BOOST_TEST(std::sqrt(d2 / a2) < 0.01);
  }
}

// A start is taken in substeps (FastIntegratorOptions): the first steps are those of the fast path
// at the substep, to round-off, and the run then goes on at its own step. From a start off
// equilibrium (the steady state with the wheelset 2 um lower, as a user's own state or a restart
// under another boundary would be; the steady state itself starts in equilibrium) the contact
// forces jump and leave their start within the first step; with the substeps the force at its
// end follows the reference path (central differences at a quarter of their default step,
// converged: the fast path at the substep differs from it by the substep's error), without them
// it overshoots.
BOOST_AUTO_TEST_CASE(a_start_is_taken_in_substeps) {
  const auto model = simulation::CoupledModel::build(small_flat_scenario("fast"), cache_dir());
  simulation::CoupledState start = simulation::solve_steady_state(model).state;
  start.q -= 2e-6 * model.wheelset().tensors().translation.col(2);
  const double h = simulation::fast_time_step_s(model);
  simulation::FastIntegrator with_start(model, h, start, {.start_steps = 2, .start_substeps = 3});
  simulation::FastIntegrator at_substep(model, h / 3, start, {.start_steps = 0});
  auto vertical_N = [](const simulation::Evaluation& e) { return e.wheels[0].forces.vertical_N; };
  const double start_N = vertical_N(with_start.evaluation());
  double first_N = 0.0;
  for (int k = 1; k <= 2; ++k) {
    with_start.step();
    for (int i = 0; i < 3; ++i) at_substep.step();
    if (k == 1) first_N = vertical_N(with_start.evaluation());
    BOOST_TEST(with_start.state().t_s == k * h, tt::tolerance(1e-12));
    BOOST_TEST(relative_difference(with_start.state().q, at_substep.state().q) < 1e-12);
    BOOST_TEST(relative_difference(with_start.state().qd, at_substep.state().qd) < 1e-12);
    // At the hand-over the contact is evaluated afresh at the state, not moved there along the
    // step's linearisation: they differ by the linearisation's remainder.
    BOOST_TEST(vertical_N(with_start.evaluation()) == vertical_N(at_substep.evaluation()), tt::tolerance(k == 1 ? 1e-12 : 1e-5));
  }
  with_start.step();  // at h from here
  BOOST_TEST(with_start.state().t_s == 3 * h, tt::tolerance(1e-12));
  BOOST_TEST(with_start.steps() == 3);

  simulation::FastIntegrator without_start(model, h, start, {.start_steps = 0});
  without_start.step();
  simulation::CentralDifference reference(model, 0.25 * simulation::default_time_step_s(model), start);
  while (reference.state().t_s < h - 1e-12) reference.step();
  BOOST_TEST_REQUIRE(reference.state().t_s == h, tt::tolerance(1e-9));
  const double change_N = vertical_N(reference.evaluation()) - start_N;
  BOOST_TEST_MESSAGE("vertical force over the first step: start " << start_N << " N; at its end reference " << start_N + change_N
                                                                  << " N, with the substeps " << first_N << " N, without "
                                                                  << vertical_N(without_start.evaluation()) << " N");
  // 2 % of the change: the substep's own error is 0.6 % of it here; a full step's is 7 %.
  BOOST_TEST(std::abs(first_N - (start_N + change_N)) < 0.02 * std::abs(change_N));
}

BOOST_AUTO_TEST_CASE(the_deck_selects_the_integrator) {
  BOOST_TEST((small_flat_scenario("reference").run.integrator == simulation::Integrator::reference));
  // A deck that does not say runs the fast path (docs/modelling.md#fast-path).
  BOOST_TEST(
      (deck::read_scenario(deck::Deck::parse("[run]\nduration_s = 0.1\n", "d.toml")).run.integrator == simulation::Integrator::fast));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(bad_input)

BOOST_AUTO_TEST_CASE(an_unknown_integrator_names_the_key_and_the_choices) {
  const auto m = error_of([] { deck::read_scenario(deck::Deck::parse("[run]\nintegrator = \"quick\"\n", "d.toml")); });
  BOOST_TEST(m.find("d.toml:2") != std::string::npos, m);
  BOOST_TEST(m.find("integrator") != std::string::npos, m);
  BOOST_TEST(m.find("fast") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(a_non_positive_step_is_refused) {
  const auto model = simulation::CoupledModel::build(small_flat_scenario("fast"), cache_dir());
  const auto m = error_of([&] { simulation::FastIntegrator(model, 0.0, model.initial_state()); });
  BOOST_TEST(m.find("the fast integrator needs h > 0") != std::string::npos, m);
}

BOOST_AUTO_TEST_SUITE_END()
