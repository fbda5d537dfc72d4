// Validation of the rigid vehicle's steady curving (model/vehicle/,
// docs/modelling.md#the-vehicles-steady-curving) against the rigid multi-body column of Table 2: the
// low-frequency run of the whole car that the paper's Section 2.2 takes the single wheelset's
// boundary from (ADTreS there, this project's seven rigid bodies here), on the paper's curve
// (validation/cases/paper-curve.toml).
// The car's data beyond Table 1 are unpublished: their readings are rows of
// references/validation/input_ranges.csv, and the band over them says whether they can explain
// what the nominal reading misses.
#include "bench/case.hpp"

#include <cmath>
#include <string>

#include "model/contact/contact_forces.hpp"
#include "model/contact/contact_table.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/vehicle_boundary.hpp"
#include "model/vehicle/steady_curving.hpp"
#include "validation/bands.hpp"

namespace railvv::validation {

using geometry::Side;

namespace {

constexpr const char* kPaperCurveDeck = "validation/cases/paper-curve.toml";

// Hypercube points: each is one contact table and one continuation of Ceres solves; 32 over the
// twelve inputs keep the case's share of the bench's 10 minutes on two cores small beside the
// one-at-a-time sweep, which alone names the dominant input.
constexpr int kLhsPoints = 32;

// The paper's car as `ctx` reads paper-curve.toml, through the flexible model's own contact table
// and creep force model (the deck's [contact]), as CoupledModel::build builds it for [boundary]
// source = "vehicle"; built in place (the model refers to the table and forces beside it).
struct PaperCar {
  simulation::Scenario scenario;
  contact::ContactTable table;
  contact::ContactForceModel forces;
  vehicle::VehicleModel model;
  explicit PaperCar(const harness::CaseContext& ctx)
      : scenario(deck::read_scenario(ctx.load_deck(kPaperCurveDeck))),
        table(contact::ContactTable::build(scenario.contact)),
        forces(scenario.contact),
        model(scenario.vehicle, table, forces, scenario.contact) {}
  PaperCar(const PaperCar&) = delete;
  PaperCar& operator=(const PaperCar&) = delete;

  // Its steady curving on the paper's curve.
  vehicle::SteadyCurving on_paper_curve() const {
    return vehicle::solve_steady_curving(model, simulation::curving_conditions(scenario));
  }
};

const vehicle::WheelCurving& wheel(const vehicle::SteadyCurving& c, Side side) {
  return c.state.wheelsets[0].wheels[geometry::index(side)];
}

// Table 2's six forces of the leading wheelset of the front bogie (the vehicle's wheelset 1), the
// wheel on the rail (docs/conventions.md#reported-contact-forces).
uncertainty::Quantities table2_claims(const vehicle::SteadyCurving& c) {
  uncertainty::Quantities q;
  for (Side side : geometry::kSides) {
    const contact::WheelForces& f = wheel(c, side).forces;
    const std::string name(geometry::name(side));
    q[name + "_vertical_N"] = f.vertical_N;
    q[name + "_lateral_N"] = f.lateral_N;
    q[name + "_longitudinal_N"] = f.longitudinal_N;
  }
  return q;
}

// The wheel's longitudinal force on the rail times the rolling radius, summed over its points:
// its F R about the axle.
double longitudinal_moment_Nm(const vehicle::WheelCurving& w) {
  double m = 0.0;
  for (int i = 0; i < contact::kMaxContactPoints; ++i) {
    if (w.forces.points[i].in_contact) m -= w.forces.points[i].on_wheel_N.x() * w.geometry.points[i].rolling_radius_m;
  }
  return m;
}

// What one axle presses into the canted track plane in steady curving: its static load turned by
// the cant plus the centrifugal force's part along Z_T. No [vehicle] input changes it (the axle
// load is Table 1's), only a pitch of the car would move load between the axles.
double axle_vertical_closed_form_N(const simulation::Scenario& s) {
  const double phi = s.cant_angle_rad(), g = 9.81;
  const double a = s.run.speed_m_s * s.run.speed_m_s / *s.curve.radius_m;
  return s.wheelset.axle_load_N * (std::cos(phi) + a / g * std::sin(phi));
}

// The classic curving diagram of the paper's car: every wheelset's angle of attack against 1/R
// from 10 km to 300 m at the paper's cant (150 mm), each radius at the speed that keeps the
// paper's curve's lateral acceleration in the track plane (0.75 m/s^2: 150 km/h on 1000 m), so
// that the diagram is the curve's geometry at one cant deficiency. A radius without equilibrium
// is left out and noted.
harness::Figure curving_diagram(const PaperCar& car, harness::Outcome& out) {
  const vehicle::VehicleModel& model = car.model;
  const vehicle::CurvingConditions nominal = simulation::curving_conditions(car.scenario);
  const double g = model.gravity_m_s2(), phi = nominal.cant_angle_rad;
  const double deficiency_m_s2 = nominal.speed_m_s * nominal.speed_m_s * nominal.curvature_1_per_m * std::cos(phi) - g * std::sin(phi);
  harness::Figure f{"curving_diagram",
                    "The paper's car at 150 mm cant and the paper's cant deficiency: angle of attack of each wheelset",
                    "curvature 1/R [1/m]", "angle of attack [mrad]", harness::Figure::Axes::linear, {}, {}};
  for (int w = 1; w <= vehicle::kWheelsets; ++w) {
    f.series.push_back({"wheelset " + std::to_string(w), {}, {}, harness::Series::Style::linespoints});
  }
  constexpr int kRadii = 12;
  const double k_min = 1.0 / 10000.0, k_max = 1.0 / 300.0;
  for (int i = 0; i < kRadii; ++i) {
    const double kappa = k_min + (k_max - k_min) * i / (kRadii - 1);
    const vehicle::CurvingConditions c{std::sqrt((deficiency_m_s2 + g * std::sin(phi)) / (kappa * std::cos(phi))), kappa, phi};
    try {
      const vehicle::SteadyCurving s = vehicle::solve_steady_curving(model, c);
      for (int w = 0; w < vehicle::kWheelsets; ++w) {
        f.series[w].x.push_back(kappa);
        f.series[w].y.push_back(1e3 * s.state.wheelsets[w].angle_of_attack_rad);
      }
    } catch (const vehicle::CurvingError& e) {
      out.note(std::string("curving diagram: ") + e.what());
    }
  }
  return f;
}

harness::Outcome table2_rigid(const harness::CaseContext& ctx) {
  const PaperCar car(ctx);
  const vehicle::SteadyCurving c = car.on_paper_curve();
  harness::Outcome out;
  for (const auto& [q, v] : table2_claims(c)) out.measure(q, v);

  const vehicle::WheelCurving &outer = wheel(c, Side::outer), &inner = wheel(c, Side::inner);
  // The calibration case's longitudinal pair (validation/coupled/calibration), here where nothing
  // is fitted: a trailed wheelset spins free on its journals, so the pair's moments about the axle
  // cancel (up to the angle of attack's share of the lateral forces) and not the forces, which
  // differ by the rolling radii's ratio at the flange-root contact.
  out.report("longitudinal_pair_sum_N", outer.forces.longitudinal_N + inner.forces.longitudinal_N, "N");
  out.report("longitudinal_pair_moment_Nm", longitudinal_moment_Nm(outer) + longitudinal_moment_Nm(inner), "N m");
  out.report("vertical_sum_N", outer.forces.vertical_N + inner.forces.vertical_N, "N");
  out.report("vertical_sum_closed_form_N", axle_vertical_closed_form_N(car.scenario), "N");
  out.report("lateral_sum_N", outer.forces.lateral_N + inner.forces.lateral_N, "N");
  out.report("wheelset1_lateral_m", c.state.wheelsets[0].lateral_m, "m");
  // The paper's angle of attack is minus ours (calibration.csv's header: its Y_T points inwards).
  out.report("wheelset1_angle_of_attack_paper_sign_rad", -c.state.wheelsets[0].angle_of_attack_rad, "rad");
  out.report("outer_contact_angle_rad", outer.largest_contact_angle_rad, "rad");
  out.report("outer_flange_contact", outer.flange_contact ? 1.0 : 0.0, "-");
  // No anti-roll bar: the carbody rolls on the secondary springs' vertical stiffness alone, and
  // its centre of mass moves outwards with the roll.
  out.report("carbody_roll_rad", c.state.bodies[0].rotation_rad.x(), "rad");
  out.report("carbody_lateral_m", c.state.bodies[0].translation_m.y(), "m");
  out.report("max_residual_N", c.max_residual_N, "N");
  out.note(c.summary());
  out.note(car.scenario.vehicle.summary());
  out.add_figure(curving_diagram(car, out));
  validation::add_bands(out, ctx,
                        {"validation/vehicle/table2-rigid",
                         {"outer_vertical_N", "inner_vertical_N", "outer_lateral_N", "inner_lateral_N", "outer_longitudinal_N",
                          "inner_longitudinal_N"},
                         kLhsPoints, {}},
                        [](const harness::CaseContext& point) { return table2_claims(PaperCar(point).on_paper_curve()); });
  return out;
}

}  // namespace

harness::CaseTable vehicle_cases() {
  return {
      {"validation/vehicle/table2-rigid",
       "The rigid vehicle's steady curving against Table 2's rigid multi-body column (leading wheelset, paper's curve)",
       false, table2_rigid,
       {kPaperCurveDeck}},
  };
}

}  // namespace railvv::validation
