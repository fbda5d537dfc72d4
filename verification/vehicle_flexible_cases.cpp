// Verification of [boundary] source = "vehicle" (model/simulation/vehicle_boundary.hpp): the
// single flexible wheelset on its flexible track, driven at its seats by the rigid vehicle's steady
// curving, reproduces the contact forces the vehicle computed on that wheelset, as the paper's
// Table 2 compares its rigid multi-body run with its single flexible wheelset (Section 2.2).
// The two differ by construction in what the single wheelset adds: the track's flexibility (the
// vehicle's rails are rigid), the wheelset's own elasticity, and the table's interpolation (the
// vehicle fades points that appear or vanish within a table interval, ContactTable::
// interpolate_fading); the rigid wheelset on the same track is reported beside it to separate the
// wheelset's share.
#include "bench/case.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/deck/scenario_deck.hpp"
#include "model/simulation/coupled_model.hpp"
#include "model/simulation/steady_state.hpp"
#include "model/vehicle/steady_curving.hpp"

namespace railvv::verification {

using geometry::Side;

namespace {

constexpr const char* kPaperCurveDeck = "validation/cases/paper-curve.toml";

// The running conditions compared: the paper's; a tighter curve at 100 km/h, the leading wheelset
// on its outer flange root (no curve of this profile pair puts it on the flange itself: the
// contact table jumps from 0.62 to 1.22 rad within one 50 um interval at y = 6.25 mm, where the
// vehicle's wheelset stops); and a wide curve with cant excess, on the treads.
struct RunningCondition {
  const char* name;
  double radius_m;
  double cant_m;
  double speed_kmh;
};
constexpr std::array<RunningCondition, 3> kConditions = {{
    {"paper", 1000.0, 0.150, 150.0},
    {"tight", 600.0, 0.100, 100.0},
    {"wide", 3000.0, 0.150, 100.0},
}};

// paper-curve.toml as the context reads it (wheelset, track, contact, friction), at `condition`, with
// the boundary that `[boundary] source = "vehicle"` without numbers reads. Deck overrides set keys
// but cannot remove the deck's calibrated numbers (nor may a source = "table2" deck leave the
// paper's running condition), so the running condition and the boundary are set here.
simulation::Scenario vehicle_driven(const harness::CaseContext& ctx, const RunningCondition& condition, bool rigid) {
  simulation::Scenario s = deck::read_scenario(ctx.load_deck(kPaperCurveDeck));
  s.curve.radius_m = condition.radius_m;
  s.curve.cant_m = condition.cant_m;
  s.run.speed_m_s = condition.speed_kmh / 3.6;
  s.boundary = simulation::BoundaryConditions{};
  s.boundary.source = simulation::BoundarySource::vehicle;
  s.wheelset.rigid = rigid;
  return s;
}

// The single wheelset's steady state under the vehicle's boundary, with the vehicle's curving it
// came from; no steady state where Newton finds none (`failure` says why).
struct DrivenRun {
  std::optional<simulation::SteadyState> steady;
  std::optional<vehicle::SteadyCurving> curving;
  int wheelset = 1;  // the vehicle's wheelset whose seats drive the single one ([vehicle] wheelset)
  std::string failure;

  const vehicle::WheelsetCurving& driving() const { return curving->state.wheelsets[wheelset - 1]; }
};

DrivenRun run_driven(const harness::CaseContext& ctx, const RunningCondition& condition, bool rigid) {
  const simulation::CoupledModel model = simulation::CoupledModel::build(vehicle_driven(ctx, condition, rigid), ctx.cache_dir);
  DrivenRun r;
  r.curving = *model.vehicle_curving();
  r.wheelset = model.scenario().vehicle.wheelset;
  try {
    r.steady = simulation::solve_steady_state(model);
  } catch (const simulation::SteadyStateError& e) {
    r.failure = e.what();
  }
  return r;
}

// The three forces of the wheel on the rail, by name.
std::array<std::pair<const char*, double>, 3> components(const contact::WheelForces& f) {
  return {{{"vertical", f.vertical_N}, {"lateral", f.lateral_N}, {"longitudinal", f.longitudinal_N}}};
}

double difference_rel(double single, double vehicle) { return (single - vehicle) / std::abs(vehicle); }

harness::Outcome flexible_agreement(const harness::CaseContext& ctx) {
  harness::Outcome out;
  harness::Table table{"forces",
                       "Contact forces of the wheel on the rail [kN]: the vehicle's wheelset and the single wheelset it drives",
                       {"curve", "wheel", "force", "vehicle", "flexible wheelset", "difference [%]", "rigid wheelset", "difference [%]"},
                       {}};
  for (std::size_t k = 0; k < kConditions.size(); ++k) {
    const RunningCondition& condition = kConditions[k];
    const DrivenRun flexible = run_driven(ctx, condition, false);
    const DrivenRun rigid = run_driven(ctx, condition, true);
    const vehicle::WheelsetCurving& driving = flexible.driving();
    const std::string name(condition.name);
    out.measure(name + "_steady_state_found", flexible.steady ? 1.0 : 0.0);
    for (Side side : geometry::kSides) {
      const int j = geometry::index(side);
      const std::string prefix = name + "_" + geometry::name(side) + "_";
      const auto vehicle_forces = components(driving.wheels[j].forces);
      for (std::size_t c = 0; c < vehicle_forces.size(); ++c) {
        const auto& [component, vehicle_N] = vehicle_forces[c];
        std::vector<std::string> row{name, geometry::name(side), component, std::to_string(1e-3 * vehicle_N)};
        for (const DrivenRun* run : {&flexible, &rigid}) {
          if (!run->steady) {
            row.insert(row.end(), {"no steady state", "-"});
            continue;
          }
          const double single_N = components(run->steady->evaluation.wheels[j].forces)[c].second;
          const double d = difference_rel(single_N, vehicle_N);
          if (run == &flexible) {
            out.measure(prefix + component + "_difference_rel", d);
          } else {
            out.report(prefix + component + "_rigid_difference_rel", d, "-");
          }
          row.insert(row.end(), {std::to_string(1e-3 * single_N), std::to_string(100.0 * d)});
        }
        table.rows.push_back(std::move(row));
      }
      out.report(prefix + "vehicle_contact_angle_rad", driving.wheels[j].largest_contact_angle_rad, "rad");
      out.report(prefix + "vehicle_flange_contact", driving.wheels[j].flange_contact ? 1.0 : 0.0, "-");
    }
    out.report(name + "_vehicle_lateral_m", driving.lateral_m, "m");
    out.note(name + ": " + flexible.curving->summary());
    for (const DrivenRun* run : {&flexible, &rigid}) {
      const std::string which = name + (run == &flexible ? ", flexible wheelset: " : ", rigid wheelset: ");
      out.note(which + (run->steady ? run->steady->summary() : run->failure));
    }
    ctx.progress(double(k + 1) / kConditions.size());
  }
  out.add_table(std::move(table));
  return out;
}

}  // namespace

harness::CaseTable vehicle_flexible_cases() {
  return {
      {"verification/vehicle/flexible-agreement",
       "The flexible wheelset driven by the vehicle's steady curving reproduces the vehicle's contact forces on it (Table 2's comparison)",
       false, flexible_agreement,
       {kPaperCurveDeck}},
  };
}

}  // namespace railvv::verification
