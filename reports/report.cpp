#include "reports/report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "model/io/atomic_file.hpp"

namespace railvv::reports {

using harness::CaseResult;
using harness::CheckResult;
using harness::Status;

namespace {

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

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
  s << "measured " << number(k.measured) << " " << k.unit << ", reference " << number(k.reference)
    << " " << k.unit << (k.closed_form ? " (closed form)" : "") << ", deviation "
    << number(k.deviation) << ", tolerance " << k.tolerance_text() << " = " << number(k.allowed)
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

std::string junit_xml(const std::vector<CaseResult>& results, double duration_s) {
  std::size_t tests = 0, failures = 0, errors = 0;
  for (const auto& r : results) {
    tests += r.checks.size() + (r.error.empty() ? 0 : 1);
    errors += r.error.empty() ? 0 : 1;
    for (const auto& k : r.checks) {
      failures += k.status == Status::fail;
      errors += k.status == Status::error;
    }
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites name=\"railvv bench\" tests=\"" << tests << "\" failures=\"" << failures
    << "\" errors=\"" << errors << "\" time=\"" << duration_s << "\">\n";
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
  x << "</testsuites>\n";
  return x.str();
}

std::string markdown_summary(const std::vector<CaseResult>& results) {
  std::ostringstream m;
  m << "# railvv bench\n\n" << count(results, Status::pass) << " passed, "
    << count(results, Status::fail) << " failed, " << count(results, Status::error)
    << " errors, of " << results.size() << " cases.\n\n"
    << "| case | quantity | measured | reference | tolerance | margin | status |\n"
    << "|---|---|---|---|---|---|---|\n";
  for (const auto& r : results) {
    if (!r.error.empty()) m << "| " << r.id << " | - | - | - | - | - | ERROR: " << md_escape(r.error) << " |\n";
    for (const auto& k : r.checks) {
      const bool judged = k.status != Status::error;
      m << "| " << r.id << " | " << md_escape(k.quantity) << " [" << md_escape(k.unit) << "] | "
        << number(k.measured) << " | " << (judged ? number(k.reference) : "-") << " | "
        << md_escape(k.tolerance_text()) << " | "
        << (judged && std::isfinite(k.margin) ? number(100.0 * k.margin) + " %" : "-") << " | "
        << harness::to_string(k.status) << (k.message.empty() ? "" : ": " + md_escape(k.message))
        << " |\n";
    }
  }
  return m.str();
}

std::string html_index(const std::vector<CaseResult>& results, double duration_s) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>railvv bench</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:1200px}table{border-collapse:collapse;"
       "margin:0.5em 0}td,th{border:1px solid #bbb;padding:3px 8px;font-size:90%}th{background:#eee}"
       "td.num{text-align:right;font-family:monospace}.pass{background:#dfd}.fail{background:#fdd}"
       ".error{background:#fcb}img{max-width:100%;border:1px solid #ddd;margin:4px 0}"
       ".prov{color:#555;font-size:85%}h2{border-top:2px solid #ccc;padding-top:0.6em}</style>\n"
    << "</head><body>\n<h1>railvv bench</h1>\n<p>" << count(results, Status::pass) << " passed, "
    << count(results, Status::fail) << " failed, " << count(results, Status::error) << " errors, of "
    << results.size() << " cases, in " << number(duration_s) << " s. "
    << "Margin is the fraction of the tolerance left: 100 % is an exact match, below 0 a failure.</p>\n"
    << "<table><tr><th>case</th><th>quantity</th><th>measured</th><th>reference</th><th>tolerance</th>"
       "<th>margin</th><th>status</th></tr>\n";
  for (const auto& r : results) {
    const std::string anchor = harness::slug(r.id);
    if (!r.error.empty()) {
      h << "<tr class=\"error\"><td><a href=\"#" << anchor << "\">" << xml_escape(r.id)
        << "</a></td><td colspan=\"5\">" << xml_escape(r.error) << "</td><td>ERROR</td></tr>\n";
    }
    for (const auto& k : r.checks) {
      const bool judged = k.status != Status::error;
      h << "<tr class=\"" << css_class(k.status) << "\"><td><a href=\"#" << anchor << "\">"
        << xml_escape(r.id) << "</a></td><td>" << xml_escape(k.quantity) << " [" << xml_escape(k.unit)
        << "]</td><td class=\"num\">" << number(k.measured) << "</td><td class=\"num\">"
        << (judged ? number(k.reference) : "-") << "</td><td>" << xml_escape(k.tolerance_text())
        << "</td><td class=\"num\">"
        << (judged && std::isfinite(k.margin) ? number(100.0 * k.margin) + " %" : "-") << "</td><td>"
        << harness::to_string(k.status) << (k.message.empty() ? "" : ": " + xml_escape(k.message))
        << "</td></tr>\n";
    }
  }
  h << "</table>\n";
  for (const auto& r : results) {
    h << "<h2 id=\"" << harness::slug(r.id) << "\" class=\"" << css_class(r.status) << "\">"
      << xml_escape(r.id) << " &mdash; " << harness::to_string(r.status) << "</h2>\n<p>"
      << xml_escape(r.title) << " (" << harness::to_string(r.kind) << ", " << number(r.duration_s)
      << " s)</p>\n";
    if (!r.error.empty()) h << "<p class=\"error\">" << xml_escape(r.error) << "</p>\n";
    if (!r.checks.empty()) {
      h << "<table><tr><th>quantity</th><th>measured</th><th>reference</th><th>tolerance</th>"
           "<th>status</th><th>rationale</th><th>provenance</th></tr>\n";
      for (const auto& k : r.checks) {
        h << "<tr class=\"" << css_class(k.status) << "\"><td>" << xml_escape(k.quantity) << " ["
          << xml_escape(k.unit) << "]</td><td class=\"num\">" << number(k.measured)
          << "</td><td class=\"num\">" << number(k.reference) << (k.closed_form ? " (closed form)" : "")
          << "</td><td>" << xml_escape(k.tolerance_text()) << "</td><td>" << harness::to_string(k.status)
          << (k.message.empty() ? "" : ": " + xml_escape(k.message)) << "</td><td>"
          << xml_escape(k.rationale) << "</td><td class=\"prov\">" << xml_escape(k.provenance)
          << "</td></tr>\n";
      }
      h << "</table>\n";
    }
    if (!r.reported.empty()) {
      h << "<table><tr><th>reported (not checked)</th><th>value</th><th>unit</th></tr>\n";
      for (const auto& p : r.reported) {
        h << "<tr><td>" << xml_escape(p.quantity) << "</td><td class=\"num\">" << number(p.value)
          << "</td><td>" << xml_escape(p.unit) << "</td></tr>\n";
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
    for (const auto& f : r.figure_files) {
      if (f.size() > 4 && f.substr(f.size() - 4) == ".svg") {
        h << "<p><a href=\"" << xml_escape(f) << "\"><img src=\"" << xml_escape(f) << "\" alt=\""
          << xml_escape(f) << "\"></a></p>\n";
      }
    }
    for (const auto& n : r.notes) h << "<p>" << xml_escape(n) << "</p>\n";
    if (!r.reference_header.empty()) {
      h << "<p class=\"prov\">References: " << xml_escape(r.reference_file) << "<br>";
      for (const auto& line : r.reference_header) h << xml_escape(line) << "<br>";
      h << "</p>\n";
    }
  }
  h << "</body></html>\n";
  return h.str();
}

void write_report(const std::vector<CaseResult>& results, double duration_s,
                  const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "cases");
  nlohmann::json all;
  all["duration_s"] = duration_s;
  all["passed"] = count(results, Status::pass);
  all["failed"] = count(results, Status::fail);
  all["errors"] = count(results, Status::error);
  all["cases"] = nlohmann::json::array();
  for (const auto& r : results) {
    const nlohmann::json j = to_json(r);
    io::write_file_atomically(dir / "cases" / (harness::slug(r.id) + ".json"), j.dump(2) + "\n");
    all["cases"].push_back(j);
  }
  io::write_file_atomically(dir / "results.json", all.dump(2) + "\n");
  io::write_file_atomically(dir / "junit.xml", junit_xml(results, duration_s));
  io::write_file_atomically(dir / "summary.md", markdown_summary(results));
  io::write_file_atomically(dir / "index.html", html_index(results, duration_s));
}

}  // namespace railvv::reports
