#include "bench/checks.hpp"

#include <cmath>
#include <sstream>

namespace railvv::harness {

const char* to_string(Status status) {
  switch (status) {
    case Status::pass: return "PASS";
    case Status::fail: return "FAIL";
    case Status::error: return "ERROR";
  }
  return "?";
}

std::string slug(const std::string& id) {
  std::string s = id;
  for (char& c : s) {
    if (c == '/') c = '.';
  }
  return s;
}

std::string CheckResult::tolerance_text() const {
  std::ostringstream s;
  s.precision(3);
  const std::string rel = [&] {
    std::ostringstream r;
    r.precision(3);
    r << rel_tol * 100.0 << " %";
    return r.str();
  }();
  if (abs_tol > 0 && rel_tol > 0) {
    s << "±max(" << abs_tol << (unit.empty() || unit == "-" ? "" : " " + unit) << ", " << rel << ")";
  } else if (rel_tol > 0) {
    s << "±" << rel;
  } else {
    s << "±" << abs_tol << (unit.empty() || unit == "-" ? "" : " " + unit);
  }
  return s.str();
}

namespace {

CheckResult from_row(const references::CheckRow& row) {
  CheckResult c;
  c.quantity = row.quantity;
  c.unit = row.unit;
  c.closed_form = row.closed_form();
  c.abs_tol = row.abs_tol;
  c.rel_tol = row.rel_tol;
  c.rationale = row.rationale;
  c.provenance = row.provenance;
  return c;
}

void judge(CheckResult& c, const references::CheckRow& row, const Measurement& m) {
  c.measured = m.value;
  c.has_measurement = true;
  if (row.closed_form() != m.closed_form_reference.has_value()) {
    c.message = row.closed_form()
                    ? "the reference row says closed-form but the case gave no closed-form value"
                    : "the case gave a closed-form value but the reference row carries a number";
    return;
  }
  c.reference = row.closed_form() ? *m.closed_form_reference : *row.reference;
  if (!std::isfinite(c.measured) || !std::isfinite(c.reference)) {
    c.message = "non-finite value (measured " + std::to_string(c.measured) + ", reference " +
                std::to_string(c.reference) + ")";
    return;
  }
  c.allowed = row.allowed_deviation(c.reference);
  c.deviation = c.measured - c.reference;
  c.margin = c.allowed > 0 ? 1.0 - std::abs(c.deviation) / c.allowed
                           : (c.deviation == 0.0 ? 1.0 : -INFINITY);
  c.status = std::abs(c.deviation) <= c.allowed ? Status::pass : Status::fail;
}

}  // namespace

std::vector<CheckResult> evaluate_checks(const references::CheckTable& table, const Outcome& outcome) {
  std::vector<CheckResult> out;
  for (const auto& row : table.rows) {
    CheckResult c = from_row(row);
    const Measurement* found = nullptr;
    int count = 0;
    for (const auto& m : outcome.measurements()) {
      if (m.quantity == row.quantity) {
        found = &m;
        ++count;
      }
    }
    if (!found) {
      c.message = "not measured by the case";
    } else if (count > 1) {
      c.message = "measured " + std::to_string(count) + " times";
    } else {
      judge(c, row, *found);
    }
    out.push_back(std::move(c));
  }
  for (const auto& m : outcome.measurements()) {
    if (!table.find(m.quantity)) {
      CheckResult c;
      c.quantity = m.quantity;
      c.measured = m.value;
      c.has_measurement = true;
      c.message = "measured but no row in " + table.file.filename().string();
      out.push_back(std::move(c));
    }
  }
  return out;
}

Status overall_status(const std::vector<CheckResult>& checks) {
  Status s = Status::pass;
  for (const auto& c : checks) {
    if (c.status == Status::error) return Status::error;
    if (c.status == Status::fail) s = Status::fail;
  }
  return s;
}

}  // namespace railvv::harness
