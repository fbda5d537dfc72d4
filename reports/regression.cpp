#include "reports/regression.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/number_format.hpp"

namespace railvv::reports {

namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Reads the baseline's JSON with errors that say where: "<file>: cases[3].checks[0].measured: ...".
class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw BaselineError(file_.string() + ": " + (where.empty() ? "" : where + ": ") + what +
                        " (expected the results.json of a `railvv bench` run)");
  }

  const json& member(const json& object, const std::string& where, const char* key, json::value_t type) const {
    const std::string path = where.empty() ? key : where + "." + key;
    if (!object.contains(key)) fail(path, "missing");
    const json& v = object.at(key);
    if (v.type() != type) fail(path, std::string("expected ") + type_name(type) + ", found " + v.type_name());
    return v;
  }

  std::string text(const json& object, const std::string& where, const char* key) const {
    return object.contains(key) ? member(object, where, key, json::value_t::string).get<std::string>() : "";
  }

  // A number, or null for a value the run recorded as non-finite.
  double number(const json& object, const std::string& where, const char* key) const {
    const std::string path = where + "." + key;
    if (!object.contains(key)) fail(path, "missing");
    const json& v = object.at(key);
    if (v.is_null()) return kNaN;
    if (!v.is_number()) fail(path, std::string("expected a number or null, found ") + v.type_name());
    return v.get<double>();
  }

 private:
  static const char* type_name(json::value_t t) {
    switch (t) {
      case json::value_t::object: return "an object";
      case json::value_t::array: return "an array";
      case json::value_t::string: return "a string";
      case json::value_t::boolean: return "true or false";
      default: return "a number";
    }
  }
  std::filesystem::path file_;
};

bool same(const RecordedQuantity& a, const RecordedQuantity& b) {
  return a.checked == b.checked && a.quantity == b.quantity;
}

}  // namespace

void Baseline::require_mode(bool quick_run) const {
  if (!quick || *quick == quick_run) return;
  throw BaselineError(file.string() + ": the baseline ran " + (*quick ? "with" : "without") +
                      " --quick and this run " + (quick_run ? "with" : "without") +
                      " it; quick cases shorten themselves, so the two are not comparable");
}

Baseline read_baseline(const std::filesystem::path& results_json) {
  const Reader r(results_json);
  std::ifstream in(results_json);
  if (!in) r.fail("", "cannot be read");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    r.fail("", std::string("not JSON: ") + e.what());
  }
  if (!root.is_object()) r.fail("", std::string("expected an object, found ") + root.type_name());
  Baseline b;
  b.file = results_json;
  if (root.contains("quick")) b.quick = r.member(root, "", "quick", json::value_t::boolean).get<bool>();
  const json& cases = r.member(root, "", "cases", json::value_t::array);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string where = "cases[" + std::to_string(i) + "]";
    if (!cases[i].is_object()) r.fail(where, std::string("expected an object, found ") + cases[i].type_name());
    const std::string id = r.member(cases[i], where, "id", json::value_t::string).get<std::string>();
    if (b.cases.count(id)) r.fail(where + ".id", "case '" + id + "' appears twice");
    auto& quantities = b.cases[id];
    const json& checks = r.member(cases[i], where, "checks", json::value_t::array);
    for (std::size_t k = 0; k < checks.size(); ++k) {
      const std::string at = where + ".checks[" + std::to_string(k) + "]";
      RecordedQuantity q;
      q.checked = true;
      q.quantity = r.member(checks[k], at, "quantity", json::value_t::string).get<std::string>();
      q.unit = r.text(checks[k], at, "unit");
      q.value = r.number(checks[k], at, "measured");
      q.allowed = checks[k].contains("allowed") ? r.number(checks[k], at, "allowed") : 0.0;
      if (!std::isfinite(q.allowed)) q.allowed = 0.0;
      q.verdict = r.text(checks[k], at, "status");
      quantities.push_back(std::move(q));
    }
    const json& reported = r.member(cases[i], where, "reported", json::value_t::array);
    for (std::size_t k = 0; k < reported.size(); ++k) {
      const std::string at = where + ".reported[" + std::to_string(k) + "]";
      RecordedQuantity q;
      q.quantity = r.member(reported[k], at, "quantity", json::value_t::string).get<std::string>();
      q.unit = r.text(reported[k], at, "unit");
      q.value = r.number(reported[k], at, "value");
      q.verdict = "reported";
      quantities.push_back(std::move(q));
    }
  }
  return b;
}

std::vector<RecordedQuantity> recorded_quantities(const harness::CaseResult& result) {
  std::vector<RecordedQuantity> out;
  for (const auto& k : result.checks) {
    out.push_back({k.quantity, k.unit, true, std::isfinite(k.measured) ? k.measured : kNaN,
                   std::isfinite(k.allowed) ? k.allowed : 0.0, harness::to_string(k.status)});
  }
  for (const auto& p : result.reported) {
    out.push_back({p.quantity, p.unit, false, std::isfinite(p.value) ? p.value : kNaN, 0.0, "reported",
                   p.comparison == harness::Reported::Comparison::timing,
                   p.comparison == harness::Reported::Comparison::zero_in_theory ? p.absolute_scale : 0.0});
  }
  return out;
}

bool moved(double a, double b, double tolerance, double allowed, double absolute_scale) {
  const bool fa = std::isfinite(a), fb = std::isfinite(b);
  if (!fa || !fb) return fa || fb;
  const double change = std::abs(b - a);
  return change > absolute_scale && change > tolerance * std::max({std::abs(a), std::abs(b), std::abs(allowed)});
}

const std::string& QuantityChange::quantity() const {
  return kind == Kind::added ? current.quantity : baseline.quantity;
}

const std::string& QuantityChange::unit() const { return kind == Kind::added ? current.unit : baseline.unit; }

double QuantityChange::relative_change() const {
  const double a = baseline.value, b = current.value;
  if (!std::isfinite(a) || !std::isfinite(b)) return kNaN;
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale == 0.0 ? 0.0 : (b - a) / scale;
}

std::string QuantityChange::test_name() const { return "regression/" + case_id + "/" + quantity(); }

const char* to_string(QuantityChange::Kind kind) {
  switch (kind) {
    case QuantityChange::Kind::moved: return "moved";
    case QuantityChange::Kind::removed: return "removed";
    case QuantityChange::Kind::added: return "added";
  }
  return "?";
}

std::size_t RegressionComparison::count(QuantityChange::Kind kind) const {
  return static_cast<std::size_t>(
      std::count_if(changes.begin(), changes.end(), [&](const QuantityChange& c) { return c.kind == kind; }));
}

std::size_t RegressionComparison::regressions() const {
  return count(QuantityChange::Kind::moved) + count(QuantityChange::Kind::removed) + removed_cases.size();
}

std::string RegressionComparison::summary() const {
  std::ostringstream s;
  s << "against " << baseline_file.string() << " (tolerance " << harness::format_number(tolerance) << " relative): "
    << compared_quantities << " quantities of " << compared_cases << (compared_cases == 1 ? " case" : " cases")
    << " compared"
    << (timings == 0 ? "" : " (" + std::to_string(timings) + (timings == 1 ? " timing" : " timings") + " shown, not compared)")
    << ", "
    << count(QuantityChange::Kind::moved) << " moved, " << count(QuantityChange::Kind::removed) << " removed, "
    << count(QuantityChange::Kind::added) << " added; " << removed_cases.size() << " cases removed, "
    << added_cases.size() << " not in the baseline, " << not_run.size() << " not run here (not compared)";
  return s.str();
}

std::string RegressionComparison::table() const {
  std::vector<std::array<std::string, 6>> rows;
  rows.push_back({"change", "case", "quantity", "baseline", "current", "relative change"});
  for (const auto& c : changes) {
    const int p = harness::precision_to_tell(c.baseline.value, c.current.value);
    const auto shown = [&](const RecordedQuantity& q, bool present) {
      return present ? harness::format_number(q.value, p) + " " + q.unit + " (" + q.verdict + ")" : std::string("-");
    };
    const double rel = c.relative_change();
    rows.push_back({to_string(c.kind), c.case_id, c.quantity(), shown(c.baseline, c.kind != QuantityChange::Kind::added),
                    shown(c.current, c.kind != QuantityChange::Kind::removed),
                    std::isfinite(rel) ? harness::format_number(rel, 3) : "-"});
  }
  for (const auto& id : removed_cases) rows.push_back({"removed", id, "(the whole case)", "-", "-", "-"});
  for (const auto& id : added_cases) rows.push_back({"added", id, "(the whole case)", "-", "-", "-"});
  std::array<std::size_t, 6> width{};
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  }
  std::ostringstream s;
  s << "regressions " << summary() << "\n";
  if (rows.size() == 1) return s.str();
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      s << std::left << std::setw(static_cast<int>(i + 1 < r.size() ? width[i] : 0)) << r[i]
        << (i + 1 < r.size() ? "  " : "");
    }
    s << "\n";
  }
  return s.str();
}

RegressionComparison compare_with_baseline(const std::vector<harness::CaseResult>& current, const Baseline& baseline,
                                           double tolerance, const std::function<bool(const std::string&)>& is_case) {
  RegressionComparison cmp;
  cmp.baseline_file = baseline.file;
  cmp.tolerance = tolerance;
  std::set<std::string> ran;
  for (const auto& r : current) {
    ran.insert(r.id);
    const auto old = baseline.cases.find(r.id);
    if (old == baseline.cases.end()) {
      cmp.added_cases.push_back(r.id);
      continue;
    }
    ++cmp.compared_cases;
    const std::vector<RecordedQuantity> now = recorded_quantities(r);
    for (const auto& a : old->second) {
      const auto b = std::find_if(now.begin(), now.end(), [&](const RecordedQuantity& q) { return same(a, q); });
      if (b == now.end()) {
        cmp.changes.push_back({QuantityChange::Kind::removed, r.id, a, {"", "", a.checked, kNaN, 0.0, ""}});
        continue;
      }
      if (b->timing) {
        ++cmp.timings;
        continue;
      }
      ++cmp.compared_quantities;
      if (moved(a.value, b->value, tolerance, std::max(a.allowed, b->allowed), b->absolute_scale)) {
        cmp.changes.push_back({QuantityChange::Kind::moved, r.id, a, *b});
      }
    }
    for (const auto& b : now) {
      const bool known = std::any_of(old->second.begin(), old->second.end(),
                                     [&](const RecordedQuantity& q) { return same(q, b); });
      if (!known) cmp.changes.push_back({QuantityChange::Kind::added, r.id, {"", "", b.checked, kNaN, 0.0, ""}, b});
    }
  }
  for (const auto& [id, quantities] : baseline.cases) {
    if (ran.count(id)) continue;
    (is_case(id) ? cmp.not_run : cmp.removed_cases).push_back(id);
  }
  return cmp;
}

}  // namespace railvv::reports
