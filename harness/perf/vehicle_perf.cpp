// `railvv perf --only 'vehicle/*'`: one steady-curving solve of the rigid vehicle
// (model/vehicle/steady_curving.hpp) on the paper's running condition, the scenario of
// validation/cases/paper-curve.toml (R 1000 m, cant 150 mm, 150 km/h, friction 0.35); target
// <= 1 s on one core. The contact table is built once, outside the timing: the flexible model
// builds the same table and shares it.
#include "harness/perf.hpp"
#include "model/contact/contact_forces.hpp"
#include "model/contact/contact_table.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/vehicle_boundary.hpp"
#include "model/vehicle/steady_curving.hpp"

namespace railvv::harness {

void add_vehicle_perf(PerfRegistry& registry) {
  registry.add({"vehicle/steady-curving",
                "Steady curving of the rigid vehicle, paper's curve case (R 1000 m, cant 150 mm, 150 km/h, friction 0.35), "
                "table build excluded",
                [](const PerfContext& ctx) {
                  const simulation::Scenario s =
                      deck::read_scenario(deck::Deck::load(ctx.source_dir / "validation/cases/paper-curve.toml"));
                  const contact::ContactTable table = contact::ContactTable::build(s.contact);
                  const contact::ContactForceModel forces(s.contact);
                  const vehicle::VehicleModel model(s.vehicle, table, forces, s.contact);
                  vehicle::SteadyCurving curving;
                  const double t = time_best_of(3, [&] {
                    curving = vehicle::solve_steady_curving(model, simulation::curving_conditions(s));
                  });
                  PerfResult r;
                  r.figures.push_back({"one solve", t, "s", "<= 1 s", t <= 1.0});
                  r.figures.push_back({"continuation steps", static_cast<double>(curving.continuation_steps), "", "", std::nullopt});
                  r.figures.push_back({"Levenberg-Marquardt iterations", static_cast<double>(curving.iterations), "", "", std::nullopt});
                  r.figures.push_back({"time per iteration", t / curving.iterations * 1e3, "ms", "", std::nullopt});
                  r.notes.push_back(vehicle::SteadyCurvingOptions{}.summary());
                  return r;
                }});
}

}  // namespace railvv::harness
