// `railvv simulate DECK.toml --out DIR`: one coupled run of the deck, from its steady state
// (steady_state.hpp), written as
// DIR/signals.csv (units in the header) with the contact-force figures of the paper's Figs 10-13
// (DIR/vertical_force.png|svg, lateral_force, longitudinal_force) and DIR/summary.txt.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "harness/commands.hpp"
#include "harness/progress.hpp"
#include "model/deck/deck.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/input_error.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"
#include "model/simulation/work_estimate.hpp"
#include "reports/plot.hpp"

namespace railvv::harness {

namespace {

Figure force_figure(const simulation::Signals& s, const std::string& component, const std::string& title) {
  Figure f;
  f.name = component + "_force";
  f.title = title;
  f.x_label = "t [s]";
  f.y_label = component + " contact force on the rail [kN]";
  for (const char* wheel : {"outer", "inner"}) {
    Series series;
    series.label = std::string(wheel) + " wheel";
    series.x = s.time_s();
    for (double v : s[std::string(wheel) + "_" + component + "_N"]) series.y.push_back(v * 1e-3);
    f.series.push_back(std::move(series));
  }
  return f;
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("simulate", "Run the coupled wheelset-track simulation of a deck");
  auto deck_file = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  cmd->add_option("deck", *deck_file, "Run deck (TOML)")->required();
  cmd->add_option("--out", *out_dir, "Output directory")->required();
  cmd->callback([deck_file, out_dir] {
    const simulation::Scenario scenario = deck::read_scenario(deck::Deck::load(*deck_file));
    try {  // the rail's own check of its cut-off names the [track] key, not the deck
      announce_work(simulation::estimate_run(scenario), *deck_file);
    } catch (const std::invalid_argument& e) {
      throw InputError(*deck_file + ": " + e.what());
    }
    const std::filesystem::path out(*out_dir);
    std::filesystem::create_directories(out);
    const auto cache = deck::source_dir() / "build" / "cache";
    const simulation::CoupledModel model = simulation::CoupledModel::build(
        scenario, cache, [](const std::string& w) { std::cerr << "railvv: warning: " << w << "\n"; });
    const simulation::SteadyState steady = simulation::solve_steady_state(model);
    std::cout << steady.summary() << "\n";
    const double step_s = simulation::run_time_step_s(model);
    std::cerr << "railvv: the run: " << static_cast<long>(std::ceil(scenario.run.duration_s / step_s)) << " steps of "
              << step_s * 1e6 << " us\n";
    simulation::SimulationResult result;
    {
      Progress progress(1, ProgressOptions::for_stderr());
      progress.started("simulate");
      result = simulation::simulate(model, steady.state, {}, [&](double f) { progress.advanced("simulate", f); });
      progress.finished("simulate", "done");
    }
    result.signals.write_csv(out / "signals.csv");
    const std::string where = scenario.curve.tangent() ? "tangent track" : "curve R " + std::to_string(*scenario.curve.radius_m) + " m";
    reports::plot_figure(force_figure(result.signals, "vertical", "Vertical contact forces, " + where), out);
    reports::plot_figure(force_figure(result.signals, "lateral", "Lateral contact forces, " + where), out);
    reports::plot_figure(force_figure(result.signals, "longitudinal", "Longitudinal contact forces, " + where), out);
    std::ostringstream summary;
    summary << scenario.summary() << model.summary() << "\n" << steady.summary() << "\n" << result.summary() << "\n";
    io::write_file_atomically(out / "summary.txt", summary.str());
    std::cout << result.summary() << "\nwrote " << (out / "signals.csv").string() << "\n";
  });
}

}  // namespace railvv::harness
