#define BOOST_TEST_MODULE vehicle
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <cmath>

#include "model/contact/contact_forces.hpp"
#include "model/contact/contact_table.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/vehicle_boundary.hpp"
#include "model/vehicle/steady_curving.hpp"

using namespace railvv;
using geometry::Side;

namespace {

struct PaperVehicle {
  contact::ContactOptions contact;
  contact::ContactTable table;
  contact::ContactForceModel forces;
  vehicle::VehicleModel model;
  PaperVehicle()
      : contact(options()), table(contact::ContactTable::build(contact)), forces(contact),
        model(vehicle::VehicleOptions{}, table, forces, contact) {}
  static contact::ContactOptions options() {
    contact::ContactOptions o;
    o.kalker_table_file = test::kalker_table_file();
    o.friction = 0.35;
    return o;
  }
  static vehicle::CurvingConditions paper_curve() {
    return {150.0 / 3.6, 1.0 / 1000.0, std::asin(0.150 / 1.5)};
  }
};

const PaperVehicle& paper() {
  static const PaperVehicle v;
  return v;
}

}  // namespace

const vehicle::SteadyCurving& paper_solution() {
  static const vehicle::SteadyCurving s = vehicle::solve_steady_curving(paper().model, PaperVehicle::paper_curve());
  return s;
}

BOOST_AUTO_TEST_CASE(paper_curve_is_an_equilibrium_of_every_body) {
  const vehicle::SteadyCurving& s = paper_solution();
  BOOST_TEST(s.max_residual_N < 1e-3);
  for (double r : s.state.residual) BOOST_TEST(std::abs(r) * 1e3 < 1e-3);
  // The leading wheelset against the outer rail: lateral forces that widen the gauge (Section 5.1).
  const vehicle::WheelsetCurving& w1 = s.state.wheelsets[0];
  BOOST_TEST(w1.lateral_m > 0.0);
  BOOST_TEST(w1.wheels[0].forces.lateral_N > 0.0);
  BOOST_TEST(w1.wheels[1].forces.lateral_N < 0.0);
  BOOST_TEST(w1.wheels[0].forces.vertical_N > w1.wheels[1].forces.vertical_N);
  // A trailed car's wheelsets roll free on their journals: no torque about the axle, the force
  // along each wheel's heading (turned by the angle of attack psi) times its radius summed. The
  // bound: the terms of second order in the axle's turn left out here (psi^2, psi roll: 1e-6).
  for (const vehicle::WheelsetCurving& w : s.state.wheelsets) {
    double torque = 0.0, scale = 0.0;
    for (const vehicle::WheelCurving& wheel : w.wheels) {
      for (int i = 0; i < contact::kMaxContactPoints; ++i) {
        const Eigen::Vector3d& F = wheel.forces.points[i].on_wheel_N;
        const double t = (F.x() + w.angle_of_attack_rad * F.y()) * wheel.geometry.points[i].rolling_radius_m;
        torque += t;
        scale += std::abs(t);
      }
    }
    BOOST_TEST(std::abs(torque) < 1e-5 * scale);
  }
}

BOOST_AUTO_TEST_CASE(tangent_track_carries_no_lateral_force_and_no_yaw) {
  vehicle::CurvingConditions c = PaperVehicle::paper_curve();
  c.curvature_1_per_m = 0.0;
  c.cant_angle_rad = 0.0;
  const vehicle::SteadyCurving s = vehicle::solve_steady_curving(paper().model, c);
  const double wheel_load = 0.5 * vehicle::VehicleOptions{}.axle_load_N;
  double total_N = 0.0;
  for (const vehicle::WheelsetCurving& w : s.state.wheelsets) {
    BOOST_TEST(std::abs(w.lateral_m) < 1e-9);
    BOOST_TEST(std::abs(w.angle_of_attack_rad) < 1e-9);
    // Each wheel pushes its rail outwards by its normal force's lateral part; the two cancel.
    BOOST_TEST(std::abs(w.wheels[0].forces.lateral_N + w.wheels[1].forces.lateral_N) < 1e-3);
    BOOST_TEST(std::abs(w.wheels[0].forces.vertical_N - w.wheels[1].forces.vertical_N) < 1e-3);
    // S1002 on UIC60 touches in two points at the centred position, of rolling radii 0.1 mm
    // apart: the wheel slips at both, and the opposite creep forces leave a rolling resistance
    // of about 2 N per wheel, whose pitch moment moves a few N between the axles.
    BOOST_TEST(w.wheels[0].points_in_contact == 2);
    BOOST_TEST(std::abs(w.wheels[0].forces.vertical_N - wheel_load) < 5.0);
    total_N += w.wheels[0].forces.vertical_N + w.wheels[1].forces.vertical_N;
    BOOST_TEST(std::abs(w.seats.lateral_N) < 1e-3);
  }
  BOOST_TEST(std::abs(total_N - 4.0 * 2.0 * wheel_load) < 1e-3);
}

BOOST_AUTO_TEST_CASE(the_mirrored_curve_mirrors_every_output) {
  vehicle::CurvingConditions c = PaperVehicle::paper_curve();
  c.curvature_1_per_m = -c.curvature_1_per_m;
  c.cant_angle_rad = -c.cant_angle_rad;
  const vehicle::SteadyCurving m = vehicle::solve_steady_curving(paper().model, c);
  const vehicle::SteadyCurving& s = paper_solution();
  for (int w = 0; w < vehicle::kWheelsets; ++w) {
    const vehicle::WheelsetCurving &a = s.state.wheelsets[w], &b = m.state.wheelsets[w];
    BOOST_TEST(std::abs(a.lateral_m + b.lateral_m) < 1e-8);
    BOOST_TEST(std::abs(a.angle_of_attack_rad + b.angle_of_attack_rad) < 1e-8);
    for (int j = 0; j < 2; ++j) {
      const contact::WheelForces &fa = a.wheels[j].forces, &fb = b.wheels[1 - j].forces;
      BOOST_TEST(std::abs(fa.vertical_N - fb.vertical_N) < 1e-2);
      BOOST_TEST(std::abs(fa.lateral_N + fb.lateral_N) < 1e-2);
      BOOST_TEST(std::abs(fa.longitudinal_N - fb.longitudinal_N) < 1e-2);
    }
  }
}

// Bad input: named errors (deck, key, what is allowed), never a hang or a NaN.
namespace {

simulation::Scenario scenario_of(const std::string& text) {
  return deck::read_scenario(deck::Deck::parse(text, "user.toml"));
}

std::string vehicle_boundary_error(const std::string& text) {
  const simulation::Scenario s = scenario_of(text);
  contact::ContactOptions c = s.contact;
  const contact::ContactTable table = contact::ContactTable::build(c);
  const contact::ContactForceModel forces(c);
  return test::error_of<std::runtime_error>([&] { simulation::vehicle_boundary(s, table, forces); });
}

}  // namespace

BOOST_AUTO_TEST_CASE(bad_vehicle_input_names_the_key) {
  const std::string zero_wheelbase = test::error_of<deck::DeckError>([] { scenario_of("[vehicle]\nhalf_wheelbase_m = 0.0\n"); });
  BOOST_TEST(zero_wheelbase.find("half_wheelbase_m") != std::string::npos, zero_wheelbase);
  BOOST_TEST(zero_wheelbase.find("> 0") != std::string::npos, zero_wheelbase);
  const std::string negative = test::error_of<deck::DeckError>([] { scenario_of("[vehicle]\nsecondary_lateral_stiffness_N_per_m = -1.0\n"); });
  BOOST_TEST(negative.find("secondary_lateral_stiffness_N_per_m") != std::string::npos, negative);
  const std::string primary = test::error_of<deck::DeckError>([] { scenario_of("[primary_suspension]\nlateral_stiffness_N_per_m = -7.1e6\n"); });
  BOOST_TEST(primary.find("lateral_stiffness_N_per_m") != std::string::npos, primary);
  const std::string overlap = test::error_of<deck::DeckError>([] { scenario_of("[vehicle]\nhalf_bogie_distance_m = 1.0\n"); });
  BOOST_TEST(overlap.find("half_wheelbase_m") != std::string::npos, overlap);
  const std::string wheelset = test::error_of<deck::DeckError>([] { scenario_of("[vehicle]\nwheelset = 5\n"); });
  BOOST_TEST(wheelset.find("[1, 4]") != std::string::npos, wheelset);
}

BOOST_AUTO_TEST_CASE(a_boundary_source_that_contradicts_the_deck_is_refused) {
  const std::string numbers = test::error_of<deck::DeckError>([] { scenario_of("[boundary]\nsource = \"vehicle\"\nlateral_N = 100.0\n"); });
  BOOST_TEST(numbers.find("lateral_N") != std::string::npos, numbers);
  const std::string elsewhere = test::error_of<deck::DeckError>([] {
    scenario_of("[curve]\nradius_m = 600.0\ncant_m = 0.1\n[boundary]\nsource = \"table2\"\nouter_vertical_N = 5e4\ninner_vertical_N = 5e4\n"
                "lateral_N = 0.0\nouter_longitudinal_offset_m = 0.0\ninner_longitudinal_offset_m = 0.0\n");
  });
  BOOST_TEST(elsewhere.find("source") != std::string::npos, elsewhere);
  BOOST_TEST(elsewhere.find("R = 1000 m") != std::string::npos, elsewhere);
  BOOST_TEST((scenario_of("").boundary.source == simulation::BoundarySource::vehicle));
  BOOST_TEST((scenario_of("[boundary]\nlateral_N = 1.0\n").boundary.source == simulation::BoundarySource::given));
}

BOOST_AUTO_TEST_CASE(a_curve_the_vehicle_cannot_negotiate_names_the_running_condition) {
  // Far beyond the overturning speed of the paper's curve: a wheel lifts, a flange climbs or no
  // equilibrium is found, and the message says which curve and speed.
  const std::string fast = vehicle_boundary_error("[run]\nspeed_kmh = 320.0\n[curve]\nradius_m = 1000.0\ncant_m = 0.0\n[contact]\nfriction = 0.35\n");
  BOOST_TEST(fast.find("user.toml") != std::string::npos, fast);
  BOOST_TEST(fast.find("speed 320 km/h") != std::string::npos, fast);
  BOOST_TEST(fast.find("radius_m = 1000") != std::string::npos, fast);
  // Tighter than the bogie can steer on S1002 / UIC60 (at 40 m its leading wheelset's inner wheel
  // carries 0.5 kN, flanging at 37 mrad; below 35 m no equilibrium).
  const std::string tight = vehicle_boundary_error("[run]\nspeed_kmh = 40.0\n[curve]\nradius_m = 30.0\ncant_m = 0.0\n");
  BOOST_TEST(tight.find("radius_m = 30") != std::string::npos, tight);
  BOOST_TEST_MESSAGE(fast << "\n" << tight);
}

BOOST_AUTO_TEST_CASE(an_override_of_a_boundary_input_takes_the_vehicle_in_place_of_table2) {
  const std::filesystem::path paper = deck::source_dir() / "validation/cases/paper-curve.toml";
  const simulation::Scenario nominal = deck::read_scenario(deck::Deck::load(paper));
  BOOST_TEST((nominal.boundary.source == simulation::BoundarySource::table2));
  const simulation::Scenario friction = deck::read_scenario(deck::Deck::load(paper, {{"contact.friction", 0.3, "--vary"}}));
  BOOST_TEST((friction.boundary.source == simulation::BoundarySource::vehicle));
  BOOST_TEST(friction.boundary.replaced_table2_because == "contact.friction");
  BOOST_TEST(!friction.boundary.outer_vertical_N.has_value());
  // An input the boundary does not depend on keeps the fit.
  const simulation::Scenario damping = deck::read_scenario(deck::Deck::load(paper, {{"wheelset.modal_damping", 1e-2, "--vary"}}));
  BOOST_TEST((damping.boundary.source == simulation::BoundarySource::table2));
}

BOOST_AUTO_TEST_CASE(material_points_penetration_has_a_steady_curving) {
  // The table's slope force is piecewise constant in y; interpolate_fading blends it, so that the
  // vehicle's equilibrium exists under material_points too (tangent track and the paper's curve).
  contact::ContactOptions o = PaperVehicle::options();
  o.penetration = contact::PenetrationIncrement::material_points;
  const contact::ContactTable table = contact::ContactTable::build(o);
  const contact::ContactForceModel forces(o);
  const vehicle::VehicleModel model(vehicle::VehicleOptions{}, table, forces, o);
  const vehicle::SteadyCurving s = vehicle::solve_steady_curving(model, PaperVehicle::paper_curve());
  BOOST_TEST(s.max_residual_N < 1e-3);
  // The slope force moves wheelset 1's forces by little against the paper reading.
  const vehicle::WheelsetCurving& w = s.state.wheelsets[0];
  const vehicle::WheelsetCurving& p = paper_solution().state.wheelsets[0];
  BOOST_TEST(std::abs(w.wheels[0].forces.vertical_N - p.wheels[0].forces.vertical_N) < 0.02 * p.wheels[0].forces.vertical_N);
}
