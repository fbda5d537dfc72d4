#include "uncertainty/consistent_reading_record.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "model/io/atomic_file.hpp"
#include "model/io/input_error.hpp"
#include "bench/number_format.hpp"

namespace railvv::uncertainty {

namespace {

using nlohmann::json;
using harness::csv_field;

std::string reading_text(const deck::Override::Value& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return deck::Override{"", v, ""}.value_text();
}

// For people: numbers to 4 significant digits (the JSON keeps every digit).
std::string point_text(const deck::Overrides& point) {
  if (point.empty()) return "the nominal reading (the decks as they are)";
  std::string s;
  for (const auto& o : point) {
    const auto* d = std::get_if<double>(&o.value);
    s += (s.empty() ? "" : ", ") + o.key + " = " + (d ? harness::format_number(*d, 4) : reading_text(o.value));
  }
  return s;
}

std::string value_cell(const ClaimValue& v) { return v.measured ? harness::format_number(v.value, 4) : "not measured"; }

std::string verdict(const ClaimValue& v, double miss) { return !v.measured ? "not measured" : miss == 0.0 ? "met" : "missed"; }

int met_of(const ConsistentReading& r, const ReadingEvaluation& e, bool failing_at_nominal) {
  int n = 0;
  for (std::size_t i = 0; i < r.claims.size(); ++i) {
    if (r.claims[i].met_at_nominal == !failing_at_nominal) n += e.values[i].measured && e.misses[i] == 0.0;
  }
  return n;
}

json table_json(const harness::Table& t) { return {{"name", t.name}, {"title", t.title}, {"columns", t.columns}, {"rows", t.rows}}; }

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

harness::Table consistent_reading_table(const ConsistentReading& r) {
  harness::Table t;
  t.name = kConsistentReadingTable;
  t.title = "Consistent reading (a diagnostic, not a default): each claim at the nominal reading and at the point found, "
            "against the paper; miss in units of the claim's tolerance";
  t.columns = {"case", "claim", "unit", "paper", "allowed", "nominal", "nominal miss", "at the point", "miss", "verdict"};
  const ReadingEvaluation& n = r.nominal();
  const ReadingEvaluation& b = r.best();
  for (std::size_t i = 0; i < r.claims.size(); ++i) {
    const Claim& c = r.claims[i];
    t.rows.push_back({c.case_id, c.quantity, c.unit, harness::format_number(c.reference, 4), harness::format_number(c.allowed, 3),
                      value_cell(n.values[i]), harness::format_number(n.misses[i], 3), value_cell(b.values[i]),
                      harness::format_number(b.misses[i], 3), verdict(b.values[i], b.misses[i])});
  }
  return t;
}

std::vector<std::string> consistent_reading_summary(const ConsistentReading& r) {
  const ReadingEvaluation& b = r.best();
  const ReadingEvaluation& n = r.nominal();
  int failing = 0;
  for (const Claim& c : r.claims) failing += !c.met_at_nominal;
  const int total = static_cast<int>(r.claims.size());
  int lhs = 0, local = 0;
  for (const ReadingEvaluation& e : r.evaluations) {
    lhs += e.stage == ReadingEvaluation::Stage::lhs;
    local += e.stage == ReadingEvaluation::Stage::local;
  }
  std::vector<std::string> s;
  s.push_back("Consistent reading (a diagnostic, never a default): " + point_text(b.point) + " (found in the " + to_string(b.stage) +
              " stage).");
  s.push_back("Objective (the sum of the claims' misses in tolerances): " + harness::format_number(b.objective, 4) +
              " at the point against " + harness::format_number(n.objective, 4) + " at the nominal reading.");
  s.push_back("Claims met: " + std::to_string(b.met()) + " of " + std::to_string(total) + " at the point (" +
              std::to_string(met_of(r, b, true)) + " of the " + std::to_string(failing) + " that fail at the nominal reading, " +
              std::to_string(met_of(r, b, false)) + " of the " + std::to_string(total - failing) + " that pass there); " +
              std::to_string(n.met()) + " of " + std::to_string(total) + " at the nominal reading.");
  s.push_back("Search: " + std::to_string(r.evaluations.size() - 1) + " evaluations (" + std::to_string(lhs) + " Latin hypercube, seed " +
              std::to_string(r.options.seed) + "; " + std::to_string(local) + " " + calibration::nlopt_name(r.options.local_algorithm) + ", " + r.local_result +
              "), " + harness::format_number(r.wall_s, 4) + " s wall.");
  return s;
}

void write_consistent_reading(const ConsistentReading& r, const std::filesystem::path& dir, const json& extra) {
  json j = extra;
  const ConsistentReadingOptions& o = r.options;
  j["options"] = {{"lhs_points", o.lhs_points}, {"seed", o.seed}, {"local_algorithm", calibration::nlopt_name(o.local_algorithm)},
                  {"local_evaluations", o.local_evaluations}, {"initial_step", o.initial_step}, {"x_tolerance", o.x_tolerance},
                  {"unmeasured_miss", o.unmeasured_miss}};
  json factors = json::array();
  for (const Factor& f : r.factors) factors.push_back({{"key", f.key}, {"spec", f.spec_text()}});
  j["inputs"] = factors;
  json claims = json::array();
  std::set<std::string> cases;
  for (const Claim& c : r.claims) {
    claims.push_back({{"case", c.case_id}, {"quantity", c.quantity}, {"unit", c.unit}, {"paper", c.reference}, {"allowed", c.allowed},
                      {"met_at_nominal", c.met_at_nominal}});
    cases.insert(c.case_id);
  }
  j["claims"] = claims;
  j["cases"] = cases;
  json evaluations = json::array();
  for (const ReadingEvaluation& e : r.evaluations) {
    json point = json::object();
    for (const auto& x : e.point) point[x.key] = reading_text(x.value);
    json values = json::array(), messages = json::array();
    for (const ClaimValue& v : e.values) {
      values.push_back(v.measured ? json(v.value) : json());
      messages.push_back(v.message);
    }
    evaluations.push_back({{"stage", to_string(e.stage)}, {"point", point}, {"objective", e.objective}, {"met", e.met()},
                           {"wall_s", e.wall_s}, {"values", values}, {"misses", e.misses}, {"messages", messages}});
  }
  j["evaluations"] = evaluations;
  j["best_index"] = r.best_index;
  j["local_result"] = r.local_result;
  j["wall_s"] = r.wall_s;
  const harness::Table table = consistent_reading_table(r);
  j["table"] = table_json(table);
  j["summary"] = consistent_reading_summary(r);
  std::filesystem::create_directories(dir);
  io::write_file_atomically(dir / "consistent_reading.json", j.dump(2) + "\n");
  std::ostringstream csv;
  for (std::size_t k = 0; k < table.columns.size(); ++k) csv << (k ? "," : "") << csv_field(table.columns[k]);
  csv << "\n";
  for (const auto& row : table.rows) {
    for (std::size_t k = 0; k < row.size(); ++k) csv << (k ? "," : "") << csv_field(row[k]);
    csv << "\n";
  }
  io::write_file_atomically(dir / "consistent_reading.csv", csv.str());
}

ConsistentReadingRecord read_consistent_reading(const std::filesystem::path& dir) {
  ConsistentReadingRecord r;
  r.file = dir / "consistent_reading.json";
  if (!std::filesystem::is_regular_file(r.file)) {
    throw InputError(r.file.string() + ": not found (the folder of a `railvv consistent-reading --out DIR` run)");
  }
  try {
    const json j = json::parse(read_text(r.file));
    const json& t = j.at("table");
    r.table.name = t.at("name").get<std::string>();
    r.table.title = t.at("title").get<std::string>();
    r.table.columns = t.at("columns").get<std::vector<std::string>>();
    r.table.rows = t.at("rows").get<std::vector<std::vector<std::string>>>();
    r.summary = j.at("summary").get<std::vector<std::string>>();
    r.case_ids = j.at("cases").get<std::vector<std::string>>();
  } catch (const json::exception& e) {
    throw InputError(r.file.string() + ": not a consistent reading's record (" + e.what() + ")");
  }
  return r;
}

std::vector<std::string> attach_consistent_reading(std::vector<harness::CaseResult>& results, const ConsistentReadingRecord& record) {
  int attached = 0;
  for (harness::CaseResult& r : results) {
    harness::Table t = record.table;
    t.rows.clear();
    for (const auto& row : record.table.rows) {
      if (!row.empty() && row.front() == r.id) t.rows.push_back(row);
    }
    if (t.rows.empty()) continue;
    ++attached;
    r.tables.push_back(std::move(t));
    for (const std::string& line : record.summary) r.notes.push_back(line + " (" + record.file.string() + ")");
  }
  if (attached > 0) return {};
  return {"consistent reading " + record.file.string() + ": none of its cases ran in this bench"};
}

}  // namespace railvv::uncertainty
