#define BOOST_TEST_MODULE simulation_energy
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <cmath>
#include <filesystem>

#include "model/deck/scenario_deck.hpp"
#include "model/simulation/steady_state.hpp"
#include "verification/simulation_energy.hpp"
#include "verification/simulation_receptance.hpp"

using namespace railvv;
namespace fs = std::filesystem;

namespace {

fs::path cache_dir() { return test::cache_dir("simulation"); }

// The small fast scenario of tests/test_simulation.cpp (rigid wheelset, 20 bays, rail modes to
// 2 kHz), standing, frictionless and undamped: a conservative system.
simulation::Scenario conservative_scenario(bool rigid, contact::PenetrationIncrement penetration) {
  harness::CaseContext ctx;
  ctx.source_dir = test::source_dir();
  simulation::Scenario s = verification::undamped_standing_scenario(ctx, rigid, 20, 2000.0);
  s.contact.penetration = penetration;
  return s;
}

struct Fixture {
  explicit Fixture(bool rigid = true, contact::PenetrationIncrement penetration = contact::PenetrationIncrement::paper)
      : scenario(conservative_scenario(rigid, penetration)) {}
  simulation::Scenario scenario;
  simulation::CoupledModel model = simulation::CoupledModel::build(scenario, cache_dir());
  simulation::SteadyState steady = simulation::solve_steady_state(model);
  // A state off equilibrium: the wheelset lifted by 2 um and the rails' vertical modes deflected.
  simulation::CoupledState off() const {
    simulation::CoupledState s = steady.state;
    s.q += 2e-6 * model.wheelset().tensors().translation.col(2);
    for (int j = 0; j < 2; ++j) s.track.q[j] *= 1.01;
    s.track.sleeper *= 0.99;
    simulation::Evaluation e;
    model.evaluate(s, e);
    return s;
  }
};

double potential(const simulation::CoupledModel& m, simulation::CoupledState s) {
  simulation::Evaluation e;
  m.evaluate(s, e);
  const verification::EnergyBudget b = verification::energy_budget(m, s, e);
  return b.total_J() - b.wheelset_kinetic_J - b.rail_kinetic_J - b.sleeper_kinetic_J;
}

}  // namespace

// The energy functional's potential part is the potential of the model's forces: its gradient
// along any coordinate equals minus the generalised force the model applies there (unit modal
// masses; sleeper inertias for the sleepers), so nothing the coupling applies lacks a term in the
// budget, and no term of the budget lacks its force.
BOOST_FIXTURE_TEST_SUITE(energy_budget, Fixture)

BOOST_AUTO_TEST_CASE(gradient_of_the_potential_is_the_models_force_on_the_wheelset) {
  const simulation::CoupledState s = off();
  simulation::CoupledState tmp = s;
  simulation::Evaluation e;
  model.evaluate(tmp, e);
  const Eigen::VectorXd vertical = model.wheelset().tensors().translation.col(2);
  const double h = 1e-9;
  simulation::CoupledState plus = s, minus = s;
  plus.q += h * vertical;
  minus.q -= h * vertical;
  const double gradient = (potential(model, plus) - potential(model, minus)) / (2.0 * h);
  const double force = e.qdd.dot(vertical);
  BOOST_TEST(std::abs(force) > 1e3);
  BOOST_TEST(std::abs(gradient + force) <= 1e-4 * std::abs(force), "dV/dz " << gradient << " N, force " << force << " N");
}

BOOST_AUTO_TEST_CASE(gradient_of_the_potential_is_the_models_force_on_the_rails_and_sleepers) {
  const simulation::CoupledState s = off();
  simulation::CoupledState tmp = s;
  simulation::Evaluation e;
  model.evaluate(tmp, e);
  // The outer rail's modal coordinate with the largest force, and the sleeper under the wheel.
  Eigen::Index r = 0;
  e.track.qddot[0].cwiseAbs().maxCoeff(&r);
  const double h = 1e-10;
  simulation::CoupledState plus = s, minus = s;
  plus.track.q[0](r) += h;
  minus.track.q[0](r) -= h;
  const double rail_gradient = (potential(model, plus) - potential(model, minus)) / (2.0 * h);
  const double rail_force = e.track.qddot[0](r);
  BOOST_TEST(std::abs(rail_gradient + rail_force) <= 1e-4 * std::abs(rail_force),
             "dV/dq_r " << rail_gradient << ", force " << rail_force);

  plus = s;
  minus = s;
  plus.track.sleeper(1, 0) += h;
  minus.track.sleeper(1, 0) -= h;
  const double sleeper_gradient = (potential(model, plus) - potential(model, minus)) / (2.0 * h);
  const double sleeper_force = e.track.sleeper_acceleration(1, 0) * model.track().station().sleeper_inertia()(1);
  BOOST_TEST(std::abs(sleeper_gradient + sleeper_force) <= 1e-4 * std::abs(sleeper_force),
             "dV/dz_sleeper " << sleeper_gradient << " N, force " << sleeper_force << " N");
}

BOOST_AUTO_TEST_CASE(kinetic_terms_are_half_the_squared_rates) {
  simulation::CoupledState s = steady.state;
  s.qd.setZero();
  s.qd(0) = 2.0;
  s.track.qdot[1].setZero();
  s.track.qdot[1](0) = 3.0;
  s.track.sleeper_rate.setZero();
  s.track.sleeper_rate(1, 2) = 0.5;
  simulation::Evaluation e;
  model.evaluate(s, e);
  const verification::EnergyBudget b = verification::energy_budget(model, s, e);
  BOOST_TEST(b.wheelset_kinetic_J == 2.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(b.rail_kinetic_J == 4.5, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(b.sleeper_kinetic_J == 0.5 * model.track().station().sleeper_inertia()(1) * 0.25,
             boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()

struct FlexibleFixture : Fixture {
  FlexibleFixture() : Fixture(false) {}
};

BOOST_FIXTURE_TEST_SUITE(energy_budget_flexible, FlexibleFixture)

// On the flexible wheelset the statically deformed wheel and rail make eq. (38)'s increments
// depend on where the contact point sits: moving a mode that shifts the contact laterally changes
// the penetration by n . (dr/ds) ds, on which the normal force does no work. The budget's gradient
// less those terms (ContactPointMotion, table_geometry_energy_J) is the model's force.
BOOST_AUTO_TEST_CASE(gradient_less_eq38_geometry_terms_is_the_models_force_on_every_wheelset_mode) {
  const simulation::CoupledState s = off();
  simulation::CoupledState tmp = s;
  simulation::Evaluation e;
  model.evaluate(tmp, e);
  const verification::ContactPointMotion motion(model);
  const Eigen::MatrixXd& K = model.stiffness();
  BOOST_TEST((K - K.transpose()).norm() <= 1e-9 * K.norm(), "asymmetry " << (K - K.transpose()).norm() / K.norm());
  const double h = 1e-10, scale = e.qdd.cwiseAbs().maxCoeff();
  auto moved = [&](int m, double dq, double& source) {
    simulation::CoupledState x = s;
    x.q(m) += dq;
    simulation::Evaluation ex;
    model.evaluate(x, ex);
    source = verification::table_geometry_energy_J(e, ex, false) + motion.energy_J(s, e, x, ex);
    const verification::EnergyBudget b = verification::energy_budget(model, x, ex);
    return b.total_J() - b.wheelset_kinetic_J - b.rail_kinetic_J - b.sleeper_kinetic_J;
  };
  int checked = 0;
  for (int m = 0; m < model.wheelset_modes(); ++m) {
    const double force = e.qdd(m);
    if (std::abs(force) < 1e-3 * scale) continue;
    double source_plus = 0.0, source_minus = 0.0;
    const double V_plus = moved(m, h, source_plus), V_minus = moved(m, -h, source_minus);
    const double gradient = (V_plus - V_minus - (source_plus - source_minus)) / (2.0 * h);
    BOOST_TEST(std::abs(gradient + force) <= 1e-4 * scale, "mode " << m << ": dV/dq " << gradient << ", force " << force);
    ++checked;
  }
  BOOST_TEST(checked > 0);
}

BOOST_AUTO_TEST_SUITE_END()

struct MaterialPointsFixture : Fixture {
  MaterialPointsFixture() : Fixture(false, contact::PenetrationIncrement::material_points) {}
};

// With [contact] penetration = "material_points" eq. (38)'s increments are the material's
// displacement at the current points, the work-conjugate of the force applied there, and the
// table's slope force (contact::table_slope_force_N) does the work of the table's delta and C
// changes: the budget's gradient itself is the model's force, nothing removed. The paper's form,
// on the same modes, less the table's terms but not the ContactPointMotion term, is not (the check
// can tell the two apart).
BOOST_FIXTURE_TEST_SUITE(energy_budget_material_points, MaterialPointsFixture)

BOOST_AUTO_TEST_CASE(gradient_of_the_budget_is_the_models_force_on_every_wheelset_mode) {
  const simulation::Scenario paper_scenario = conservative_scenario(false, contact::PenetrationIncrement::paper);
  const simulation::CoupledModel paper = simulation::CoupledModel::build(paper_scenario, cache_dir());
  const double h = 1e-10;
  // The largest |dV/dq + Q| / scale over the modes, without removing any contact-point travel.
  auto worst_mismatch = [&](const simulation::CoupledModel& m, const simulation::CoupledState& s, int& checked) {
    const bool slopes_balanced = m.scenario().contact.penetration == contact::PenetrationIncrement::material_points;
    simulation::CoupledState tmp = s;
    simulation::Evaluation e;
    m.evaluate(tmp, e);
    const double scale = e.qdd.cwiseAbs().maxCoeff();
    auto moved = [&](int mode, double dq, double& source) {
      simulation::CoupledState x = s;
      x.q(mode) += dq;
      simulation::Evaluation ex;
      m.evaluate(x, ex);
      source = verification::table_geometry_energy_J(e, ex, slopes_balanced);
      const verification::EnergyBudget b = verification::energy_budget(m, x, ex);
      return b.total_J() - b.wheelset_kinetic_J - b.rail_kinetic_J - b.sleeper_kinetic_J;
    };
    double worst = 0.0;
    checked = 0;
    for (int mode = 0; mode < m.wheelset_modes(); ++mode) {
      const double force = e.qdd(mode);
      if (std::abs(force) < 1e-3 * scale) continue;
      double source_plus = 0.0, source_minus = 0.0;
      const double V_plus = moved(mode, h, source_plus), V_minus = moved(mode, -h, source_minus);
      const double gradient = (V_plus - V_minus - (source_plus - source_minus)) / (2.0 * h);
      worst = std::max(worst, std::abs(gradient + force) / scale);
      ++checked;
    }
    return worst;
  };
  int checked = 0, checked_paper = 0;
  const double material_worst = worst_mismatch(model, off(), checked);
  simulation::CoupledState paper_off = simulation::solve_steady_state(paper).state;
  paper_off.q += 2e-6 * paper.wheelset().tensors().translation.col(2);
  for (int j = 0; j < 2; ++j) paper_off.track.q[j] *= 1.01;
  paper_off.track.sleeper *= 0.99;
  simulation::Evaluation e;
  paper.evaluate(paper_off, e);
  const double paper_worst = worst_mismatch(paper, paper_off, checked_paper);
  BOOST_TEST(checked > 0);
  BOOST_TEST(checked_paper > 0);  // the slope force loads a mode or two the paper's form leaves below the threshold
  BOOST_TEST(material_worst <= 1e-4, "material_points: worst |dV/dq + Q| / max |Q| " << material_worst);
  BOOST_TEST(paper_worst > 1e-3, "paper: worst |dV/dq + Q| / max |Q| " << paper_worst);
}

BOOST_AUTO_TEST_CASE(a_state_without_the_last_configuration_is_refused) {
  // A state that this model never evaluated (here: started, but from a model with the paper's
  // form, which keeps no previous configuration) cannot take material increments.
  simulation::CoupledState s = steady.state;
  s.previous_configuration = {};
  s.penetration_started = true;
  simulation::Evaluation e;
  BOOST_CHECK_THROW(model.evaluate(s, e), std::logic_error);
}

BOOST_AUTO_TEST_SUITE_END()

// The pieces of the linear-limit closed form: the Hertz term is 1/k_H with k_H = dN/dp at the
// steady load, and the receptances are consistently signed (e^{+i omega t}: a spring positive,
// a mass negative).
BOOST_FIXTURE_TEST_SUITE(receptance_coupling, Fixture)

BOOST_AUTO_TEST_CASE(hertz_term_is_the_linearised_spring_at_the_steady_load) {
  const verification::LinearContactCoupling c(model, steady.evaluation, 0.0);
  const auto& w = steady.evaluation.wheels[0];
  BOOST_TEST_REQUIRE(c.points() >= 1);
  // dN/dp of N = C p^(3/2) at the steady penetration of the first point in contact.
  int slot = 0;
  while (!w.forces.points[slot].in_contact) ++slot;
  const auto& p = w.geometry.points[slot];
  const double pen = std::pow(w.forces.points[slot].normal_N / p.hertz_C, 2.0 / 3.0);
  BOOST_TEST(c.hertz_stiffness_N_per_m()(0) == 1.5 * p.hertz_C * std::sqrt(pen), boost::test_tools::tolerance(1e-9));
  const verification::ContactReceptances r = c.at(50.0);
  // Below every resonance of the track and of the contact, the track and the contact are
  // springs (positive real receptance); the wheelset on its soft suspension is a mass above its
  // suspension frequency (negative real receptance).
  BOOST_TEST(r.rail_m_per_N(0, 0).real() > 0.0);
  BOOST_TEST(r.contact_m_per_N(0, 0).real() > 0.0);
  BOOST_TEST(r.wheel_m_per_N(0, 0).real() < 0.0);
  // Reciprocity of the symmetric parts (Maxwell-Betti): the rail's and contact's matrices are
  // symmetric.
  BOOST_TEST(std::abs(r.rail_m_per_N(0, r.rail_m_per_N.cols() - 1) - r.rail_m_per_N(r.rail_m_per_N.rows() - 1, 0)) <=
             1e-9 * std::abs(r.rail_m_per_N(0, 0)));
}

BOOST_AUTO_TEST_SUITE_END()
