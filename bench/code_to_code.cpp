#include "bench/code_to_code.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bench/number_format.hpp"

namespace railvv::harness {

namespace {

const CodeToCodeTolerance& declared(const ResultsFile& file, const ResultsColumn& column) {
  const CodeToCodeTolerance& t = column.code_to_code;
  if (!(t.rel > 0.0 || t.abs > 0.0) || t.why.empty()) {
    throw std::logic_error("results request: column '" + column.header() + "' of " + file.name +
                           " declares no code-to-code tolerance (a positive rel or abs, and why)");
  }
  return t;
}

CheckResult comparison(const ResultsFile& file, const ResultsColumn& column) {
  CheckResult c;
  c.quantity = file.name + "/" + column.header();
  c.unit = column.unit_text;
  c.has_measurement = true;
  c.rationale = column.code_to_code.why;
  c.provenance = "railvv's model on the same scenario, " + file.scenario + " (the case's own tables)";
  return c;
}

void judge(CheckResult& c, double external, double railvv, double allowed) {
  c.measured = external;
  c.reference = railvv;
  if (!std::isfinite(external) || !std::isfinite(railvv)) {
    c.message = "non-finite value (" + format_number(external) + " against railvv's " + format_number(railvv) + ")";
    return;
  }
  c.allowed = allowed;
  c.deviation = external - railvv;
  c.margin = allowed > 0 ? 1.0 - std::abs(c.deviation) / allowed : (c.deviation == 0.0 ? 1.0 : -INFINITY);
  c.status = std::abs(c.deviation) <= allowed ? Status::pass : Status::fail;
}

CheckResult one_value(const ResultsFile& file, const ResultsColumn& column, const ResultsTable& external,
                      const ResultsTable& railvv) {
  const CodeToCodeTolerance& t = declared(file, column);
  CheckResult c = comparison(file, column);
  c.abs_tol = t.abs;
  c.rel_tol = t.rel;
  const double ours = railvv.value(column.header());
  judge(c, external.value(column.header()), ours, std::max(t.abs, t.rel * std::abs(ours)));
  return c;
}

// y(x) of the sampled column, linear between neighbours; exact at a sample.
double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  const auto hi = std::lower_bound(xs.begin(), xs.end(), x);
  if (hi == xs.end()) return ys.back();
  const std::size_t j = static_cast<std::size_t>(hi - xs.begin());
  if (*hi == x || j == 0) return ys[j];
  const double t = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
  return ys[j - 1] + t * (ys[j] - ys[j - 1]);
}

CheckResult grid_column(const ResultsFile& file, const ResultsColumn& column, const ResultsTable& external,
                        const ResultsTable& railvv) {
  const CodeToCodeTolerance& t = declared(file, column);
  const std::string grid = file.columns.front().header();
  const std::vector<double>&x = railvv.column(grid), &ours = railvv.column(column.header());
  const std::vector<double>&x_ext = external.column(grid), &theirs = external.column(column.header());
  double scale = 0.0, worst = -1.0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!file.grid->covers(x[i])) continue;
    scale = std::max(scale, std::abs(ours[i]));
    const double d = std::abs(interpolate(x_ext, theirs, x[i]) - ours[i]);
    if (!(d <= worst)) worst = d, at = i;  // a NaN is the worst
  }
  CheckResult c = comparison(file, column);
  c.abs_tol = std::max(t.abs, t.rel * scale);
  c.rationale += "; the largest deviation over " + format_number(file.grid->from) + " to " +
                 format_number(file.grid->to) + " " + file.columns.front().unit_text + ", at " + grid + " = " +
                 format_number(x[at]) + "; allowed: " + format_number(t.rel) + " of railvv's largest |value| there (" +
                 format_number(scale) + " " + column.unit_text + ")";
  judge(c, interpolate(x_ext, theirs, x[at]), ours[at], c.abs_tol);
  return c;
}

}  // namespace

std::vector<CheckResult> compare_codes(const ResultsRequest& request, const ResultTables& external,
                                       const ResultTables& railvv) {
  std::vector<CheckResult> out;
  for (const ResultsFile& file : request.files) {
    const ResultsTable &theirs = external.at(file.name), &ours = railvv.at(file.name);
    for (std::size_t i = file.grid ? 1 : 0; i < file.columns.size(); ++i) {
      out.push_back(file.grid ? grid_column(file, file.columns[i], theirs, ours)
                              : one_value(file, file.columns[i], theirs, ours));
    }
  }
  return out;
}

const char* agreement_text(const CheckResult& comparison) {
  switch (comparison.status) {
    case Status::pass: return "agrees";
    case Status::fail: return "differs";
    case Status::error: return "ERROR";
  }
  return "?";
}

}  // namespace railvv::harness
