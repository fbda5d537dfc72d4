#define BOOST_TEST_MODULE simulation
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>

#include "model/deck/scenario_deck.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/static_track.hpp"
#include "model/simulation/steady_state.hpp"
#include "model/calibration/boundary_calibration.hpp"

using namespace railvv;
namespace fs = std::filesystem;
namespace tt = boost::test_tools;

namespace {

using test::error_of;

constexpr char kModule[] = "simulation";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

fs::path cache_dir() { return test::cache_dir("simulation"); }

// A small, fast track (20 bays, rail modes to 2 kHz) and the rigid wheelset on tangent track:
// enough to check the coupling without the cost of the paper's full model. On the reference path,
// whose equations these tests check (the fast path has its own, tests/test_fast_path.cpp).
simulation::Scenario small_tangent_scenario() {
  const std::string text = R"(
[run]
speed_kmh = 100.0
duration_s = 0.12
integrator = "reference"
[wheelset]
model = "rigid"
[track]
sleepers = 20
max_frequency_Hz = 2000.0
[boundary]
source = "explicit"
)";
  return deck::read_scenario(deck::Deck::parse(text, "small.toml"));
}

double mean_after(const simulation::Signals& s, const std::string& channel, double t0) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < s.samples(); ++i) {
    if (s.time_s()[i] >= t0) sum += s[channel][i], ++n;
  }
  return sum / n;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(signals)

BOOST_AUTO_TEST_CASE(non_finite_samples_are_refused_with_channel_and_time) {
  simulation::Signals s;
  s.append_time(0.25);
  const auto m = error_of([&] { s.append("outer_vertical_N", std::nan("")); });
  BOOST_TEST(m.find("'outer_vertical_N'") != std::string::npos, m);
  BOOST_TEST(m.find("t = 0.25 s") != std::string::npos, m);
}

// A resolved channel appends to the same channel as its name, in creation order, refuses a
// non-finite sample naming it, survives a move, and within the reserved samples never reallocates.
BOOST_AUTO_TEST_CASE(resolved_channels_append_without_reallocating) {
  simulation::Signals s;
  s.reserve(4);
  const simulation::Signals::Channel lateral = s.channel("outer_lateral_N");
  const simulation::Signals::Channel vertical = s.channel("outer_vertical_N");
  BOOST_TEST(s.names() == (std::vector<std::string>{"outer_lateral_N", "outer_vertical_N"}));
  const double* storage = nullptr;
  for (int i = 0; i < 4; ++i) {
    s.append_time(i * 1e-3);
    s.append(lateral, -1.0 * i);
    s.append("outer_vertical_N", 2.0 * i);
    if (i == 0) storage = s["outer_lateral_N"].data();
  }
  BOOST_TEST(s["outer_lateral_N"].data() == storage);
  BOOST_TEST(s["outer_lateral_N"] == (std::vector<double>{0.0, -1.0, -2.0, -3.0}));
  simulation::Signals moved = std::move(s);
  moved.append(vertical, 8.0);
  BOOST_TEST(moved["outer_vertical_N"].back() == 8.0);
  const auto m = error_of([&] { moved.append(lateral, std::numeric_limits<double>::infinity()); });
  BOOST_TEST(m.find("'outer_lateral_N'") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(csv_has_units_in_the_header) {
  simulation::Signals s;
  for (int i = 0; i < 3; ++i) {
    s.append_time(i * 1e-3);
    s.append("outer_vertical_N", 1e3 * i);
    s.append("outer_penetration_m", 1e-5 * i);
  }
  const fs::path f = test::scratch_dir(kModule) / "signals.csv";
  s.write_csv(f);
  std::ifstream in(f);
  std::string header;
  std::getline(in, header);
  BOOST_TEST(header == "t_s,outer_vertical_N,outer_penetration_m");
}

BOOST_AUTO_TEST_CASE(csv_reads_back_and_bad_cells_name_file_line_and_column) {
  simulation::Signals s;
  for (int i = 0; i < 3; ++i) {
    s.append_time(i * 1e-3);
    s.append("outer_vertical_N", 1e3 * i + 0.125);
  }
  const fs::path f = test::scratch_dir(kModule) / "signals-read.csv";
  s.write_csv(f);
  const auto r = simulation::Signals::read_csv(f);
  BOOST_TEST(r.samples() == 3u);
  BOOST_TEST(r["outer_vertical_N"][2] == 2000.125);
  BOOST_TEST(r.sample_rate_Hz() == 1000.0, tt::tolerance(1e-9));
  std::ofstream(f) << "t_s,outer_vertical_N\n0,1\n0.001,nan\n";
  const auto m = error_of([&] { simulation::Signals::read_csv(f); });
  BOOST_TEST(m.find(":3: column 'outer_vertical_N'") != std::string::npos, m);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(scenario_deck)

BOOST_AUTO_TEST_CASE(defaults_are_the_paper_case) {
  const auto s = deck::read_scenario(deck::Deck::parse("[curve]\nradius_m = 1000.0\ncant_m = 0.150\n", "c.toml"));
  BOOST_TEST(s.run.speed_m_s == 150.0 / 3.6, tt::tolerance(1e-12));
  BOOST_TEST(s.suspension.longitudinal_stiffness_N_per_m == 7.5e6);
  BOOST_TEST(s.cant_angle_rad() == std::asin(0.1), tt::tolerance(1e-12));
  BOOST_TEST(*s.resolved_boundary(1375.0).outer_vertical_N == 0.5 * (120e3 - 1375.0 * 9.81), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(errors_name_the_key) {
  BOOST_TEST(error_of([] { deck::read_scenario(deck::Deck::parse("[run]\nspeed_kmh = 150\nspeed_m_s = 40\n", "c.toml")); })
                 .find("either speed_kmh or speed_m_s") != std::string::npos);
  BOOST_TEST(error_of([] { deck::read_scenario(deck::Deck::parse("[runn]\nspeed_kmh = 150\n", "c.toml")); })
                 .find("unknown key 'runn'") != std::string::npos);
  BOOST_TEST(error_of([] { deck::read_scenario(deck::Deck::parse("[boundary]\nouter_vertical_N = -5.0\n", "c.toml")); })
                 .find("c.toml:2:") != std::string::npos);
  BOOST_TEST(error_of([] {
               deck::read_scenario(deck::Deck::parse("[wheelset]\nnominal_radius_m = 0.46\n[contact]\nnominal_radius_m = 0.45\n", "c.toml"));
             }).find("contradicts wheelset.nominal_radius_m") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(coupled_run)

BOOST_AUTO_TEST_CASE(rigid_wheelset_on_tangent_track_settles_on_the_axle_load) {
  const auto scenario = small_tangent_scenario();
  const auto model = simulation::CoupledModel::build(scenario, cache_dir());
  const auto r = simulation::simulate(model, model.initial_state());
  BOOST_TEST_MESSAGE(r.summary());
  // Vertical equilibrium: the two wheels carry the seat forces and the weight, the axle load.
  const double outer = mean_after(r.signals, "outer_vertical_N", 0.08), inner = mean_after(r.signals, "inner_vertical_N", 0.08);
  BOOST_TEST(outer + inner == scenario.wheelset.axle_load_N, tt::tolerance(0.01));
  BOOST_TEST(outer == inner, tt::tolerance(0.01));
  BOOST_TEST(std::abs(mean_after(r.signals, "outer_lateral_N", 0.08) + mean_after(r.signals, "inner_lateral_N", 0.08)) < 50.0);
}

BOOST_AUTO_TEST_CASE(static_track_matches_the_settled_dynamic_track) {
  // The static solve and the time-domain track are one model: the rail deflection under a point
  // load from K x = b equals the 0 Hz receptance that the track's own tests check.
  const auto model = simulation::CoupledModel::build(small_tangent_scenario(), cache_dir());
  const auto& t = model.track();
  const simulation::StaticTrack statics(model.track_dynamics());
  const Eigen::Vector2d offset(0.0, t.section().head_top_offset_m());
  std::array<Eigen::VectorXd, 2> Q{t.generalised_force(track::Side::outer, 0.3, offset, Eigen::Vector3d(0, 0, -1e5)),
                                   Eigen::VectorXd::Zero(t.rail(track::Side::inner).mode_count())};
  const auto x = statics.solve(Q);
  BOOST_TEST_MESSAGE("static track: " << statics.last_iterations() << " CG iterations");
  const auto rest = t.point(track::Side::outer, 0.3, offset, x.q[0], x.qdot[0], 0.0);
  // Equilibrium: rates at the static state vanish.
  const auto r = model.track_dynamics().rates(x, Q);
  BOOST_TEST(r.qddot[0].cwiseAbs().maxCoeff() < 1e-6 * Q[0].cwiseAbs().maxCoeff());
  BOOST_TEST(rest.displacement_m.z() < 0.0);
}

BOOST_AUTO_TEST_CASE(steady_state_carries_the_axle_load_and_starts_without_transient) {
  const auto scenario = small_tangent_scenario();
  const auto model = simulation::CoupledModel::build(scenario, cache_dir());
  const auto ss = simulation::solve_steady_state(model);
  BOOST_TEST_MESSAGE(ss.summary());
  const auto& outer = ss.evaluation.wheels[0].forces, &inner = ss.evaluation.wheels[1].forces;
  BOOST_TEST(outer.vertical_N + inner.vertical_N == scenario.wheelset.axle_load_N, tt::tolerance(1e-6));
  BOOST_TEST(outer.vertical_N == inner.vertical_N, tt::tolerance(1e-4));
  // Started from it, the run stays there: no drop onto the rails over the first bay, only the
  // sleeper-passing modulation of the stiff Table 1 pads (about +-3 % here with the rails' residual
  // flexibility), whose mean is the load. The mean over n bays is off it by the wheelset's momentum
  // at the end, m (z'(T) - z'(0)) / T, which the start's phase of the modulation leaves: 0.21 %,
  // 0.10 %, 0.06 % over 1, 2, 3 bays; three bays take it well within 0.2 %.
  auto run = scenario;
  const double bay_s = 0.6 / scenario.run.speed_m_s;
  run.run.duration_s = 3.0 * bay_s;
  const auto bay_model = simulation::CoupledModel::build(run, cache_dir());
  const auto r = simulation::simulate(bay_model, simulation::solve_steady_state(bay_model).state);
  const auto& f = r.signals["outer_vertical_N"];
  double worst = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (r.signals.time_s()[i] <= bay_s) worst = std::max(worst, std::abs(f[i] - outer.vertical_N));
  }
  BOOST_TEST(worst < 0.03 * outer.vertical_N);
  BOOST_TEST(mean_after(r.signals, "outer_vertical_N", 0.0) == outer.vertical_N, tt::tolerance(2e-3));
}

BOOST_AUTO_TEST_CASE(a_tangent_run_from_the_steady_state_keeps_its_spin) {
  // The spin mode's coordinate is cyclic (CoupledModel::configuration): with it in the
  // position-dependent terms the spin angle's growth fed a convective velocity at the contact and a
  // -Omega^2 stiffness, and the longitudinal creep forces ran into saturation within 0.2 s.
  auto scenario = small_tangent_scenario();
  scenario.run.duration_s = 0.2;
  const auto model = simulation::CoupledModel::build(scenario, cache_dir());
  const auto r = simulation::simulate(model, simulation::solve_steady_state(model).state);
  double worst = 0.0;
  for (double v : r.signals["outer_longitudinal_N"]) worst = std::max(worst, std::abs(v));
  // Sleeper passing modulates the creep forces by a few hundred newtons; the artefact grew them
  // to saturation (18 kN).
  BOOST_TEST(worst < 2000.0, "largest longitudinal force " << worst << " N");
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.wheelset_modes(), 1.0);
  BOOST_TEST(model.configuration(q)(model.spin_mode()) == 0.0);
  BOOST_TEST(model.stiffness().row(model.spin_mode()).cwiseAbs().maxCoeff() == 0.0);
}

BOOST_AUTO_TEST_CASE(a_yawed_wheelset_has_the_lateral_creepage_of_its_yaw_once) {
  // Kinematics of a yawed rolling wheel: lateral creepage -psi cos(gamma), from eq. (35)'s
  // convective term alone (eq. 41's -sigma cos(gamma) would double it).
  const auto model = simulation::CoupledModel::build(small_tangent_scenario(), cache_dir());
  auto ss = simulation::solve_steady_state(model);
  const double psi = 1e-3;
  const wheelset::ModalBasis& basis = model.wheelset().basis();
  simulation::CoupledState s = ss.state;
  // The yaw mode: the rigid mode that yaws the seats most.
  int yaw = -1;
  double best = 0.0;
  for (int i = 0; i < model.wheelset_modes(); ++i) {
    if (!basis.modes[i].rigid) continue;
    Eigen::VectorXd e = Eigen::VectorXd::Zero(model.wheelset_modes());
    e(i) = 1.0;
    if (std::abs(model.yaw_rad(e)) > best) best = std::abs(model.yaw_rad(e)), yaw = i;
  }
  BOOST_REQUIRE(yaw >= 0);
  s.q(yaw) += psi / model.yaw_rad(Eigen::VectorXd::Unit(model.wheelset_modes(), yaw));
  simulation::Evaluation e;
  model.evaluate(s, e);
  for (const auto& w : e.wheels) {
    const auto& p = w.forces.points[w.primary];
    const double expected = -(w.yaw_rad) * std::cos(w.geometry.points[w.primary].gamma_rad);
    BOOST_TEST(p.creepage.lateral - ss.evaluation.wheels[0].forces.points[ss.evaluation.wheels[0].primary].creepage.lateral ==
                   expected, tt::tolerance(0.02));
  }
}

BOOST_AUTO_TEST_CASE(seat_forces_that_lift_the_wheelset_have_no_steady_state) {
  auto scenario = small_tangent_scenario();
  scenario.boundary.outer_vertical_N = -80e3;  // pulling upwards: more than the wheelset weighs
  scenario.boundary.inner_vertical_N = -80e3;
  const auto model = simulation::CoupledModel::build(scenario, cache_dir());
  const auto m = error_of([&] { simulation::solve_steady_state(model); });
  BOOST_TEST(m.find("no steady state") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(a_diverging_run_names_step_time_and_state) {
  const auto model = simulation::CoupledModel::build(small_tangent_scenario(), cache_dir());
  auto start = simulation::solve_steady_state(model).state;
  start.track.qdot[0](3) = std::numeric_limits<double>::infinity();
  const auto m = error_of([&] {
    simulation::CentralDifference integ(model, simulation::default_time_step_s(model), start);
    for (int k = 0; k < 3; ++k) integ.step();
  });
  BOOST_TEST(m.find("step") != std::string::npos, m);
  BOOST_TEST(m.find("t = ") != std::string::npos, m);
  BOOST_TEST(m.find("are not finite") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(a_time_step_above_the_stability_limit_is_refused) {
  const auto model = simulation::CoupledModel::build(small_tangent_scenario(), cache_dir());
  const double limit = model.stable_time_step_s();
  const auto m = error_of([&] { simulation::CentralDifference(model, 1.5 * limit, model.initial_state()); });
  BOOST_TEST(m.find("the explicit integrator needs 0 < h <") != std::string::npos, m);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(boundary_calibration)

BOOST_AUTO_TEST_CASE(ceres_finds_the_seat_forces_of_a_reachable_steady_state) {
  // Targets made by the model itself under known seat forces (rigid wheelset, tangent track):
  // the calibration must find those forces again from its own physics-based start.
  auto scenario = small_tangent_scenario();
  scenario.boundary.outer_vertical_N = 56e3;
  scenario.boundary.inner_vertical_N = 50e3;
  const auto model = simulation::CoupledModel::build(scenario, cache_dir());
  const auto truth = simulation::solve_steady_state(model);
  calibration::BoundaryTargets t;
  for (const std::string& q : calibration::BoundaryTargets::quantities()) {
    t.targets.emplace_back(q, calibration::BoundaryTargets::measured(q, truth));
  }
  auto start = scenario;
  start.boundary = simulation::BoundaryConditions{};
  const auto c = calibration::calibrate_boundary(model.with_boundary(start.boundary), t);
  BOOST_TEST_MESSAGE(c.summary());
  BOOST_TEST(c.residual_N.cwiseAbs().maxCoeff() < 1.0);
  BOOST_TEST(*c.boundary.outer_vertical_N == 56e3, tt::tolerance(1e-3));
  BOOST_TEST(*c.boundary.inner_vertical_N == 50e3, tt::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(targets_chosen_in_the_deck) {
  // [boundary.targets] picks the residuals: here the two vertical forces only.
  const auto deck = deck::Deck::parse(R"(
[run]
speed_kmh = 100.0
[wheelset]
model = "rigid"
[track]
sleepers = 20
max_frequency_Hz = 2000.0
[boundary.targets]
outer_vertical_N = 58000.0
inner_vertical_N = 52000.0
)", "targets.toml");
  const auto scenario = deck::read_scenario(deck);
  const auto chosen = calibration::BoundaryTargets::from(deck::read_boundary_targets(deck.root()));
  BOOST_TEST(chosen.targets.size() == 2u);
  const auto c = calibration::calibrate_boundary(simulation::CoupledModel::build(scenario, cache_dir()), chosen);
  BOOST_TEST_MESSAGE(c.summary());
  BOOST_TEST(c.residual_N.size() == 2);
  BOOST_TEST(c.residual_N.cwiseAbs().maxCoeff() < 1.0);
  const auto bad = error_of([] {
    deck::read_scenario(deck::Deck::parse("[boundary.targets]\nouter_lateral_N = 1.0\n", "bad.toml"));
  });
  BOOST_TEST(bad.find("outer_lateral_N") != std::string::npos, bad);
  BOOST_TEST(bad.find("lateral_sum_N") != std::string::npos, bad);
}

BOOST_AUTO_TEST_SUITE_END()
