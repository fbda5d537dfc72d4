// `railvv calibrate <what>`: calibrated decks. Each kind of calibration is one sub-subcommand:
//   railvv calibrate track DECK.toml --data measured.csv [--data decay.csv] --out fitted.toml
//                          [--figures DIR]
// fits the [calibration] choice of [track] parameters to measured receptances and/or track decay
// rates (docs/deck-reference.md#calibration) and writes DECK with the fitted values.
//   railvv calibrate boundary DECK.toml --out calibrated.toml [--targets CHECKS.csv]
// solves for the [boundary] forces of Section 2.2 with Ceres so that the steady state meets five
// contact-force targets (default: Table 2's rigid multi-body column,
// references/validation/coupled/calibration.csv) and writes DECK with [boundary] filled.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "calibration/boundary_targets.hpp"
#include "calibration/track_calibration_figures.hpp"
#include "harness/commands.hpp"
#include "harness/exit_codes.hpp"
#include "model/calibration/track_calibration.hpp"
#include "model/deck/calibration_deck.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/input_error.hpp"
#include "reports/plot.hpp"

namespace railvv::harness {

namespace {

struct TrackArgs {
  std::string deck;
  std::vector<std::string> data;
  std::string out;
  std::string figures;  // folder for the convergence and fit figures; empty: none
};

calibration::MeasuredData read_measured(const std::vector<std::string>& files,
                                        const calibration::FrequencyLimits& limits) {
  calibration::MeasuredData data;
  for (const auto& f : files) {
    if (calibration::measured_data_kind(f) == calibration::MeasuredDataKind::receptance) {
      if (data.receptance) throw UsageError("--data " + f + ": a second receptance file (give one, with all positions)");
      data.receptance = calibration::read_receptance_csv(f, limits);
    } else {
      if (data.decay) throw UsageError("--data " + f + ": a second decay-rate file (give one, with all directions)");
      data.decay = calibration::read_decay_csv(f, limits);
    }
  }
  return data;
}

void run_track(const TrackArgs& a) {
  const deck::Deck d = deck::Deck::load(a.deck);
  calibration::ModelInputs inputs = [&] {
    try {
      return deck::read_model_inputs(d.root());
    } catch (const std::invalid_argument& e) {
      throw InputError(a.deck + ": " + e.what());
    }
  }();
  const calibration::CalibrationOptions options = deck::read_calibration(d.root(), inputs.track);
  calibration::MeasuredData data = read_measured(a.data, {inputs.track.max_frequency_Hz});
  const calibration::TrackObjective objective(std::move(data), std::move(inputs), options.objective);
  std::cout << "calibrating " << options.parameters.size() << " track parameters on "
            << objective.point_count() << " data points (" << objective.residual_count()
            << " residuals): " << calibration::nlopt_name(options.global) << " then "
            << calibration::nlopt_name(options.local) << "\n";
  const calibration::CalibrationResult r = [&] {
    try {
      return calibration::calibrate_track(objective, options);
    } catch (const std::invalid_argument& e) {
      throw InputError(a.deck + ": " + e.what());
    }
  }();
  std::cout << r.summary() << "\n";
  std::ostringstream header;
  header << "# railvv calibrate track " << a.deck << " --data";
  for (const auto& f : a.data) header << " " << f;
  header << "\n# rms log misfit " << r.start_misfit << " at the start -> " << r.misfit
         << " fitted; fitted:";
  for (const auto& p : r.identifiability.parameters)
    header << " " << calibration::info(p.id).deck_key << " (" << p.verdict << ")";
  header << "\n";
  io::write_file_atomically(a.out, deck::fitted_deck_text(d.file(), r.fitted, r.fitted_ids(), header.str()));
  std::cout << "wrote " << a.out << "\n";
  if (a.figures.empty()) return;
  std::filesystem::create_directories(a.figures);
  for (const auto& fig : calibration_cases::calibration_figures(objective, r))
    std::cout << "wrote " << reports::plot_figure(fig, a.figures).front().string() << "\n";
}

struct BoundaryArgs {
  std::string deck;
  std::string out;
  std::string targets;
};

void run_boundary(const BoundaryArgs& a) {
  // --targets, else the deck's [boundary.targets], else Table 2's rigid multi-body column.
  const deck::Deck input = deck::Deck::load(a.deck);
  const simulation::Scenario scenario = deck::read_scenario(input);
  const auto chosen = deck::read_boundary_targets(input.root());
  const std::filesystem::path targets_file =
      a.targets.empty() ? deck::source_dir() / "references/validation/coupled/calibration.csv" : std::filesystem::path(a.targets);
  const calibration::BoundaryTargets targets = !a.targets.empty() || chosen.empty()
                                                   ? calibration_cases::boundary_targets_from(targets_file)
                                                   : calibration::BoundaryTargets::from(chosen);
  const std::string targets_source = !a.targets.empty() || chosen.empty() ? targets_file.string() : a.deck + " [boundary.targets]";
  const simulation::CoupledModel model = simulation::CoupledModel::build(
      scenario, deck::source_dir() / "build" / "cache", [](const std::string& w) { std::cerr << "railvv: warning: " << w << "\n"; });
  std::cout << targets.summary() << "\n";
  const calibration::BoundaryCalibration c = calibration::calibrate_boundary(model, targets);
  std::cout << c.summary() << "\n";
  std::ostringstream header;
  header << "# railvv calibrate boundary " << a.deck << ", targets from " << targets_source << "\n# residuals [N]: "
         << c.residual_N.transpose() << " (Ceres: " << c.termination << ")\n";
  // Fitted to Table 2 on the paper's running condition, the deck says so (source = "table2");
  // any other fit is the user's own numbers.
  simulation::BoundaryConditions fitted = c.boundary;
  fitted.source = a.targets.empty() && chosen.empty() && scenario.paper_running_condition() ? simulation::BoundarySource::table2
                                                                                             : simulation::BoundarySource::given;
  io::write_file_atomically(a.out, deck::boundary_deck_text(a.deck, fitted, header.str()));
  std::cout << "wrote " << a.out << "\n";
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("calibrate", "Calibrate a deck against measured data");
  cmd->require_subcommand(1);
  auto* track = cmd->add_subcommand(
      "track", "Fit [track] parameters to measured receptances / decay rates; write the fitted deck");
  auto args = std::make_shared<TrackArgs>();
  track->add_option("deck", args->deck, "Deck (TOML): [track] start, [curve], [receptance], [calibration]")
      ->required();
  track->add_option("--data", args->data,
                    "Measured CSV: receptance (f_Hz,receptance_m_per_N,...) or decay rate "
                    "(f_Hz,decay_dB_per_m,...); repeat for both")
      ->required();
  track->add_option("--out", args->out, "Fitted deck (TOML) to write")->required();
  track->add_option("--figures", args->figures,
                    "Folder for the convergence history and fit-against-data figures (PNG, SVG)");
  track->callback([args] { run_track(*args); });

  auto* boundary = cmd->add_subcommand(
      "boundary", "Solve the [boundary] forces (Ceres) so that the steady state meets contact-force targets");
  auto bargs = std::make_shared<BoundaryArgs>();
  boundary->add_option("deck", bargs->deck, "Run deck (TOML)")->required();
  boundary->add_option("--out", bargs->out, "Calibrated deck (TOML) to write")->required();
  boundary->add_option("--targets", bargs->targets,
                       "Check table with rows outer_vertical_N, inner_vertical_N, lateral_sum_N, outer_longitudinal_N, "
                       "inner_longitudinal_N (any of them; default: the deck's [boundary.targets], else Table 2, rigid "
                       "multi-body column)");
  boundary->callback([bargs] { run_boundary(*bargs); });
}

}  // namespace railvv::harness
