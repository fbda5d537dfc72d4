// The case API: what a verification, validation or calibration case is, and what its run returns.
//
// A case is data plus one small function. The function computes quantities; it never holds the
// reference values or the tolerances. Those live in `references/<case id>.csv` (one row per checked
// quantity, with unit, reference, tolerance, rationale and provenance; see
// references/check_table.hpp). The harness joins the two by quantity name:
//
//   // verification/track_cases.cpp: the cases verification/track/..., in one table
//   harness::Outcome pinned_pinned(const harness::CaseContext& ctx) {
//     harness::Outcome out;
//     out.measure("pinned_pinned_Hz", f_model, f_closed_form);  // row says reference = closed-form
//     out.measure("p2_Hz", f_p2);                               // row carries a published number
//     out.report("n1_split_Hz", split, "Hz");                   // shown, not checked
//     out.report_timing("solve_wall_s", wall, "s");             // shown, never compared with a baseline
//     out.add_figure(fig);
//     return out;
//   }
//
//   harness::CaseTable track_cases() {
//     return {
//         // id (also names references/<id>.csv; its first part is the kind), title, quick (part
//         // of `railvv bench --quick`), run, and the deck files it reads, if any
//         {"verification/track/pinned-pinned", "Pinned-pinned frequency against the simply supported Timoshenko span",
//          true, pinned_pinned},
//     };
//   }
//
// The build collects every `<kind>/<topic>[_<part>]_cases.cpp` and its table `<file stem>()` (the
// kind's namespace: verification, validation, calibration_cases); each id of a file's table starts
// with `<kind>/<topic>/`, its folder and the first word of its name (docs/architecture.md#case-tables).
//
// A case that reads deck files lists them in `decks` and reads them through the context
// (`ctx.load_deck("validation/cases/x.toml")`, `ctx.parse_deck(text, name)` for a deck written in
// code), so that `railvv sweep` can vary any of their keys: the context applies its overrides to
// every deck the case reads, and the sweep checks the overrides against the listed files before
// any run starts. A case with no deck file of its own reads its configuration from an empty deck
// (`ctx.parse_deck("", c.id)` and the part's reader, e.g. deck::read_track), so that the defaults
// are the paper's and `railvv bench --deck USER.toml` reaches it.
//
// A case that can judge another code's results (`railvv bench --results DIR`,
// docs/external-results.md) declares what it needs in `external_request` and reads the quantities
// it checks through `ctx.results(model)` (bench/results_request.hpp): its model's tables in an
// ordinary run, the external code's under --results, judged by the same checks and rows.
//
// A quantity whose reference row says `closed-form` must be measured with the reference value that
// an independent closed form gives (the row's provenance names the formula); a quantity whose row
// carries a number must be measured without one. Any mismatch, a row not measured or a measured
// quantity without a row, is an ERROR of the case, never a silent pass.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "bench/results_request.hpp"
#include "bench/run_memo.hpp"
#include "model/deck/deck.hpp"

namespace railvv::harness {

enum class CaseKind { verification, validation, calibration };
const char* to_string(CaseKind kind);

// One curve of a figure. For bar charts x holds the bar positions (band centres).
struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  enum class Style { lines, points, linespoints, bars } style = Style::lines;
};

// A reference overlay drawn as a filled band [lower, upper] over x (a tolerance band). Bands of
// one label are one band in pieces: one colour, one key entry (a tornado's bars).
struct Band {
  std::string label;
  std::vector<double> x;
  std::vector<double> lower;
  std::vector<double> upper;
};

// A figure that the report layer draws as PNG and SVG. `name` is the file stem, unique in the case.
struct Figure {
  enum class Axes { linear, log_x, log_y, log_log };
  std::string name;
  std::string title;
  std::string x_label;
  std::string y_label;
  Axes axes = Axes::linear;
  std::vector<Series> series;
  std::vector<Band> bands;
  // Labelled positions drawn on the y axis in place of its numbers (a tornado's inputs).
  std::vector<std::pair<double, std::string>> y_ticks = {};
};

// A table shown in the report (e.g. a convergence table). Cells are preformatted text.
struct Table {
  std::string name;
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

struct Measurement {
  std::string quantity;
  double value = 0.0;
  std::optional<double> closed_form_reference;
};

struct Reported {
  std::string quantity;
  double value = 0.0;
  std::string unit;
  // How a comparison with a baseline (reports/regression.hpp) treats it: relatively, not at all
  // (a timing), or against an absolute scale (a quantity zero in theory).
  enum class Comparison { relative, timing, zero_in_theory } comparison = Comparison::relative;
  double absolute_scale = 0.0;  // zero_in_theory: the change that matters, in `unit`
};

// What a case's run returns: measured quantities, reported-only quantities, figures, tables, notes.
class Outcome {
 public:
  void measure(std::string quantity, double value);
  void measure(std::string quantity, double value, double closed_form_reference);
  // Shown, not checked; compared with a baseline, relatively. A quantity is reported once.
  void report(std::string quantity, double value, std::string unit);
  // A wall-clock time, or a figure derived from one (a real-time factor): shown, never compared
  // with a baseline, since an unchanged rerun on a busy machine gives another.
  void report_timing(std::string quantity, double value, std::string unit);
  // A quantity that is zero in theory, what the run gives being round-off (a free body's
  // near-zero eigenfrequencies): compared with a baseline against `absolute_scale` (in `unit`),
  // the change the caller argues would matter; argue it in a comment at the call.
  void report_zero_in_theory(std::string quantity, double value, std::string unit, double absolute_scale);
  void add_figure(Figure figure);
  void add_table(Table table);
  void note(std::string text);

  const std::vector<Measurement>& measurements() const { return measurements_; }
  const std::vector<Reported>& reported() const { return reported_; }
  const std::vector<Figure>& figures() const { return figures_; }
  const std::vector<Table>& tables() const { return tables_; }
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  std::vector<Measurement> measurements_;
  void add_reported(Reported r);

  std::vector<Reported> reported_;
  std::vector<Figure> figures_;
  std::vector<Table> tables_;
  std::vector<std::string> notes_;
};

// The configuration keys that a case's own decks set and so kept (safe to fill from the case's
// threads).
class KeptKeys {
 public:
  void add(const std::string& key);
  std::vector<std::string> sorted() const;

 private:
  mutable std::mutex mutex_;
  std::set<std::string> keys_;
};

// What a run may use. Paths are absolute. `progress(fraction)` reports 0..1 for long runs.
struct CaseContext {
  std::filesystem::path source_dir;  // repository root: references/, validation/cases/
  std::filesystem::path cache_dir;   // precomputation cache shared by cases (modal models, tables)
  bool quick = false;                // the case runs in --quick mode (may shorten itself)
  std::function<void(double)> progress = [](double) {};
  deck::Overrides overrides;               // applied to every deck the case reads (railvv sweep)
  // The user's configuration (`bench --deck USER.toml`; docs/cases.md#accepting-your-own-configuration): set on every key
  // that the deck being read does not set itself, because a key a case's deck sets is a choice
  // its check depends on (linear-limit's track without residual flexibility); `overrides` are
  // applied after it, over everything.
  deck::Overrides configuration;
  std::vector<std::string> declared_decks;  // the case's `decks`
  // How many decks the run has read through load_deck / parse_deck (shared by the context's
  // copies): a sweep point whose case read none had overrides that changed nothing.
  std::shared_ptr<std::atomic<int>> decks_read = std::make_shared<std::atomic<int>>(0);
  // The keys of `configuration` that a deck of the case set itself and so kept (shared as above).
  std::shared_ptr<KeptKeys> kept_keys = std::make_shared<KeptKeys>();
  // The runs shared with the other cases of the bench process (bench/run_memo.hpp); a context of
  // its own, outside a bench, shares with its copies only.
  std::shared_ptr<RunMemo> runs = std::make_shared<RunMemo>();
  // bench --results: the tables the external code supplied, read against the case's request
  // before any case ran; export --railvv-results: where the model's tables are kept. See results().
  ResultsRoute results_route;

  std::filesystem::path reference(const std::string& relative) const {
    return source_dir / "references" / relative;
  }
  // A deck file of the repository (relative to its root), with the overrides. A file that is not
  // among the case's declared decks is a programming error (std::logic_error).
  deck::Deck load_deck(const std::string& relative) const;
  // A deck written in code, with the overrides.
  deck::Deck parse_deck(std::string_view text, const std::string& name) const;
  // The tables of the case's request: the external code's under `bench --results`, else
  // `model()`'s. `model()` runs when its tables are to be kept: for the export, or under --results
  // as the reference solution of the code-to-code comparison (so a case keeps nothing of its own
  // from inside `model` to tell the two apart: it asks external()).
  ResultTables results(const std::function<ResultTables()>& model) const;
  // Whether the results are an external code's (the case then reports no model-only quantity).
  bool external() const { return results_route.supplied != nullptr; }
};

// The kind an id names by its first part ("validation/coupled/x": validation); std::logic_error
// when it names none.
CaseKind kind_of(const std::string& id);

struct Case {
  std::string id;     // "<kind>/<topic>/<name>", lower case and dashes; names references/<id>.csv
  std::string title;  // one line
  bool quick = false;  // run by `railvv bench --quick` (CI); keep quick cases to seconds
  std::function<Outcome(const CaseContext&)> run;
  std::vector<std::string> decks = {};  // deck files the run reads, relative to the repository root
  // What the case needs from another code to judge its results (docs/external-results.md); empty:
  // the case is not applicable to external results.
  std::function<ResultsRequest(const CaseContext&)> external_request = {};

  // Read from the id, so that the two cannot disagree.
  CaseKind kind() const { return kind_of(id); }
};

// The cases of one topic file, in the order the file lists them.
using CaseTable = std::vector<Case>;

}  // namespace railvv::harness
