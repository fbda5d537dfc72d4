#include "reports/report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "bench/code_to_code.hpp"
#include "model/io/atomic_file.hpp"
#include "reports/claim_bands.hpp"
#include "bench/number_format.hpp"

namespace railvv::reports {

using harness::CaseResult;
using harness::CheckResult;
using harness::Status;

namespace {

// Non-finite numbers are not JSON: they are written as null.
nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string md_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\";
    out += c;
  }
  return out;
}

std::size_t count(const std::vector<CaseResult>& results, Status s) {
  std::size_t n = 0;
  for (const auto& r : results) n += r.status == s;
  return n;
}

std::string check_detail(const CheckResult& k) {
  std::ostringstream s;
  s << "measured " << harness::format_number(k.measured) << " " << k.unit << ", reference " << harness::format_number(k.reference)
    << " " << k.unit << (k.closed_form ? " (closed form)" : "") << ", deviation "
    << harness::format_number(k.deviation) << ", tolerance " << k.tolerance_text() << " = " << harness::format_number(k.allowed)
    << " " << k.unit << ". Rationale: " << k.rationale << ". Provenance: " << k.provenance;
  return s.str();
}

const char* css_class(Status s) {
  switch (s) {
    case Status::pass: return "pass";
    case Status::fail: return "fail";
    case Status::error: return "error";
  }
  return "";
}

// bench --results: the case's external results against railvv's own, a distinct kind of record:
// not a check, no part of the case's status.
nlohmann::json code_to_code_json(const CaseResult& r) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& k : r.code_to_code) {
    out.push_back({{"kind", "code_to_code"},
                   {"quantity", k.quantity},
                   {"unit", k.unit},
                   {"external", json_number(k.measured)},
                   {"railvv", json_number(k.reference)},
                   {"abs_tol", k.abs_tol},
                   {"rel_tol", k.rel_tol},
                   {"allowed", json_number(k.allowed)},
                   {"deviation", json_number(k.deviation)},
                   {"margin", json_number(k.margin)},
                   {"agreement", harness::agreement_text(k)},
                   {"message", k.message},
                   {"rationale", k.rationale},
                   {"provenance", k.provenance}});
  }
  return out;
}

// "case: quantity" of every code-to-code comparison that does not agree.
std::vector<std::string> differing_codes(const std::vector<CaseResult>& results) {
  std::vector<std::string> out;
  for (const auto& r : results) {
    for (const auto& k : r.code_to_code) {
      if (k.status != Status::pass) out.push_back(r.id + ": " + k.quantity);
    }
  }
  return out;
}

std::size_t code_to_code_count(const std::vector<CaseResult>& results) {
  std::size_t n = 0;
  for (const auto& r : results) n += r.code_to_code.size();
  return n;
}

}  // namespace

nlohmann::json to_json(const CaseResult& r) {
  nlohmann::json j;
  j["id"] = r.id;
  j["title"] = r.title;
  j["kind"] = harness::to_string(r.kind);
  j["status"] = harness::to_string(r.status);
  j["duration_s"] = r.duration_s;
  j["error"] = r.error;
  j["reference_file"] = r.reference_file;
  j["reference_header"] = r.reference_header;
  j["references"] = r.reference_kind;
  j["configuration"] = harness::to_string(r.configuration);
  if (!r.kept_keys.empty()) j["kept_keys"] = r.kept_keys;
  j["checks"] = nlohmann::json::array();
  for (const auto& k : r.checks) {
    j["checks"].push_back({{"quantity", k.quantity},
                           {"unit", k.unit},
                           {"measured", json_number(k.measured)},
                           {"reference", json_number(k.reference)},
                           {"closed_form", k.closed_form},
                           {"abs_tol", k.abs_tol},
                           {"rel_tol", k.rel_tol},
                           {"allowed", json_number(k.allowed)},
                           {"deviation", json_number(k.deviation)},
                           {"margin", json_number(k.margin)},
                           {"status", harness::to_string(k.status)},
                           {"message", k.message},
                           {"rationale", k.rationale},
                           {"provenance", k.provenance}});
  }
  if (!r.code_to_code.empty()) j["code_to_code"] = code_to_code_json(r);
  j["reported"] = nlohmann::json::array();
  for (const auto& p : r.reported) {
    j["reported"].push_back({{"quantity", p.quantity}, {"value", json_number(p.value)}, {"unit", p.unit}});
  }
  j["tables"] = nlohmann::json::array();
  for (const auto& t : r.tables) {
    j["tables"].push_back({{"name", t.name}, {"title", t.title}, {"columns", t.columns}, {"rows", t.rows}});
  }
  j["notes"] = r.notes;
  j["figures"] = r.figure_files;
  return j;
}

namespace {

// A figure as the runner drew it: figures/<slug>/<name>.png and .svg, one entry per name.
struct FigureFiles {
  std::string name;
  std::string svg, png;  // relative to the report; either may be empty
};

std::vector<FigureFiles> figures_of(const CaseResult& r) {
  std::vector<FigureFiles> out;
  for (const auto& f : r.figure_files) {
    const std::filesystem::path p(f);
    const std::string name = p.stem().string();
    auto it = std::find_if(out.begin(), out.end(), [&](const FigureFiles& x) { return x.name == name; });
    if (it == out.end()) it = out.insert(out.end(), FigureFiles{name, "", ""});
    (p.extension() == ".svg" ? it->svg : it->png) = f;
  }
  return out;
}

std::string figure_anchor(const CaseResult& r, const FigureFiles& f) { return harness::slug(r.id) + "--" + f.name; }

// SVG where the browser shows it, the PNG beside it otherwise; a click opens the SVG.
void write_figure(std::ostringstream& h, const CaseResult& r, const FigureFiles& f) {
  const std::string main = f.svg.empty() ? f.png : f.svg;
  h << "<figure id=\"" << xml_escape(figure_anchor(r, f)) << "\"><a href=\"" << xml_escape(main) << "\"><picture>";
  if (!f.svg.empty()) h << "<source srcset=\"" << xml_escape(f.svg) << "\" type=\"image/svg+xml\">";
  h << "<img src=\"" << xml_escape(f.png.empty() ? f.svg : f.png) << "\" alt=\"" << xml_escape(f.name)
    << "\"></picture></a><figcaption>" << xml_escape(f.name) << "</figcaption></figure>\n";
}

bool failing(Status s) { return s != Status::pass; }

// A claim of the paper: a check whose reference is a number the paper published (its check table's
// references are the paper's).
bool is_claim(const CaseResult& r, const CheckResult& k) {
  // An ERROR without a rationale is a measurement without a row: no claim at all.
  // A band check (reports/claim_bands.hpp) is about a claim, not one of the paper's.
  const std::string band_suffix = "_paper_inside_band";
  const bool band_check = k.quantity.size() > band_suffix.size() &&
                          k.quantity.compare(k.quantity.size() - band_suffix.size(), band_suffix.size(), band_suffix) == 0;
  return r.reference_kind == "paper" && !k.closed_form && !band_check &&
         (k.status != Status::error || !k.rationale.empty());
}

std::string case_link(const CaseResult& r) {
  return "<a href=\"#" + xml_escape(harness::slug(r.id)) + "\">" + xml_escape(r.id) + "</a>";
}

std::string figure_link(const CaseResult& r) {
  const auto figures = figures_of(r);
  if (figures.empty()) return "-";
  return "<a href=\"#" + xml_escape(figure_anchor(r, figures.front())) + "\">" + xml_escape(figures.front().name) +
         "</a>" + (figures.size() > 1 ? " (+" + std::to_string(figures.size() - 1) + ")" : "");
}

std::string margin_text(const CheckResult& k) {
  return k.status != Status::error && std::isfinite(k.margin) ? harness::format_number(100.0 * k.margin, 3) + " %" : "-";
}

std::string status_text(const CheckResult& k) {
  return std::string(harness::to_string(k.status)) + (k.message.empty() ? "" : ": " + k.message);
}

// A claim's band under uncertainty, as its case recorded it, or "not swept".
std::string band_under_uncertainty(const CaseResult& r, const CheckResult& claim) {
  const auto band = find_claim_band(r, claim.quantity);
  if (!band) return "not swept";
  return band->band_text() + " (" + std::to_string(band->points) + " of " + std::to_string(band->points_total) +
         " points; paper " + (band->paper_inside ? "inside" : "outside") + "; dominant " + band->dominant_input + ")";
}

// A claim's verdict: the check's status and, when swept, what its band says.
std::string claim_status(const CaseResult& r, const CheckResult& claim) {
  const auto band = find_claim_band(r, claim.quantity);
  return status_text(claim) + (band ? ": " + claim_verdict(claim, band) : "");
}

void write_kind_summary(std::ostringstream& h, const std::vector<CaseResult>& results) {
  h << "<table class=\"summary\"><tr><th rowspan=\"2\">kind</th><th colspan=\"4\">cases</th>"
       "<th colspan=\"4\">checks</th></tr>\n<tr><th>all</th><th>passed</th><th>failed</th><th>errors</th>"
       "<th>all</th><th>passed</th><th>failed</th><th>errors</th></tr>\n";
  for (const auto kind : {harness::CaseKind::verification, harness::CaseKind::validation,
                          harness::CaseKind::calibration}) {
    std::array<std::size_t, 3> cases{}, checks{};
    for (const auto& r : results) {
      if (r.kind != kind) continue;
      ++cases[static_cast<int>(r.status)];
      for (const auto& k : r.checks) ++checks[static_cast<int>(k.status)];
    }
    const auto cell = [](std::size_t n, const char* cls) {
      return std::string("<td class=\"num") + (n ? std::string(" ") + cls : "") + "\">" + std::to_string(n) + "</td>";
    };
    h << "<tr><th>" << harness::to_string(kind) << "</th>" << cell(cases[0] + cases[1] + cases[2], "")
      << cell(cases[0], "pass") << cell(cases[1], "fail") << cell(cases[2], "error")
      << cell(checks[0] + checks[1] + checks[2], "") << cell(checks[0], "pass") << cell(checks[1], "fail")
      << cell(checks[2], "error") << "</tr>\n";
  }
  h << "</table>\n";
}

void write_regressions(std::ostringstream& h, const RegressionComparison& cmp) {
  h << "<h2 id=\"regressions\">Regressions against the baseline</h2>\n<p>" << xml_escape(cmp.summary())
    << ". A quantity moved when |current &minus; baseline| &gt; tolerance &middot; max(|baseline|, |current|, "
       "the check's tolerance band) and, for a quantity zero in theory, beyond the absolute scale its case declares; "
       "timings are shown, never compared.</p>\n";
  if (cmp.changes.empty() && cmp.removed_cases.empty() && cmp.added_cases.empty()) {
    h << "<p class=\"pass\">Nothing moved.</p>\n";
    return;
  }
  h << "<table><tr><th>change</th><th>case</th><th>quantity</th><th>baseline</th><th>current</th>"
       "<th>relative change</th></tr>\n";
  for (const auto& c : cmp.changes) {
    const int p = harness::precision_to_tell(c.baseline.value, c.current.value);
    const auto shown = [&](const RecordedQuantity& q, bool present) {
      return present ? harness::format_number(q.value, p) + " " + xml_escape(q.unit) + " (" + q.verdict + ")" : std::string("-");
    };
    const double rel = c.relative_change();
    h << "<tr class=\"" << (c.kind == QuantityChange::Kind::added ? "" : "fail") << "\"><td>" << to_string(c.kind)
      << "</td><td><a href=\"#" << xml_escape(harness::slug(c.case_id)) << "\">" << xml_escape(c.case_id)
      << "</a></td><td>" << xml_escape(c.quantity()) << "</td><td class=\"num\">"
      << shown(c.baseline, c.kind != QuantityChange::Kind::added) << "</td><td class=\"num\">"
      << shown(c.current, c.kind != QuantityChange::Kind::removed) << "</td><td class=\"num\">"
      << (std::isfinite(rel) ? harness::format_number(rel, 3) : "-") << "</td></tr>\n";
  }
  for (const auto& id : cmp.removed_cases) {
    h << "<tr class=\"fail\"><td>removed</td><td>" << xml_escape(id) << "</td><td colspan=\"4\">the whole case</td></tr>\n";
  }
  for (const auto& id : cmp.added_cases) {
    h << "<tr><td>added</td><td>" << xml_escape(id) << "</td><td colspan=\"4\">not in the baseline</td></tr>\n";
  }
  h << "</table>\n";
}

void write_failing(std::ostringstream& h, const std::vector<CaseResult>& results) {
  std::ostringstream rows;
  std::size_t n = 0;
  for (const auto& r : results) {
    if (!r.error.empty()) {
      ++n;
      rows << "<tr class=\"error\"><td>" << case_link(r) << "</td><td colspan=\"5\">" << xml_escape(r.error)
           << "</td><td>ERROR</td><td>" << figure_link(r) << "</td></tr>\n";
    }
    for (const auto& k : r.checks) {
      if (!failing(k.status)) continue;
      ++n;
      rows << "<tr class=\"" << css_class(k.status) << "\"><td>" << case_link(r) << "</td><td>"
           << xml_escape(k.quantity) << " [" << xml_escape(k.unit) << "]</td><td class=\"num\">"
           << harness::format_number(k.measured) << "</td><td class=\"num\">"
           << (k.status != Status::error ? harness::format_number(k.reference) : "-") << "</td><td>"
           << xml_escape(k.tolerance_text()) << "</td><td class=\"num\">" << margin_text(k) << "</td><td>"
           << xml_escape(status_text(k)) << "</td><td>" << figure_link(r) << "</td></tr>\n";
    }
  }
  h << "<h2 id=\"failing\">Failing checks (" << n << ")</h2>\n";
  if (n == 0) {
    h << "<p class=\"pass\">Every check passes.</p>\n";
    return;
  }
  h << "<table><tr><th>case</th><th>quantity</th><th>measured</th><th>reference</th><th>tolerance</th>"
       "<th>margin</th><th>status</th><th>figure</th></tr>\n"
    << rows.str() << "</table>\n";
}

void write_claims(std::ostringstream& h, const std::vector<CaseResult>& results) {
  h << "<h2 id=\"claims\">The paper's claims</h2>\n";
  std::ostringstream rows;
  std::size_t n = 0;
  for (const auto& r : results) {
    for (const auto& k : r.checks) {
      if (!is_claim(r, k)) continue;
      ++n;
      rows << "<tr class=\"" << css_class(k.status) << "\"><td>" << xml_escape(k.quantity) << " ["
           << xml_escape(k.unit) << "]<br><span class=\"prov\">" << case_link(r) << ": "
           << xml_escape(k.provenance) << "</span></td><td class=\"num\">" << harness::format_number(k.reference) << " "
           << xml_escape(k.tolerance_text()) << "</td><td class=\"num\">"
           << (k.status != Status::error ? harness::format_number(k.measured) : "-") << "</td><td>"
           << xml_escape(band_under_uncertainty(r, k)) << "</td><td>" << xml_escape(claim_status(r, k)) << "</td><td>"
           << figure_link(r) << "</td></tr>\n";
    }
  }
  if (n == 0) {
    h << "<p>No case with the paper's references ran in this selection.</p>\n";
    return;
  }
  h << "<p>Each check with a reference number the paper published. The model's value is at the nominal "
       "reading of the paper's configuration. The band under uncertainty is the model's range (fast integrator) over "
       "the readings of the inputs the paper leaves open (references/validation/input_ranges.csv: each input one at a "
       "time and a Latin hypercube over all of them), computed by the failing cases; it is not a tolerance. Verdict: "
       "met (the nominal check passes), explained by the input whose readings alone reach the paper's value, or not "
       "reachable within the ranges.</p>\n"
    << "<table><tr><th>claim</th><th>paper</th><th>model (nominal)</th><th>band under uncertainty</th>"
       "<th>verdict</th><th>figure</th></tr>\n"
    << rows.str() << "</table>\n";
}

// "analytic", or "paper, paper configuration only" where `bench --deck` kept the case on the
// paper's decks.
std::string references_text(const CaseResult& r) {
  std::string s = r.reference_kind.empty() ? "-" : r.reference_kind;
  if (r.configuration == harness::Configuration::paper_only || r.configuration == harness::Configuration::own) {
    s += std::string(", ") + harness::to_string(r.configuration);
  }
  return s;
}

// With `bench --results`: the external results against railvv's own on the same scenarios.
void write_code_to_code(std::ostringstream& h, const std::vector<CaseResult>& results, const RunContext& run) {
  if (!run.system_under_test) return;
  const std::vector<std::string> differing = differing_codes(results);
  h << "<h2 id=\"code-to-code\">Code-to-code comparison with railvv</h2>\n<p>Not a verdict: "
    << xml_escape(run.system_under_test->code) << "'s results against railvv's own on the same scenarios, with the "
    << "tolerance each case argues for two correct codes of this model. " << code_to_code_count(results) - differing.size()
    << " of " << code_to_code_count(results) << " quantities agree";
  for (std::size_t i = 0; i < differing.size(); ++i) h << (i ? ", " : "; differ: ") << xml_escape(differing[i]);
  h << ".</p>\n<table><tr><th>case</th><th>quantity</th><th>" << xml_escape(run.system_under_test->code)
    << " (supplied)</th><th>railvv</th><th>tolerance</th><th>margin</th><th>code to code</th><th>why this tolerance</th></tr>\n";
  for (const auto& r : results) {
    for (const auto& k : r.code_to_code) {
      h << "<tr class=\"" << css_class(k.status) << "\"><td>" << case_link(r) << "</td><td>" << xml_escape(k.quantity)
        << " [" << xml_escape(k.unit) << "]</td><td class=\"num\">" << harness::format_number(k.measured)
        << "</td><td class=\"num\">" << harness::format_number(k.reference) << "</td><td>"
        << xml_escape(k.tolerance_text()) << "</td><td class=\"num\">" << margin_text(k) << "</td><td>"
        << harness::agreement_text(k) << (k.message.empty() ? "" : ": " + xml_escape(k.message)) << "</td><td>"
        << xml_escape(k.rationale) << "</td></tr>\n";
    }
  }
  h << "</table>\n";
}

void write_all_checks(std::ostringstream& h, const std::vector<CaseResult>& results) {
  h << "<h2 id=\"checks\">Every check</h2>\n<p>Margin is the fraction of the tolerance left: 100 % is an exact "
       "match, below 0 a failure. References: analytic (closed forms and exact properties of the configuration "
       "the case ran), paper (the paper's published numbers) or measured (on a given configuration).</p>\n"
       "<table><tr><th>case</th><th>quantity</th><th>measured</th><th>reference</th>"
       "<th>tolerance</th><th>margin</th><th>references</th><th>status</th></tr>\n";
  for (const auto& r : results) {
    if (!r.error.empty()) {
      h << "<tr class=\"error\"><td>" << case_link(r) << "</td><td colspan=\"5\">" << xml_escape(r.error)
        << "</td><td>" << xml_escape(references_text(r)) << "</td><td>ERROR</td></tr>\n";
    }
    for (const auto& k : r.checks) {
      h << "<tr class=\"" << css_class(k.status) << "\"><td>" << case_link(r) << "</td><td>"
        << xml_escape(k.quantity) << " [" << xml_escape(k.unit) << "]</td><td class=\"num\">"
        << harness::format_number(k.measured) << "</td><td class=\"num\">"
        << (k.status != Status::error ? harness::format_number(k.reference) : "-") << "</td><td>"
        << xml_escape(k.tolerance_text()) << "</td><td class=\"num\">" << margin_text(k) << "</td><td>"
        << xml_escape(references_text(r)) << "</td><td>" << xml_escape(status_text(k)) << "</td></tr>\n";
    }
  }
  h << "</table>\n";
}

void write_case_section(std::ostringstream& h, const CaseResult& r) {
  h << "<section id=\"" << xml_escape(harness::slug(r.id)) << "\"><h2 class=\"" << css_class(r.status) << "\">"
    << xml_escape(r.id) << " &mdash; " << harness::to_string(r.status) << "</h2>\n<p>" << xml_escape(r.title)
    << " (" << harness::to_string(r.kind) << ", " << harness::format_number(r.duration_s, 3) << " s; references: "
    << xml_escape(r.reference_kind.empty() ? "-" : r.reference_kind) << ")</p>\n";
  if (r.configuration == harness::Configuration::paper_only) {
    h << "<p><b>paper configuration only</b>: its references hold for the paper's configuration, so it ran on the "
         "paper's decks, not on the user's.</p>\n";
  } else if (r.configuration == harness::Configuration::own) {
    h << "<p><b>own configuration</b>: the case reads no deck (what it checks fixes its configuration), so the "
         "user's deck does not change it.</p>\n";
  } else if (r.configuration == harness::Configuration::user) {
    h << "<p>Ran on the user's configuration.</p>\n";
  }
  if (!r.error.empty()) h << "<p class=\"error\">" << xml_escape(r.error) << "</p>\n";
  if (!r.checks.empty()) {
    h << "<table><tr><th>quantity</th><th>measured</th><th>reference</th><th>tolerance</th>"
         "<th>status</th><th>rationale</th><th>provenance</th></tr>\n";
    for (const auto& k : r.checks) {
      h << "<tr class=\"" << css_class(k.status) << "\"><td>" << xml_escape(k.quantity) << " ["
        << xml_escape(k.unit) << "]</td><td class=\"num\">" << harness::format_number(k.measured) << "</td><td class=\"num\">"
        << harness::format_number(k.reference) << (k.closed_form ? " (closed form)" : "") << "</td><td>"
        << xml_escape(k.tolerance_text()) << "</td><td>" << xml_escape(status_text(k)) << "</td><td>"
        << xml_escape(k.rationale) << "</td><td class=\"prov\">" << xml_escape(k.provenance) << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  if (!r.reported.empty()) {
    h << "<table><tr><th>reported (not checked)</th><th>value</th><th>unit</th></tr>\n";
    for (const auto& p : r.reported) {
      h << "<tr><td>" << xml_escape(p.quantity) << "</td><td class=\"num\">" << harness::format_number(p.value) << "</td><td>"
        << xml_escape(p.unit) << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  for (const auto& t : r.tables) {
    h << "<p><b>" << xml_escape(t.title) << "</b></p><table><tr>";
    for (const auto& c : t.columns) h << "<th>" << xml_escape(c) << "</th>";
    h << "</tr>\n";
    for (const auto& row : t.rows) {
      h << "<tr>";
      for (const auto& cell : row) h << "<td class=\"num\">" << xml_escape(cell) << "</td>";
      h << "</tr>\n";
    }
    h << "</table>\n";
  }
  for (const auto& f : figures_of(r)) write_figure(h, r, f);
  for (const auto& n : r.notes) h << "<p>" << xml_escape(n) << "</p>\n";
  if (!r.reference_header.empty()) {
    h << "<p class=\"prov\">References: " << xml_escape(r.reference_file) << "<br>";
    for (const auto& line : r.reference_header) h << xml_escape(line) << "<br>";
    h << "</p>\n";
  }
  h << "</section>\n";
}

// With `bench --results`: whose results the checks judge, and the cases that take none.
std::string system_under_test_html(const RunContext& run) {
  if (!run.system_under_test) return "";
  const harness::SystemUnderTest& s = *run.system_under_test;
  std::string h = "<p class=\"sut\"><b>System under test:</b> " + xml_escape(s.code) + " " + xml_escape(s.version) +
                  ", run by " + xml_escape(s.run_by) + " (results " + xml_escape(s.folder.string()) + ")" +
                  (s.notes.empty() ? "" : ". " + xml_escape(s.notes)) +
                  ". The checks judge its results; railvv's model ran on the same scenarios only as the reference "
                  "of the code-to-code comparison, which is no part of the verdicts.</p>\n<p>Not applicable to external "
                  "results (not run, not failed): ";
  for (std::size_t i = 0; i < run.not_applicable.size(); ++i) h += (i ? ", " : "") + xml_escape(run.not_applicable[i]);
  return h + (run.not_applicable.empty() ? "none" : "") + ".</p>\n";
}

// With `bench --deck`: which cases ran on the user's configuration and which did not.
std::string user_deck_line(const std::vector<CaseResult>& results, const RunContext& run) {
  if (run.user_deck.empty()) return "";
  std::size_t user = 0, paper_only = 0, own = 0;
  for (const auto& r : results) {
    user += r.configuration == harness::Configuration::user;
    paper_only += r.configuration == harness::Configuration::paper_only;
    own += r.configuration == harness::Configuration::own;
  }
  return "<p>Configuration: " + xml_escape(run.user_deck.string()) + " over the cases' decks: " +
         std::to_string(user) + " on it (analytic references), " + std::to_string(paper_only) +
         " paper configuration only (the paper's or measured references, run on the paper's decks), " +
         std::to_string(own) + " on their own configuration (they read no deck).</p>\n";
}

std::size_t check_count(const std::vector<CaseResult>& results, Status s) {
  std::size_t n = 0;
  for (const auto& r : results) {
    for (const auto& k : r.checks) n += k.status == s;
  }
  return n;
}

// summary.md's check tables: a header, then a row per check or per case that threw.
constexpr const char* kMarkdownChecksHeader =
    "| case | quantity | measured | reference | tolerance | margin | references | status |\n"
    "|---|---|---|---|---|---|---|---|\n";

std::string markdown_error_row(const CaseResult& r) {
  return "| " + r.id + " | - | - | - | - | - | " + md_escape(references_text(r)) + " | ERROR: " + md_escape(r.error) +
         " |\n";
}

std::string markdown_check_row(const CaseResult& r, const CheckResult& k) {
  return "| " + r.id + " | " + md_escape(k.quantity) + " [" + md_escape(k.unit) + "] | " +
         harness::format_number(k.measured) + " | " +
         (k.status != Status::error ? harness::format_number(k.reference) : "-") + " | " +
         md_escape(k.tolerance_text()) + " | " + margin_text(k) + " | " + md_escape(references_text(r)) + " | " +
         md_escape(status_text(k)) + " |\n";
}

// With `bench --results`: the external results against railvv's own on the same scenarios.
std::string markdown_code_to_code(const std::vector<CaseResult>& results, const RunContext& run) {
  const std::vector<std::string> differing = differing_codes(results);
  std::ostringstream m;
  m << "## Code-to-code comparison with railvv\n\nNot a verdict: " << md_escape(run.system_under_test->code)
    << "'s results against railvv's own on the same scenarios. " << code_to_code_count(results) - differing.size()
    << " of " << code_to_code_count(results) << " quantities agree";
  for (std::size_t i = 0; i < differing.size(); ++i) m << (i ? ", " : "; differ: ") << md_escape(differing[i]);
  m << ".\n\n| case | quantity | " << md_escape(run.system_under_test->code)
    << " (supplied) | railvv | tolerance | margin | code to code |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : results) {
    for (const auto& k : r.code_to_code) {
      m << "| " << r.id << " | " << md_escape(k.quantity) << " [" << md_escape(k.unit) << "] | "
        << harness::format_number(k.measured) << " | " << harness::format_number(k.reference) << " | "
        << md_escape(k.tolerance_text()) << " | " << margin_text(k) << " | " << harness::agreement_text(k)
        << (k.message.empty() ? "" : ": " + md_escape(k.message)) << " |\n";
    }
  }
  return m.str() + "\n";
}

}  // namespace

std::string junit_xml(const std::vector<CaseResult>& results, const RunContext& run) {
  std::size_t tests = 0, failures = 0, errors = 0;
  for (const auto& r : results) {
    tests += r.checks.size() + (r.error.empty() ? 0 : 1);
    errors += r.error.empty() ? 0 : 1;
    for (const auto& k : r.checks) {
      failures += k.status == Status::fail;
      errors += k.status == Status::error;
    }
  }
  std::vector<const QuantityChange*> regressions;
  if (run.regression) {
    for (const auto& c : run.regression->changes) {
      if (c.kind != QuantityChange::Kind::added) regressions.push_back(&c);
    }
    // One passing test case says that the comparison ran.
    tests += 1 + regressions.size() + run.regression->removed_cases.size();
    failures += regressions.size() + run.regression->removed_cases.size();
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites name=\"railvv bench\" tests=\"" << tests << "\" failures=\"" << failures
    << "\" errors=\"" << errors << "\" time=\"" << run.duration_s << "\">\n";
  for (const auto& r : results) {
    std::size_t f = 0, e = r.error.empty() ? 0 : 1;
    for (const auto& k : r.checks) {
      f += k.status == Status::fail;
      e += k.status == Status::error;
    }
    x << "  <testsuite name=\"" << xml_escape(r.id) << "\" tests=\""
      << r.checks.size() + (r.error.empty() ? 0 : 1) << "\" failures=\"" << f << "\" errors=\"" << e
      << "\" time=\"" << r.duration_s << "\">\n";
    const std::string classname = xml_escape(harness::slug(r.id));
    if (!r.error.empty()) {
      x << "    <testcase classname=\"" << classname << "\" name=\"run\" time=\"" << r.duration_s
        << "\">\n      <error message=\"" << xml_escape(r.error) << "\"/>\n    </testcase>\n";
    }
    for (const auto& k : r.checks) {
      x << "    <testcase classname=\"" << classname << "\" name=\"" << xml_escape(k.quantity) << "\">";
      if (k.status == Status::fail) {
        x << "\n      <failure message=\"" << xml_escape(check_detail(k)) << "\" type=\"tolerance\">"
          << xml_escape(check_detail(k)) << "</failure>\n    ";
      } else if (k.status == Status::error) {
        x << "\n      <error message=\"" << xml_escape(k.message) << "\"/>\n    ";
      } else {
        x << "<system-out>" << xml_escape(check_detail(k)) << "</system-out>";
      }
      x << "</testcase>\n";
    }
    x << "  </testsuite>\n";
  }
  if (run.regression) {
    const auto& cmp = *run.regression;
    const std::size_t failed = regressions.size() + cmp.removed_cases.size();
    x << "  <testsuite name=\"regression\" tests=\"" << 1 + failed << "\" failures=\"" << failed
      << "\" errors=\"0\">\n    <testcase classname=\"regression\" name=\"regression/baseline\"><system-out>"
      << xml_escape(cmp.summary()) << "</system-out></testcase>\n";
    for (const QuantityChange* c : regressions) {
      const int p = harness::precision_to_tell(c->baseline.value, c->current.value);
      const std::string detail =
          c->kind == QuantityChange::Kind::removed
              ? "removed: baseline " + harness::format_number(c->baseline.value) + " " + c->baseline.unit + ", not in this run"
              : "moved: baseline " + harness::format_number(c->baseline.value, p) + " " + c->unit() + " (" +
                    c->baseline.verdict + "), current " + harness::format_number(c->current.value, p) + " " + c->unit() +
                    " (" + c->current.verdict + "), relative change " + harness::format_number(c->relative_change(), 3) +
                    ", tolerance " + harness::format_number(cmp.tolerance);
      x << "    <testcase classname=\"regression\" name=\"" << xml_escape(c->test_name()) << "\">\n      <failure message=\""
        << xml_escape(detail) << "\" type=\"" << to_string(c->kind) << "\">" << xml_escape(detail)
        << "</failure>\n    </testcase>\n";
    }
    for (const auto& id : cmp.removed_cases) {
      x << "    <testcase classname=\"regression\" name=\"" << xml_escape("regression/" + id)
        << "\">\n      <failure message=\"removed: the case is in the baseline and no longer in the bench\" "
           "type=\"removed\"/>\n    </testcase>\n";
    }
    x << "  </testsuite>\n";
  }
  x << "</testsuites>\n";
  return x.str();
}

std::string markdown_summary(const std::vector<CaseResult>& results, const RunContext& run) {
  std::ostringstream m;
  m << "# railvv bench\n\n" << count(results, Status::pass) << " passed, "
    << count(results, Status::fail) << " failed, " << count(results, Status::error)
    << " errors, of " << results.size() << " cases.\n\n";
  if (run.system_under_test) {
    const harness::SystemUnderTest& s = *run.system_under_test;
    m << "System under test: " << md_escape(s.code) << " " << md_escape(s.version) << ", run by " << md_escape(s.run_by)
      << " (results " << md_escape(s.folder.string()) << ")" << (s.notes.empty() ? "" : ". " + md_escape(s.notes))
      << ". Not applicable to external results (not run, not failed): ";
    for (std::size_t i = 0; i < run.not_applicable.size(); ++i) m << (i ? ", " : "") << md_escape(run.not_applicable[i]);
    m << (run.not_applicable.empty() ? "none" : "") << ".\n\n";
  }
  if (!run.user_deck.empty()) {
    m << "Configuration: " << md_escape(run.user_deck.string()) << "; cases marked \"paper configuration only\" ran on "
      << "the paper's decks.\n\n";
  }
  if (run.regression) {
    m << "Regressions " << md_escape(run.regression->summary()) << ".\n\n";
    if (!run.regression->changes.empty()) {
      m << "| change | case | quantity | baseline | current |\n|---|---|---|---|---|\n";
      for (const auto& c : run.regression->changes) {
        const int p = harness::precision_to_tell(c.baseline.value, c.current.value);
        m << "| " << to_string(c.kind) << " | " << c.case_id << " | " << md_escape(c.quantity()) << " | "
          << (c.kind == QuantityChange::Kind::added ? "-" : harness::format_number(c.baseline.value, p)) << " | "
          << (c.kind == QuantityChange::Kind::removed ? "-" : harness::format_number(c.current.value, p)) << " |\n";
      }
      m << "\n";
    }
  }
  // In the HTML report's order (html_index): what fails and the paper's claims first, the rest after.
  std::ostringstream failing_rows;
  std::size_t failing_count = 0;
  for (const auto& r : results) {
    if (!r.error.empty()) {
      ++failing_count;
      failing_rows << markdown_error_row(r);
    }
    for (const auto& k : r.checks) {
      if (!failing(k.status)) continue;
      ++failing_count;
      failing_rows << markdown_check_row(r, k);
    }
  }
  m << "## Failing checks (" << failing_count << ")\n\n";
  if (failing_count == 0) {
    m << "Every check passes.\n\n";
  } else {
    m << kMarkdownChecksHeader << failing_rows.str() << "\n";
  }
  std::ostringstream claim_rows;
  for (const auto& r : results) {
    for (const auto& k : r.checks) {
      if (!is_claim(r, k)) continue;
      claim_rows << "| " << md_escape(k.quantity) << " [" << md_escape(k.unit) << "] | " << r.id << " | "
                 << harness::format_number(k.reference) << " " << md_escape(k.tolerance_text()) << " | "
                 << (k.status != Status::error ? harness::format_number(k.measured) : "-") << " | "
                 << md_escape(band_under_uncertainty(r, k)) << " | " << md_escape(claim_status(r, k)) << " |\n";
    }
  }
  m << "## The paper's claims\n\n";
  if (claim_rows.str().empty()) {
    m << "No case with the paper's references ran in this selection.\n\n";
  } else {
    m << "| claim | case | paper | model (nominal) | band under uncertainty | verdict |\n|---|---|---|---|---|---|\n"
      << claim_rows.str() << "\n";
  }
  if (run.system_under_test) m << markdown_code_to_code(results, run);
  m << "## Every check\n\n" << kMarkdownChecksHeader;
  for (const auto& r : results) {
    if (!r.error.empty()) m << markdown_error_row(r);
    for (const auto& k : r.checks) m << markdown_check_row(r, k);
  }
  return m.str();
}

std::string html_index(const std::vector<CaseResult>& results, const RunContext& run) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>railvv bench</title>\n"
    << "<style>body{font-family:sans-serif;margin:1.5em auto;padding:0 1em;max-width:1100px;line-height:1.35}"
       "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:3px 8px;font-size:90%;"
       "vertical-align:top}th{background:#eee;text-align:left}td.num{text-align:right;font-family:monospace;"
       "white-space:nowrap}.pass{background:#dfd}.fail{background:#fdd}.error{background:#fcb}"
       "figure{margin:0.8em 0;max-width:900px}figure img{width:100%;height:auto;border:1px solid #ddd}"
       "figcaption{color:#555;font-size:85%}.prov{color:#555;font-size:85%}nav{margin:0.5em 0 1em}"
       "nav a{margin-right:1em}section>h2{border-top:2px solid #ccc;padding-top:0.6em}"
       "table.summary td.num{min-width:3em}</style>\n"
    << "</head><body>\n<h1>railvv bench</h1>\n<p>" << results.size() << (results.size() == 1 ? " case" : " cases")
    << (run.quick ? " (quick)" : "")
    << ": " << count(results, Status::pass) << " passed, " << count(results, Status::fail) << " failed, "
    << count(results, Status::error) << " errors; " << check_count(results, Status::pass) << " of "
    << check_count(results, Status::pass) + check_count(results, Status::fail) + check_count(results, Status::error)
    << " checks pass. Run in " << harness::format_number(run.duration_s, 3) << " s.</p>\n"
    << system_under_test_html(run) << user_deck_line(results, run) << "<nav><a href=\"#failing\">failing checks</a>"
    << (run.regression ? "<a href=\"#regressions\">regressions</a>" : "")
    << "<a href=\"#claims\">the paper's claims</a>"
    << (run.system_under_test ? "<a href=\"#code-to-code\">code to code</a>" : "") << "<a href=\"#checks\">every check</a><a href=\"#cases\">cases</a></nav>\n";
  write_kind_summary(h, results);
  if (run.regression) write_regressions(h, *run.regression);
  write_failing(h, results);
  write_claims(h, results);
  write_code_to_code(h, results, run);
  write_all_checks(h, results);
  h << "<h2 id=\"cases\">Cases</h2>\n";
  for (const auto& r : results) {
    if (failing(r.status)) write_case_section(h, r);
  }
  for (const auto& r : results) {
    if (!failing(r.status)) write_case_section(h, r);
  }
  h << "</body></html>\n";
  return h.str();
}

void write_report(const std::vector<CaseResult>& results, const RunContext& run, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "cases");
  nlohmann::json all;
  all["duration_s"] = run.duration_s;
  all["quick"] = run.quick;
  if (!run.user_deck.empty()) all["deck"] = run.user_deck.string();
  all["passed"] = count(results, Status::pass);
  all["failed"] = count(results, Status::fail);
  all["errors"] = count(results, Status::error);
  all["runs"] = {{"computed", run.runs_computed}, {"shared", run.runs_shared}};
  if (run.system_under_test) {
    const harness::SystemUnderTest& s = *run.system_under_test;
    all["system_under_test"] = {{"code", s.code}, {"version", s.version}, {"run_by", s.run_by}, {"notes", s.notes},
                                {"results", s.folder.string()}};
    all["not_applicable_to_external_results"] = run.not_applicable;
    all["code_to_code"] = {{"compared", code_to_code_count(results)}, {"differing", differing_codes(results)}};
  }
  all["cases"] = nlohmann::json::array();
  for (const auto& r : results) {
    const nlohmann::json j = to_json(r);
    io::write_file_atomically(dir / "cases" / (harness::slug(r.id) + ".json"), j.dump(2) + "\n");
    all["cases"].push_back(j);
  }
  if (run.regression) {
    nlohmann::json changes = nlohmann::json::array();
    for (const auto& c : run.regression->changes) {
      changes.push_back({{"change", to_string(c.kind)}, {"case", c.case_id}, {"quantity", c.quantity()},
                         {"baseline", json_number(c.baseline.value)}, {"current", json_number(c.current.value)}});
    }
    all["regression"] = {{"baseline", run.regression->baseline_file.string()},
                         {"tolerance", run.regression->tolerance},
                         {"changes", changes},
                         {"removed_cases", run.regression->removed_cases},
                         {"added_cases", run.regression->added_cases},
                         {"not_run", run.regression->not_run}};
  }
  io::write_file_atomically(dir / "results.json", all.dump(2) + "\n");
  io::write_file_atomically(dir / "junit.xml", junit_xml(results, run));
  io::write_file_atomically(dir / "summary.md", markdown_summary(results, run));
  io::write_file_atomically(dir / "index.html", html_index(results, run));
}

}  // namespace railvv::reports
