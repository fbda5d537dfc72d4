// The track calibration cases, ids calibration/track/<name>:
//   identifiability  synthetic receptances (Table 1 + 5 % noise) fitted from 50 %-off guesses
//   round-trip       the fitted deck, written and read back, reproduces the data within the noise
//   bad-data         faulty measured-data files are rejected naming the file and the line
#include "bench/case.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "bench/number_format.hpp"
#include "calibration/synthetic_data.hpp"
#include "calibration/track_calibration_figures.hpp"
#include "model/calibration/track_calibration.hpp"
#include "model/deck/calibration_deck.hpp"
#include "model/deck/track_deck.hpp"
#include "model/io/atomic_file.hpp"
#include "model/track/coupled_receptance.hpp"
#include "model/track/track.hpp"

namespace railvv::calibration_cases {

namespace {

using namespace railvv::calibration;

constexpr double kNoise = 0.05;      // 5 % multiplicative noise on the synthetic data
constexpr std::uint64_t kSeed = 8;
constexpr int kQuickPoints = 60;     // per position in --quick mode (the deck has 200)

// The synthetic problem of both cases: the example deck is the (50 %-off) starting point, the
// data come from the same deck with the fitted parameters at their Table 1 values.
struct SyntheticProblem {
  std::filesystem::path deck_file;
  ModelInputs start;
  track::TrackOptions truth;
  CalibrationOptions options;
  ReceptanceData data;
};

SyntheticProblem synthetic_problem(const harness::CaseContext& ctx) {
  SyntheticProblem p;
  p.deck_file = ctx.source_dir / "calibration" / "examples" / "track_calibration.toml";
  const deck::Deck d = deck::Deck::load(p.deck_file, {}, ctx.source_dir);
  p.start = deck::read_model_inputs(d.root());
  p.options = deck::read_calibration(d.root(), p.start.track);
  p.truth = p.start.track;
  const track::TrackOptions table1;
  for (const auto& f : p.options.parameters) set_value(p.truth, f.id, value(table1, f.id));
  ModelInputs truth_inputs = p.start;
  truth_inputs.track = p.truth;
  SyntheticSpec spec;
  spec.positions = {track::ReceptancePosition::mid_span, track::ReceptancePosition::over_sleeper};
  spec.direction = geometry::Direction::vertical;
  const auto& m = p.start.measurement;
  spec.frequencies_Hz = track::log_frequencies(m.f_min_Hz, m.f_max_Hz, ctx.quick ? kQuickPoints : m.points);
  spec.noise = kNoise;
  spec.seed = kSeed;
  p.data = synthetic_receptance(truth_inputs, spec);
  return p;
}

harness::Table identifiability_table(std::string name, std::string title, const Identifiability& id) {
  harness::Table t;
  t.name = std::move(name);
  t.title = std::move(title);
  t.columns = {"parameter", "unit", "start", "value", "1-sigma", "max |corr|", "with", "verdict"};
  for (const auto& p : id.parameters) {
    t.rows.push_back({info(p.id).name, info(p.id).unit, harness::format_number(p.start, 4), harness::format_number(p.fitted, 4),
                      std::isfinite(p.relative_uncertainty) ? harness::format_number(100.0 * p.relative_uncertainty, 3) + " %"
                                                            : "unbounded",
                      harness::format_number(p.max_correlation, 3), p.most_correlated,
                      p.verdict + (p.at_bound ? " (at a bound)" : "")});
  }
  return t;
}

harness::Table singular_table(const std::vector<FittedParameter>& params, const Identifiability& id) {
  harness::Table t;
  t.name = "singular_values";
  t.title = "Singular values of the residual Jacobian (d r / d ln p) and their main parameters";
  t.columns = {"k", "sigma_k / sigma_1", "direction (largest components of the singular vector)"};
  for (Eigen::Index k = 0; k < id.singular_values.size(); ++k) {
    std::ostringstream dir;
    dir.precision(2);
    for (std::size_t i = 0; i < params.size(); ++i) {
      const double c = id.singular_vectors(static_cast<Eigen::Index>(i), k);
      if (std::abs(c) >= 0.3) dir << c << " " << info(params[i].id).name << "  ";
    }
    t.rows.push_back({std::to_string(k + 1), harness::format_number(id.singular_values(k) / id.singular_values(0), 3), dir.str()});
  }
  return t;
}

std::string not_identifiable_note(const Identifiability& id, const std::string& what) {
  std::string weak;
  for (const auto& p : id.parameters)
    if (p.verdict != "identifiable")
      weak += std::string(weak.empty() ? "" : ", ") + info(p.id).name + " (" + p.verdict + ", 1-sigma " +
              (std::isfinite(p.relative_uncertainty) ? harness::format_number(100.0 * p.relative_uncertainty, 3) + " %" : "unbounded") + ")";
  return weak.empty() ? "Every " + what + " is identifiable (1-sigma below 10 %)."
                      : "Not pinned down by this data (" + what + "): " + weak + ".";
}

// 1. Identifiability.
harness::Outcome identifiability(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const SyntheticProblem p = synthetic_problem(ctx);
  const TrackObjective objective(MeasuredData{p.data, std::nullopt}, p.start, p.options.objective);
  const CalibrationResult r = calibrate_track(objective, p.options);
  for (const auto& e : r.identifiability.parameters) {
    const std::string name = info(e.id).name;
    if (info(e.id).stiffness_or_mass)
      out.measure(std::string("fitted_") + name, e.fitted);
    else
      out.report(std::string("fitted_") + name, e.fitted, info(e.id).unit);
    out.report("start_" + name, e.start, info(e.id).unit);
    out.report("uncertainty_1sigma_" + name, 100.0 * e.relative_uncertainty, "%");
  }
  out.report("misfit_start", r.start_misfit, "-");
  out.report("misfit_fitted", r.misfit, "-");
  out.report("evaluations", r.global_evaluations + r.local_evaluations, "-");
  out.report("data_points", objective.point_count(), "-");
  out.report_timing("fit_time_s", r.seconds, "s");
  for (auto& f : calibration_figures(objective, r)) out.add_figure(std::move(f));
  out.add_table(identifiability_table("identifiability", "Fitted parameters and their identifiability",
                                      r.identifiability));
  out.add_table(singular_table(r.parameters, r.identifiability));
  // What the same data says about every fittable parameter, the lateral ones included.
  std::vector<FittedParameter> all;
  for (const auto& i : track_parameters()) all.push_back({i.id, 0.0, 0.0});
  const Identifiability every = analyse_identifiability(objective, all, r.fitted);
  out.add_table(identifiability_table("sensitivity_all", "Sensitivity of this data to every fittable parameter (at the fitted point)", every));
  out.note("Synthetic data: the model's vertical point receptance (both rails loaded in phase, mid-span and "
           "over a sleeper, " + std::to_string(p.data.series[0].points.size()) + " log-spaced frequencies each, " +
           harness::format_number(p.start.measurement.f_min_Hz, 4) + "-" + harness::format_number(p.start.measurement.f_max_Hz, 4) +
           " Hz) at Table 1 values, with 5 % complex log-normal noise (seed " + std::to_string(kSeed) +
           "); start: calibration/examples/track_calibration.toml (50 % off); bounds a factor 10 around it.");
  out.note(not_identifiable_note(r.identifiability, "fitted parameters"));
  out.note(not_identifiable_note(every, "all fittable parameters, vertical data"));
  out.note(r.summary());
  return out;
}

// 2. Round trip.
harness::Outcome round_trip(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const SyntheticProblem p = synthetic_problem(ctx);
  const TrackObjective objective(MeasuredData{p.data, std::nullopt}, p.start, p.options.objective);
  const CalibrationResult r = calibrate_track(objective, p.options);
  // Write the fitted deck, read it back as any deck, and simulate it again.
  const std::filesystem::path dir = ctx.cache_dir / "calibration-track-round-trip";
  std::filesystem::create_directories(dir);
  const std::filesystem::path fitted_file = dir / "fitted.toml";
  io::write_file_atomically(fitted_file, deck::fitted_deck_text(p.deck_file, r.fitted, r.fitted_ids(),
                                                                "# round-trip case: fitted deck\n"));
  const deck::Deck fitted_deck = deck::Deck::load(fitted_file, {}, ctx.source_dir);
  ModelInputs again = deck::read_model_inputs(fitted_deck.root());
  const track::Track model(again.track, again.curve, again.section);
  ModelInputs truth_inputs = p.start;
  truth_inputs.track = p.truth;
  const track::Track truth(truth_inputs.track, truth_inputs.curve, truth_inputs.section);
  double sum2 = 0.0, worst = 0.0;
  int n = 0;
  harness::Figure fig;
  fig.name = "round_trip_deviation";
  fig.title = "Re-simulated fitted deck: log deviation from the data and from the noise-free model";
  fig.x_label = "frequency (Hz)";
  fig.y_label = "ln |H_fitted / H|";
  fig.axes = harness::Figure::Axes::log_x;
  for (const auto& s : p.data.series) {
    const auto setup = track::receptance_setup(model, again.measurement, s.position, s.direction);
    const auto setup_t = track::receptance_setup(truth, truth_inputs.measurement, s.position, s.direction);
    const track::CoupledReceptance rec(model, setup.loads, {setup.probe});
    const track::CoupledReceptance rec_t(truth, setup_t.loads, {setup_t.probe});
    const std::string label = track::to_string(s.position);
    harness::Series vs_data{"vs data, " + label, {}, {}, harness::Series::Style::points};
    harness::Series vs_truth{"vs noise-free model, " + label, {}, {}, harness::Series::Style::lines};
    for (const auto& pt : s.points) {
      const std::complex<double> h = rec.solve(pt.f_Hz)[0];
      const double dm = std::log(std::abs(h) / pt.magnitude_m_per_N);
      const double dp = wrapped_phase_rad(std::arg(h) - *pt.phase_deg * std::numbers::pi / 180.0);
      sum2 += dm * dm + dp * dp;
      n += 2;
      const double dt = std::log(std::abs(h / rec_t.solve(pt.f_Hz)[0]));
      worst = std::max(worst, std::abs(dt));
      vs_data.x.push_back(pt.f_Hz), vs_data.y.push_back(dm);
      vs_truth.x.push_back(pt.f_Hz), vs_truth.y.push_back(dt);
    }
    fig.series.push_back(vs_data);
    fig.series.push_back(vs_truth);
  }
  const double m = static_cast<double>(r.parameters.size());
  // Least squares leave n - m of the n residual degrees of freedom: E[rms^2] = sigma^2 (n - m) / n.
  out.measure("rms_log_residual_vs_data", std::sqrt(sum2 / n), kNoise * std::sqrt((n - m) / n));
  out.measure("max_log_deviation_from_noise_free", worst);
  out.report("residuals", n, "-");
  out.report("fitted_parameters", m, "-");
  out.add_figure(std::move(fig));
  out.note("Fitted deck written to " + fitted_file.string() + " and read back with deck::read_track; "
           "the receptances are computed anew from it.");
  return out;
}

// 3. Bad data: each file has one fault; the reader must reject it naming the file and its line.
harness::Outcome bad_data(const harness::CaseContext& ctx) {
  struct BadFile {
    std::string name, text, expected_part;
    int line;  // of the fault; 1 = the header
    bool decay = false;
  };
  const std::vector<BadFile> files = {
      {"missing_column.csv", "f_Hz,phase_deg\n100,-10\n", "missing column 'receptance_m_per_N'", 1},
      {"nan.csv", "f_Hz,receptance_m_per_N\n100,1e-9\n200,nan\n", "expected a finite number", 3},
      {"non_increasing.csv", "f_Hz,position,receptance_m_per_N\n100,mid_span,1e-9\n200,mid_span,1e-9\n150,mid_span,1e-9\n",
       "does not increase", 4},
      {"out_of_range.csv", "f_Hz,receptance_m_per_N\n100,1e-9\n9000,1e-9\n", "outside the track model's range", 3},
      {"decay_nan.csv", "f_Hz,decay_dB_per_m\n100,3\n200,\n", "expected a finite number", 3, true},
      {"decay_out_of_range.csv", "f_Hz,decay_dB_per_m\n0,3\n", "outside the track model's range", 2, true},
  };
  const std::filesystem::path dir = ctx.cache_dir / "calibration-track-bad-data";
  std::filesystem::create_directories(dir);
  const FrequencyLimits limits{track::TrackOptions{}.max_frequency_Hz};
  harness::Outcome out;
  harness::Table t;
  t.name = "errors";
  t.title = "Bad measured-data files and the reader's message";
  t.columns = {"file", "fault at line", "message", "names file and line"};
  int rejected = 0;
  for (const auto& f : files) {
    const std::filesystem::path path = dir / f.name;
    io::write_file_atomically(path, f.text);
    std::string message = "(accepted)";
    try {
      if (f.decay)
        read_decay_csv(path, limits);
      else
        read_receptance_csv(path, limits);
    } catch (const MeasuredDataError& e) {
      message = e.what();
    }
    const bool ok = message.find(path.string() + ":" + std::to_string(f.line) + ":") != std::string::npos &&
                    message.find(f.expected_part) != std::string::npos;
    rejected += ok;
    t.rows.push_back({f.name, std::to_string(f.line), message, ok ? "yes" : "NO"});
  }
  out.measure("bad_files_rejected_naming_file_and_line", rejected);
  out.report("bad_files", static_cast<double>(files.size()), "-");
  out.add_table(std::move(t));
  return out;
}

}  // namespace

harness::CaseTable track_calibration_cases() {
  return {
      {"calibration/track/identifiability",
       "Synthetic receptances (Table 1, 5 % noise) fitted from 50 %-off starting guesses",
       true, identifiability},
      {"calibration/track/round-trip",
       "Fitted deck re-simulated reproduces the synthetic data within the noise",
       true, round_trip},
      {"calibration/track/bad-data",
       "Bad measured data (missing column, NaN, non-increasing or out-of-range frequency) rejected naming file and line",
       true, bad_data},
  };
}

}  // namespace railvv::calibration_cases
