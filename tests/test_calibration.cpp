#define BOOST_TEST_MODULE calibration
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "calibration/boundary_targets.hpp"
#include "calibration/synthetic_data.hpp"
#include "model/calibration/decay_rate.hpp"
#include "model/calibration/measured_data.hpp"
#include "model/calibration/track_calibration.hpp"
#include "model/calibration/track_objective.hpp"
#include "model/deck/calibration_deck.hpp"
#include "model/deck/track_deck.hpp"
#include "model/track/track.hpp"
#include "references/check_table.hpp"
#include "verification/track_closed_forms.hpp"

namespace fs = std::filesystem;
using namespace railvv;
using namespace railvv::calibration;

namespace {

constexpr char kModule[] = "calibration";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path p = test::scratch_dir(kModule) / name;
  std::ofstream(p) << text;
  return p;
}

// The message of the MeasuredDataError that f throws (empty when it throws none).
template <class F>
std::string data_error(F f) {
  try {
    f();
  } catch (const MeasuredDataError& e) {
    return e.what();
  }
  return "";
}

std::string deck_error(const std::function<void()>& f) { return test::error_of<deck::DeckError>(f); }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

const FrequencyLimits kLimits{8000.0};

ModelInputs table1_inputs() {
  ModelInputs in;
  in.track.rail_file = test::builtin_rail_file();
  in.section = in.track.load_rail_section();
  return in;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(measured_data)

BOOST_AUTO_TEST_CASE(reads_receptance_with_positions_and_defaults) {
  const auto f = temp_file("ok.csv",
                           "# comment\nf_Hz,position,receptance_m_per_N,phase_deg\n"
                           "100,mid_span,1e-9,-10\n100,over_sleeper,2e-9,-20\n200,mid_span,3e-9,-30\n");
  const ReceptanceData d = read_receptance_csv(f, kLimits);
  BOOST_TEST(d.series.size() == 2u);
  BOOST_TEST(d.size() == 3u);
  BOOST_TEST((d.series[0].position == track::ReceptancePosition::mid_span));
  BOOST_TEST((d.series[0].direction == geometry::Direction::vertical));  // default
  BOOST_TEST(d.series[0].points.size() == 2u);
  BOOST_TEST(d.series[0].has_phase());
  BOOST_TEST(d.series[1].points[0].magnitude_m_per_N == 2e-9);
  BOOST_TEST(d.series[0].points[1].line == 5);

  const auto g = temp_file("nophase.csv", "f_Hz,receptance_m_per_N\n10,1e-9\n20,1e-9\n");
  const ReceptanceData e = read_receptance_csv(g, kLimits);
  BOOST_TEST(!e.series[0].has_phase());
  BOOST_TEST((e.series[0].position == track::ReceptancePosition::mid_span));
}

BOOST_AUTO_TEST_CASE(missing_column_names_file_and_column) {
  const auto f = temp_file("nocol.csv", "f_Hz,phase_deg\n100,-10\n");
  const std::string m = data_error([&] { read_receptance_csv(f, kLimits); });
  BOOST_TEST(contains(m, f.string()));
  BOOST_TEST(contains(m, "receptance_m_per_N"));
  const auto g = temp_file("nodecay.csv", "f_Hz,direction\n100,vertical\n");
  BOOST_TEST(contains(data_error([&] { read_decay_csv(g, kLimits); }), "decay_dB_per_m"));
}

BOOST_AUTO_TEST_CASE(nan_names_file_row_and_column) {
  const auto f = temp_file("nan.csv", "f_Hz,receptance_m_per_N\n100,1e-9\n200,nan\n");
  const std::string m = data_error([&] { read_receptance_csv(f, kLimits); });
  BOOST_TEST(contains(m, f.string() + ":3"));
  BOOST_TEST(contains(m, "receptance_m_per_N"));
  const auto g = temp_file("nan_decay.csv", "f_Hz,decay_dB_per_m\nNaN,3\n");
  BOOST_TEST(contains(data_error([&] { read_decay_csv(g, kLimits); }), g.string() + ":2"));
  const auto h = temp_file("empty_field.csv", "f_Hz,receptance_m_per_N,phase_deg\n100,1e-9,\n");
  BOOST_TEST(contains(data_error([&] { read_receptance_csv(h, kLimits); }), "phase_deg"));
}

BOOST_AUTO_TEST_CASE(non_increasing_frequency_names_row) {
  const auto f = temp_file("order.csv", "f_Hz,receptance_m_per_N\n100,1e-9\n200,1e-9\n200,1e-9\n");
  const std::string m = data_error([&] { read_receptance_csv(f, kLimits); });
  BOOST_TEST(contains(m, f.string() + ":4"));
  BOOST_TEST(contains(m, "does not increase"));
  const auto g = temp_file("order_decay.csv", "f_Hz,decay_dB_per_m\n200,3\n100,4\n");
  BOOST_TEST(contains(data_error([&] { read_decay_csv(g, kLimits); }), g.string() + ":3"));
}

BOOST_AUTO_TEST_CASE(frequency_outside_model_range_names_row) {
  const auto f = temp_file("range.csv", "f_Hz,receptance_m_per_N\n100,1e-9\n9000,1e-9\n");
  const std::string m = data_error([&] { read_receptance_csv(f, kLimits); });
  BOOST_TEST(contains(m, f.string() + ":3"));
  BOOST_TEST(contains(m, "max_frequency_Hz"));
  const auto g = temp_file("zero.csv", "f_Hz,decay_dB_per_m\n0,3\n");
  BOOST_TEST(contains(data_error([&] { read_decay_csv(g, kLimits); }), "outside"));
}

BOOST_AUTO_TEST_CASE(other_bad_values) {
  const auto a = temp_file("neg.csv", "f_Hz,receptance_m_per_N\n100,-1e-9\n");
  BOOST_TEST(contains(data_error([&] { read_receptance_csv(a, kLimits); }), "> 0"));
  const auto b = temp_file("pos.csv", "f_Hz,receptance_m_per_N,position\n100,1e-9,middle\n");
  BOOST_TEST(contains(data_error([&] { read_receptance_csv(b, kLimits); }), "mid_span or over_sleeper"));
  const auto c = temp_file("dir.csv", "f_Hz,decay_dB_per_m,direction\n100,3,up\n");
  BOOST_TEST(contains(data_error([&] { read_decay_csv(c, kLimits); }), "vertical or lateral"));
  const auto d = temp_file("norows.csv", "f_Hz,receptance_m_per_N\n");
  BOOST_TEST(contains(data_error([&] { read_receptance_csv(d, kLimits); }), "no data rows"));
  BOOST_TEST(contains(data_error([&] { read_receptance_csv("/nonexistent/x.csv", kLimits); }), "not found"));
  const auto e = temp_file("kind.csv", "a,b\n1,2\n");
  BOOST_TEST(contains(data_error([&] { measured_data_kind(e); }), "neither"));
  BOOST_TEST((measured_data_kind(a) == MeasuredDataKind::receptance));
  BOOST_TEST((measured_data_kind(c) == MeasuredDataKind::decay));
}

// `both` is a name in the position and direction tables (a receptance sweep's), never one row's:
// the readers refuse it like a misspelling, naming the file, the line and the single values.
BOOST_AUTO_TEST_CASE(both_is_no_row_value) {
  const auto p = temp_file("both_pos.csv", "f_Hz,receptance_m_per_N,position\n100,1e-9,over_sleeper\n200,1e-9,both\n");
  const std::string mp = data_error([&] { read_receptance_csv(p, kLimits); });
  BOOST_TEST(contains(mp, "both_pos.csv:3: column 'position': expected mid_span or over_sleeper, got \"both\""), mp);
  const auto d = temp_file("both_dir.csv", "f_Hz,decay_dB_per_m,direction\n100,3,lateral\n200,3,both\n");
  const std::string md = data_error([&] { read_decay_csv(d, kLimits); });
  BOOST_TEST(contains(md, "both_dir.csv:3: column 'direction': expected vertical or lateral, got \"both\""), md);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(parameters)

BOOST_AUTO_TEST_CASE(names_and_values) {
  BOOST_TEST(track_parameters().size() == 10u);
  BOOST_TEST((parameter_by_name("lateral_ballast_stiffness_N_per_m") == TrackParameter::lateral_ballast_stiffness));
  BOOST_TEST(!parameter_by_name("pad_stiff").has_value());
  track::TrackOptions o;
  set_value(o, TrackParameter::lateral_pad_damping, 1234.0);
  BOOST_TEST(o.lateral.pad_damping_Ns_per_m == 1234.0);
  BOOST_TEST(value(o, TrackParameter::lateral_pad_damping) == 1234.0);
  const double I = o.sleeper_roll_inertia_kg_m2;
  set_value(o, TrackParameter::sleeper_mass, 2.0 * o.sleeper_mass_kg);
  BOOST_TEST(o.sleeper_roll_inertia_kg_m2 == 2.0 * I);  // same sleeper length
  BOOST_TEST(default_parameters(track::TrackOptions{}).size() == 5u);
  BOOST_TEST(default_parameters(track::TrackOptions{})[0].upper == 1e10);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(objective)

BOOST_AUTO_TEST_CASE(noise_free_data_has_zero_residual_and_weights_apply) {
  ModelInputs in = table1_inputs();
  calibration_cases::SyntheticSpec spec;
  spec.frequencies_Hz = track::log_frequencies(50.0, 1000.0, 10);
  spec.noise = 0.0;
  const ReceptanceData d = calibration_cases::synthetic_receptance(in, spec);
  const TrackObjective obj({d, std::nullopt}, in, {});
  BOOST_TEST(obj.residual_count() == 20);
  BOOST_TEST(obj.residuals(in.track).norm() < 1e-12);
  // Double the pad stiffness: the misfit is a weighted mean square of log errors.
  track::TrackOptions c = in.track;
  c.pad_stiffness_N_per_m *= 2.0;
  const double J = obj.residuals(c).squaredNorm();
  BOOST_TEST(J > 1e-4);
  ObjectiveOptions no_phase;
  no_phase.use_phase = false;
  no_phase.bands = {{0.0, 100.0, 0.0}};  // points below 100 Hz do not count
  const TrackObjective obj2({d, std::nullopt}, in, no_phase);
  BOOST_TEST(obj2.residual_count() == 10);
  const Eigen::VectorXd r = obj2.residuals(c);
  BOOST_TEST(r(0) == 0.0);  // 50 Hz
  BOOST_TEST(wrapped_phase_rad(1.5 * std::numbers::pi) == -0.5 * std::numbers::pi, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(wrapped_phase_rad(-std::numbers::pi) == std::numbers::pi);
}

BOOST_AUTO_TEST_CASE(support_only_candidates_match_a_freshly_built_track) {
  // The objective reuses the start's rails for support-only candidates: same as a new Track.
  ModelInputs in = table1_inputs();
  calibration_cases::SyntheticSpec spec;
  spec.frequencies_Hz = {80.0, 400.0, 1100.0};
  spec.noise = 0.0;
  const TrackObjective obj({calibration_cases::synthetic_receptance(in, spec), std::nullopt}, in, {});
  ModelInputs other = in;
  other.track.ballast_stiffness_N_per_m *= 0.6;
  other.track.rail_modal_damping = 0.02;  // also exercises the rebuild path
  const auto fresh = calibration_cases::synthetic_receptance(other, spec);
  const Prediction p = obj.predict(other.track);
  for (std::size_t k = 0; k < 3; ++k)
    BOOST_TEST(std::abs(p.receptance[0][k]) == fresh.series[0].points[k].magnitude_m_per_N,
               boost::test_tools::tolerance(1e-12));
  other.track.rail_modal_damping = in.track.rail_modal_damping;
  const auto fresh2 = calibration_cases::synthetic_receptance(other, spec);
  const Prediction p2 = obj.predict(other.track);
  for (std::size_t k = 0; k < 3; ++k)
    BOOST_TEST(std::abs(p2.receptance[0][k]) == fresh2.series[0].points[k].magnitude_m_per_N,
               boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(decay_rate)

BOOST_AUTO_TEST_CASE(smeared_track_matches_continuous_beam) {
  // Table 1 smeared over 8x as many sleepers (same values per metre): the EN 15461 sum over the
  // model's transfer receptances against the same sum over the closed-form infinite Timoshenko
  // beam on a continuous foundation (verification/track_closed_forms.hpp), one rail loaded.
  constexpr int factor = 8;
  track::TrackOptions o = verification::track_cf::smeared_supports(factor);
  o.rail_modal_damping = 0.0;
  o.rail_file = test::builtin_rail_file();
  const track::RailSection s = o.load_rail_section();
  const track::Track tr(o, track::Curve{}, s);
  const DecayRate tdr(tr, geometry::Direction::vertical, 1);
  const double G = s.youngs_modulus_Pa / (2.0 * (1.0 + s.poisson_ratio));
  const verification::track_cf::Beam beam{s.youngs_modulus_Pa * s.second_moment_vertical_m4,
                                          s.shear_coefficient_vertical * G * s.area_m2,
                                          s.density_kg_per_m3 * s.area_m2,
                                          s.density_kg_per_m3 * s.second_moment_vertical_m4};
  // The model loads one rail (the hammer), the closed form is one rail on half a sleeper per seat:
  // the sleeper's roll and the other rail differ, which the pad isolates above ~ 300 Hz; there the
  // decay is also high enough for the ring (DecayRate::resolvable_dB_per_m). 2 %: the smearing and
  // the one-rail loading (0.2-0.4 % seen), not the sum's quadrature, which is the same for both.
  const track::TrackOptions t1;
  const double d = t1.sleeper_spacing_m;
  const verification::track_cf::Foundation fnd{t1.pad_stiffness_N_per_m / d, t1.pad_damping_Ns_per_m / d,
                                               0.5 * t1.sleeper_mass_kg / d, t1.ballast_stiffness_N_per_m / d,
                                               t1.ballast_damping_Ns_per_m / d};
  const double dx = o.sleeper_spacing_m;
  const int n = o.sleepers / 2;
  for (double f : {300.0, 500.0, 700.0}) {
    const double w = 2.0 * std::numbers::pi * f;
    const auto a0 = verification::track_cf::timoshenko_foundation_receptance(beam, fnd.stiffness(w), w, 0.0);
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
      const auto a = verification::track_cf::timoshenko_foundation_receptance(beam, fnd.stiffness(w), w, k * dx);
      sum += std::norm(a / a0) * (k == 0 || k == n ? 0.5 * dx : dx);
    }
    const double closed = 4.343 / sum;
    BOOST_TEST_MESSAGE(f << " Hz: model " << tdr.at(f) << " dB/m, closed form " << closed);
    BOOST_TEST(tdr.at(f) > tdr.resolvable_dB_per_m());
    BOOST_TEST(tdr.at(f) == closed, boost::test_tools::tolerance(0.02));
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(calibration_deck)

BOOST_AUTO_TEST_CASE(defaults_and_choices) {
  const auto none = deck::Deck::parse("[track]\npad_stiffness_N_per_m = 2e9\n", "none.toml");
  const track::TrackOptions start = deck::read_track(none.root());
  const CalibrationOptions d = deck::read_calibration(none.root(), start);
  BOOST_TEST(d.parameters.size() == 5u);
  BOOST_TEST(d.parameters[0].lower == 2e8);
  BOOST_TEST(d.parameters[0].upper == 2e10);
  BOOST_TEST((d.global == GlobalAlgorithm::direct_l));
  BOOST_TEST((d.local == LocalAlgorithm::bobyqa));

  const auto chosen = deck::Deck::parse(
      "[calibration]\nphase = false\nband_weights = \"20-100:2, 100-2000:0.5\"\n"
      "[calibration.fit]\nballast_stiffness_N_per_m = { lower = 1e8, upper = 4e8 }\n"
      "lateral_pad_stiffness_N_per_m = {}\n"
      "[calibration.global]\nalgorithm = \"GN_CRS2_LM\"\nmax_evaluations = 50\nseed = 3\n"
      "[calibration.local]\nalgorithm = \"LN_SBPLX\"\nx_tolerance = 1e-3\n",
      "chosen.toml");
  const CalibrationOptions c = deck::read_calibration(chosen.root(), track::TrackOptions{});
  BOOST_TEST(c.parameters.size() == 2u);
  BOOST_TEST((c.parameters[0].id == TrackParameter::ballast_stiffness));
  BOOST_TEST(c.parameters[0].upper == 4e8);
  BOOST_TEST(c.parameters[1].lower == 3.75e7);
  BOOST_TEST(!c.objective.use_phase);
  BOOST_TEST(c.objective.bands.size() == 2u);
  BOOST_TEST(c.objective.weight(50.0) == 2.0);
  BOOST_TEST(c.objective.weight(3000.0) == 1.0);
  BOOST_TEST((c.global == GlobalAlgorithm::crs2_lm));
  BOOST_TEST(c.global_max_evaluations == 50);
  BOOST_TEST((c.local == LocalAlgorithm::sbplx));
  BOOST_TEST(c.x_tolerance == 1e-3);
  // Every name of the one table of local algorithms reads, the consistent reading's too.
  for (const auto& [algorithm, name] : kLocalAlgorithmNames) {
    const auto d = deck::Deck::parse(std::string("[calibration.local]\nalgorithm = \"") + name + "\"\n", "local.toml");
    BOOST_TEST((deck::read_calibration(d.root(), track::TrackOptions{}).local == algorithm), name);
  }
}

BOOST_AUTO_TEST_CASE(errors_name_file_line_and_key) {
  auto read = [](const std::string& text) {
    const auto d = deck::Deck::parse(text, "bad.toml");
    deck::read_calibration(d.root(), deck::read_track(d.root()));
  };
  std::string m = deck_error([&] { read("[calibration.fit]\npad_stiff = {}\n"); });
  BOOST_TEST(contains(m, "bad.toml:2"));
  BOOST_TEST(contains(m, "pad_stiffness_N_per_m"));  // the valid keys are listed
  m = deck_error([&] { read("[calibration.fit]\npad_stiffness_N_per_m = { lower = 2e9 }\n"); });
  BOOST_TEST(contains(m, "bad.toml:2"));
  BOOST_TEST(contains(m, "starting point"));
  m = deck_error([&] { read("[calibration.fit]\npad_stiffness_N_per_m = { lower = 1e8, uper = 1e10 }\n"); });
  BOOST_TEST(contains(m, "uper"));
  m = deck_error([&] { read("[calibration.global]\nalgorithm = \"GN_ISRES\"\n"); });
  BOOST_TEST(contains(m, "GN_DIRECT_L"));
  m = deck_error([&] { read("[calibration]\nband_weights = \"100:2\"\n"); });
  BOOST_TEST(contains(m, "band_weights"));
  m = deck_error([&] { read("[calibration]\nband_weights = \"200-100:2\"\n"); });
  BOOST_TEST(contains(m, "f_lo < f_hi"));
  m = deck_error([&] { read("[calibration]\nband_weights = \"100-200:x\"\n"); });
  BOOST_TEST(contains(m, "weight"));
  m = deck_error([&] { read("[calibration.fit]\n"); });
  BOOST_TEST(contains(m, "no parameter chosen"));
  m = deck_error([&] { read("[track]\npad_damping_Ns_per_m = 0\n[calibration.fit]\npad_damping_Ns_per_m = {}\n"); });
  BOOST_TEST(contains(m, "start > 0"));
  m = deck_error([&] { read("[calibration]\nphasse = true\n"); });
  BOOST_TEST(contains(m, "phasse"));
}

BOOST_AUTO_TEST_CASE(fitted_deck_keeps_other_tables_and_reads_back) {
  const auto in = temp_file("in.toml",
                            "[curve]\nradius_m = 1000.0\n[track]\nsleepers = 60\n"
                            "[receptance]\npoints = 33\n[calibration]\nphase = false\n");
  track::TrackOptions fitted;
  fitted.sleepers = 60;
  fitted.pad_stiffness_N_per_m = 1.234e9;
  fitted.lateral.ballast_stiffness_N_per_m = 6.5e7;
  set_value(fitted, TrackParameter::sleeper_mass, 300.0);
  const std::string text = deck::fitted_deck_text(
      in, fitted,
      {TrackParameter::pad_stiffness, TrackParameter::lateral_ballast_stiffness, TrackParameter::sleeper_mass},
      "# fitted\n");
  BOOST_TEST(text.rfind("# fitted\n", 0) == 0u);
  const auto out = deck::Deck::parse(text, "out.toml");
  const track::TrackOptions back = deck::read_track(out.root());
  BOOST_TEST(back.pad_stiffness_N_per_m == 1.234e9);
  BOOST_TEST(back.lateral.ballast_stiffness_N_per_m == 6.5e7);
  BOOST_TEST(back.sleeper_mass_kg == 300.0);
  BOOST_TEST(back.sleeper_roll_inertia_kg_m2 == fitted.sleeper_roll_inertia_kg_m2);
  BOOST_TEST(back.sleepers == 60);
  BOOST_TEST(*deck::read_curve(out.root()).radius_m == 1000.0);
  BOOST_TEST(deck::read_receptance(out.root()).points == 33);
  BOOST_TEST(!deck::read_calibration(out.root(), back).objective.use_phase);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(driver)

BOOST_AUTO_TEST_CASE(recovers_noise_free_parameters_and_flags_unidentifiable) {
  ModelInputs truth = table1_inputs();
  calibration_cases::SyntheticSpec spec;
  spec.positions = {track::ReceptancePosition::mid_span, track::ReceptancePosition::over_sleeper};
  spec.frequencies_Hz = track::log_frequencies(30.0, 1500.0, 25);
  spec.noise = 0.0;
  ModelInputs start = truth;
  start.track.pad_stiffness_N_per_m *= 1.3;
  start.track.ballast_stiffness_N_per_m *= 0.8;
  const TrackObjective obj({calibration_cases::synthetic_receptance(truth, spec), std::nullopt}, start, {});
  CalibrationOptions o;
  o.global = GlobalAlgorithm::none;
  o.x_tolerance = 1e-7;
  o.parameters = {{TrackParameter::pad_stiffness, 1e8, 1e10},
                  {TrackParameter::ballast_stiffness, 2e7, 2e9},
                  {TrackParameter::lateral_pad_stiffness, 3.75e7, 3.75e9}};
  const CalibrationResult r = calibrate_track(obj, o);
  BOOST_TEST_MESSAGE(r.summary());
  BOOST_TEST(r.fitted.pad_stiffness_N_per_m == 1e9, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(r.fitted.ballast_stiffness_N_per_m == 200e6, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(r.misfit < 1e-5);
  BOOST_TEST(r.start_misfit > 0.05);
  BOOST_TEST(r.history.size() == static_cast<std::size_t>(r.local_evaluations));
  // Vertical data, both rails in phase: the lateral pad leaves no trace.
  BOOST_TEST(r.identifiability.parameters[2].verdict == "not identifiable");
  BOOST_TEST(r.identifiability.parameters[0].verdict == "identifiable");
}

BOOST_AUTO_TEST_CASE(fits_decay_rates) {
  // Decay-rate data alone (vertical, 200-2000 Hz, where the pad stiffness sets the decay).
  ModelInputs truth = table1_inputs();
  const track::Track model(truth.track, truth.curve, truth.section);
  const DecayRate tdr(model, geometry::Direction::vertical);
  std::string csv = "f_Hz,decay_dB_per_m,direction\n";
  for (double f : track::log_frequencies(200.0, 2000.0, 8))
    csv += std::to_string(f) + "," + std::to_string(tdr.at(f)) + ",vertical\n";
  const DecayData d = read_decay_csv(temp_file("tdr.csv", csv), kLimits);
  ModelInputs start = truth;
  start.track.pad_stiffness_N_per_m *= 2.0;
  const TrackObjective obj({std::nullopt, d}, start, {});
  BOOST_TEST(obj.residual_count() == 8);
  CalibrationOptions o;
  o.global = GlobalAlgorithm::none;
  o.parameters = {{TrackParameter::pad_stiffness, 2e8, 2e10}};
  const CalibrationResult r = calibrate_track(obj, o);
  BOOST_TEST_MESSAGE(r.summary());
  BOOST_TEST(r.fitted.pad_stiffness_N_per_m == 1e9, boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(bad_options_are_rejected) {
  ModelInputs in = table1_inputs();
  calibration_cases::SyntheticSpec spec;
  spec.frequencies_Hz = {100.0, 200.0};
  const TrackObjective obj({calibration_cases::synthetic_receptance(in, spec), std::nullopt}, in, {});
  CalibrationOptions o;
  o.parameters = {{TrackParameter::pad_stiffness, 2e9, 3e9}};  // start 1e9 outside
  BOOST_CHECK_THROW(calibrate_track(obj, o), std::invalid_argument);
  o.parameters = {{TrackParameter::pad_stiffness, 0.0, 3e9}};
  BOOST_CHECK_THROW(calibrate_track(obj, o), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(no_stage_leaves_the_start_analysed) {
  ModelInputs truth = table1_inputs();
  calibration_cases::SyntheticSpec spec;
  spec.frequencies_Hz = {100.0, 200.0, 400.0};
  ModelInputs start = truth;
  start.track.pad_stiffness_N_per_m *= 1.5;
  const TrackObjective obj({calibration_cases::synthetic_receptance(truth, spec), std::nullopt}, start, {});
  CalibrationOptions o;
  o.global = GlobalAlgorithm::none;
  o.local = LocalAlgorithm::none;
  o.parameters = {{TrackParameter::pad_stiffness, 1e8, 1e11}};
  const CalibrationResult r = calibrate_track(obj, o);
  BOOST_TEST(r.history.empty());
  BOOST_TEST(r.global_evaluations + r.local_evaluations == 0);
  // The start, through ln p and back.
  BOOST_TEST(r.fitted.pad_stiffness_N_per_m == start.track.pad_stiffness_N_per_m, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(r.misfit == r.start_misfit);
  BOOST_TEST(r.misfit > 0.0);  // the start is off the truth: nothing moved it
  BOOST_TEST(contains(r.summary(), "no global stage, no local stage"), r.summary());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(boundary_targets)

constexpr char kHeader[] = "# references: paper\nquantity,unit,reference,abs_tol,rel_tol,rationale,provenance\n";

BOOST_AUTO_TEST_CASE(rows_named_like_a_target_are_the_targets_in_the_quantities_order) {
  const fs::path f = test::scratch_dir(kModule) / "targets.csv";
  std::ofstream(f) << kHeader << "inner_vertical_N,N,50000,50,,a,b\nsteady_yaw_rad,rad,0.001,1e-4,,a,b\n"
                   << "outer_vertical_N,N,70000,50,,a,b\n";
  const BoundaryTargets t = calibration_cases::boundary_targets_from(f);
  BOOST_TEST_REQUIRE(t.targets.size() == 2u);
  BOOST_TEST(t.targets[0].first == "outer_vertical_N");
  BOOST_TEST(t.targets[0].second == 70000.0);
  BOOST_TEST(t.targets[1].first == "inner_vertical_N");
  BOOST_TEST(t.targets[1].second == 50000.0);
}

BOOST_AUTO_TEST_CASE(a_table_without_targets_or_with_a_closed_form_target_names_the_file) {
  const fs::path none = test::scratch_dir(kModule) / "no_targets.csv";
  std::ofstream(none) << kHeader << "steady_yaw_rad,rad,0.001,1e-4,,a,b\n";
  std::string m = test::error_of<references::ReferenceError>([&] { calibration_cases::boundary_targets_from(none); });
  BOOST_TEST(contains(m, none.string()), m);
  BOOST_TEST(contains(m, "no row names a boundary calibration target"), m);
  const fs::path closed = test::scratch_dir(kModule) / "closed_form_target.csv";
  std::ofstream(closed) << kHeader << "lateral_sum_N,N,closed-form,50,,a,b\n";
  m = test::error_of<references::ReferenceError>([&] { calibration_cases::boundary_targets_from(closed); });
  BOOST_TEST(contains(m, "row 'lateral_sum_N' has no numeric target"), m);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(command)

BOOST_AUTO_TEST_CASE(bad_data_exits_2_with_file_and_row) {
  const auto deck_file = temp_file("cmd.toml", "[calibration.global]\nmax_evaluations = 5\n");
  const auto data = temp_file("cmd.csv", "f_Hz,receptance_m_per_N\n100,1e-9\n90,1e-9\n");
  const auto log = test::scratch_dir(kModule) / "cmd.log";
  const std::string cmd = railvv::test::railvv_binary() + " calibrate track " + deck_file.string() +
                          " --data " + data.string() + " --out /dev/null >" + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  BOOST_TEST(WEXITSTATUS(rc) == 2);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BOOST_TEST(contains(text, data.string() + ":3"));
}

BOOST_AUTO_TEST_SUITE_END()
