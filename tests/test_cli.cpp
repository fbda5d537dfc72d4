// The command line as a user meets it: each exit code reached by a real command (or, for a bug,
// by the mapping itself), the commands registered once and listed in the README, and the size of
// a deck said, warned about and refused before the long work.
#define BOOST_TEST_MODULE cli
#include <boost/test/unit_test.hpp>

#include <sys/wait.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "harness/command_registry.hpp"
#include "harness/exit_codes.hpp"
#include "model/deck/deck.hpp"
#include "model/io/computation_error.hpp"
#include "model/io/input_error.hpp"
#include "model/simulation/steady_state.hpp"
#include "model/simulation/work_estimate.hpp"
#include "model/track/cyclic_rail.hpp"
#include "model/track/track.hpp"
#include "tests/support.hpp"

namespace fs = std::filesystem;
using namespace railvv;
namespace exit_code = harness::exit_code;

namespace {

constexpr char kModule[] = "cli";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

struct Run {
  int code = -1;
  std::string output;  // stdout and stderr
};

Run run_railvv(const std::string& args, const std::string& name) {
  const fs::path log = test::scratch_dir(kModule) / (name + ".log");
  const int rc = std::system((test::railvv_binary() + " " + args + " >'" + log.string() + "' 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, s.str()};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

fs::path write_deck(const std::string& name, const std::string& text) {
  const fs::path deck = test::scratch_dir(kModule) / name;
  std::ofstream(deck) << text;
  return deck;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(exit_codes)

BOOST_AUTO_TEST_CASE(help_is_success) {
  const Run r = run_railvv("--help", "help");
  BOOST_TEST(r.code == exit_code::success, r.output);
  BOOST_TEST(contains(r.output, "receptance"), r.output);
}

BOOST_AUTO_TEST_CASE(no_subcommand_is_a_usage_error_with_the_commands) {
  const Run r = run_railvv("", "none");
  BOOST_TEST(r.code == exit_code::usage, r.output);
  BOOST_TEST(contains(r.output, "no command given"), r.output);
  BOOST_TEST(contains(r.output, "simulate"), r.output);
}

BOOST_AUTO_TEST_CASE(an_unknown_option_is_a_usage_error) {
  const Run r = run_railvv("list --no-such-option", "unknown");
  BOOST_TEST(r.code == exit_code::usage, r.output);
  BOOST_TEST(contains(r.output, "--no-such-option"), r.output);
}

BOOST_AUTO_TEST_CASE(only_matching_no_case_is_a_usage_error_naming_the_glob) {
  const Run r = run_railvv("bench --only 'no-such-case*' --no-figures --report '" +
                               (test::scratch_dir(kModule) / "none").string() + "'",
                           "only");
  BOOST_TEST(r.code == exit_code::usage, r.output);
  BOOST_TEST(contains(r.output, "no-such-case*"), r.output);
  BOOST_TEST(contains(r.output, "railvv list"), r.output);
}

BOOST_AUTO_TEST_CASE(a_bad_deck_is_bad_input_naming_the_key) {
  const fs::path deck = write_deck("bad.toml", "[track]\nsleepers = \"many\"\n");
  const Run r = run_railvv("receptance '" + deck.string() + "' --out '" + (deck.parent_path() / "bad.csv").string() + "'", "bad");
  BOOST_TEST(r.code == exit_code::bad_input, r.output);
  BOOST_TEST(contains(r.output, "bad.toml"), r.output);
  BOOST_TEST(contains(r.output, "sleepers"), r.output);
}

// A regression against a baseline is the cheap failing check: the Hertz case's own results with
// one measured value moved.
BOOST_AUTO_TEST_CASE(a_regression_against_the_baseline_is_a_failed_check) {
  const fs::path first = test::scratch_dir(kModule) / "first";
  const std::string only = "bench --only 'verification/contact/hertz' --no-figures --jobs 1 --report ";
  const Run baseline = run_railvv(only + "'" + first.string() + "'", "baseline");
  BOOST_TEST_REQUIRE(baseline.code == exit_code::success, baseline.output);
  nlohmann::json results = nlohmann::json::parse(slurp(first / "results.json"));
  bool moved = false;
  for (auto& c : results.at("cases")) {
    for (auto& k : c.at("checks")) {
      if (!moved && k.at("measured").is_number()) {
        k["measured"] = k["measured"].get<double>() * 1.5 + 1.0;
        moved = true;
      }
    }
  }
  BOOST_TEST_REQUIRE(moved);
  const fs::path moved_file = test::scratch_dir(kModule) / "moved.json";
  std::ofstream(moved_file) << results.dump();
  const Run r = run_railvv(only + "'" + (test::scratch_dir(kModule) / "second").string() + "' --baseline '" +
                               moved_file.string() + "'",
                           "regression");
  BOOST_TEST(r.code == exit_code::check_failed, r.output);
}

BOOST_AUTO_TEST_CASE(each_failure_maps_to_its_code) {
  BOOST_TEST(harness::exit_code_for(InputError("a.toml", "track.sleepers", "an integer")) == exit_code::bad_input);
  BOOST_TEST(harness::exit_code_for(deck::DeckError("a.toml:1:1: key 'x'")) == exit_code::bad_input);
  BOOST_TEST(harness::exit_code_for(harness::UsageError("--radius")) == exit_code::usage);
  BOOST_TEST(harness::exit_code_for(simulation::SteadyStateError("no steady state")) == exit_code::computation_failed);
  BOOST_TEST(harness::exit_code_for(ComputationError("diverged")) == exit_code::computation_failed);
  BOOST_TEST(harness::exit_code_for(std::logic_error("invariant")) == exit_code::internal);
  BOOST_TEST(harness::exit_code_for(std::invalid_argument("precondition")) == exit_code::internal);
  BOOST_TEST(harness::exit_code_for(std::runtime_error("unclassified")) == exit_code::internal);
}

BOOST_AUTO_TEST_CASE(an_internal_error_says_it_is_a_bug_with_the_context) {
  std::ostringstream err;
  const int code = harness::report_failure(std::logic_error("index out of range"), err, "railvv v1, command line: railvv x");
  BOOST_TEST(code == exit_code::internal);
  BOOST_TEST(contains(err.str(), "internal error (a bug in railvv, please report it with the command line and deck)"), err.str());
  BOOST_TEST(contains(err.str(), "index out of range"), err.str());
  BOOST_TEST(contains(err.str(), "command line: railvv x"), err.str());
  std::ostringstream input;
  harness::report_failure(InputError("a.toml", "track.sleepers", "an integer"), input, "context");
  BOOST_TEST(input.str() == "railvv: a.toml: track.sleepers: an integer\n");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(commands)

// The README's "## Commands" table: its rows start with "| `railvv NAME" (the subcommand's name
// then a space or the closing backtick).
std::set<std::string> readme_commands() {
  std::ifstream in(test::source_dir() / "README.md");
  std::set<std::string> names;
  bool in_section = false;
  const std::string row = "| `railvv ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Commands";
    if (!in_section || line.rfind(row, 0) != 0) continue;
    const std::string rest = line.substr(row.size());
    names.insert(rest.substr(0, rest.find_first_of(" `")));
  }
  return names;
}

std::set<std::string> registered_commands() {
  CLI::App app;
  char name[] = "railvv";
  char* argv[] = {name, nullptr};
  std::set<std::string> names;
  for (const auto& c : harness::add_all_commands(app, 1, argv)) {
    BOOST_TEST(!c.purpose.empty(), c.name);
    names.insert(c.name);
  }
  return names;
}

BOOST_AUTO_TEST_CASE(every_registered_command_has_a_readme_row_and_every_row_a_command) {
  const std::set<std::string> registered = registered_commands(), readme = readme_commands();
  BOOST_TEST_REQUIRE(registered.size() >= 10u);
  for (const auto& n : registered) BOOST_TEST(readme.count(n) == 1u, "README ## Commands has no row | `railvv " << n);
  for (const auto& n : readme) BOOST_TEST(registered.count(n) == 1u, "README row | `railvv " << n << " names no command");
}

BOOST_AUTO_TEST_CASE(help_lists_every_registered_command) {
  const Run r = run_railvv("--help", "help-commands");
  for (const auto& n : registered_commands()) BOOST_TEST(contains(r.output, n), n);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(work_estimate)

track::TrackOptions track_with(int sleepers, double max_frequency_Hz) {
  track::TrackOptions o;
  o.rail_file = test::builtin_rail_file();
  o.sleepers = sleepers;
  o.max_frequency_Hz = max_frequency_Hz;
  return o;
}

// On a ring short enough to count whole, the estimate is the model's own count.
BOOST_AUTO_TEST_CASE(rail_modes_are_the_models_count) {
  track::Curve curve;
  curve.radius_m = 1000.0;
  const track::TrackOptions o = track_with(70, 8000.0);
  const track::Track model = track::Track::build(o, curve);
  BOOST_TEST(simulation::rail_modes_per_rail(o, curve, o.load_rail_section()) == model.rail(track::Side::outer).mode_count());
}

// A ring longer than the probe is counted on the probe and scaled: within 0.1 % of the rail built
// whole (5000 sleepers: 3 km, some 120 000 modes).
BOOST_AUTO_TEST_CASE(a_long_ring_is_scaled_from_the_probe_within_a_tenth_of_a_percent) {
  const track::TrackOptions o = track_with(5000, 8000.0);
  const track::RailSection section = o.load_rail_section();
  const track::CyclicRail whole(section, o.sleepers * o.sleeper_spacing_m, o.max_frequency_Hz, 0.01);
  const double estimate = static_cast<double>(simulation::rail_modes_per_rail(o, track::Curve{}, section));
  BOOST_TEST(estimate == static_cast<double>(whole.mode_count()), boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(a_hundred_thousand_sleepers_warn_naming_the_key) {
  const simulation::WorkEstimate e = simulation::estimate_track_receptance(track_with(100000, 8000.0), track::Curve{}, {});
  BOOST_TEST(e.rail_modes_per_rail > 10 * e.paper_rail_modes_per_rail);
  bool sleepers_named = false;
  for (const auto& w : e.beyond_paper) sleepers_named = sleepers_named || w.key == "track.sleepers";
  BOOST_TEST(sleepers_named, e.summary());
  // The paper's ring warns about nothing.
  BOOST_TEST(simulation::estimate_track_receptance(track_with(70, 8000.0), track::Curve{}, {}).beyond_paper.empty());
}

BOOST_AUTO_TEST_CASE(more_memory_than_the_machine_has_is_refused_naming_the_key) {
  const simulation::WorkEstimate e = simulation::estimate_track_receptance(track_with(100000, 8000.0), track::Curve{}, {});
  const std::string m = test::error_of<InputError>([&] { simulation::refuse_beyond_memory(e, e.memory_bytes / 2, "big.toml"); });
  BOOST_TEST(contains(m, "big.toml: track.sleepers:"), m);
  BOOST_TEST(test::error_of<InputError>([&] { simulation::refuse_beyond_memory(e, e.memory_bytes * 2, "big.toml"); }).empty());
}

// A cut-off of 10 MHz on 100 000 sleepers asks for terabytes: refused with exit 2 before the track
// is built (no CSV), by receptance and by simulate.
BOOST_AUTO_TEST_CASE(a_deck_beyond_the_machine_is_refused_with_exit_2_before_the_work) {
  const fs::path deck = write_deck("huge.toml", "[track]\nsleepers = 100000\nmax_frequency_Hz = 1e7\n");
  const fs::path csv = deck.parent_path() / "huge.csv";
  const Run r = run_railvv("receptance '" + deck.string() + "' --out '" + csv.string() + "'", "huge");
  BOOST_TEST(r.code == exit_code::bad_input, r.output);
  BOOST_TEST(contains(r.output, "huge.toml: track.sleepers:"), r.output);
  BOOST_TEST(contains(r.output, "available"), r.output);
  BOOST_TEST(!fs::exists(csv));
  const fs::path out = deck.parent_path() / "huge-run";
  const Run s = run_railvv("simulate '" + deck.string() + "' --out '" + out.string() + "'", "huge-run");
  BOOST_TEST(s.code == exit_code::bad_input, s.output);
  BOOST_TEST(contains(s.output, "huge.toml: track.sleepers:"), s.output);
  BOOST_TEST(!fs::exists(out / "signals.csv"));
}

BOOST_AUTO_TEST_SUITE_END()
