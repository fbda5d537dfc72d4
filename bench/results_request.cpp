#include "bench/results_request.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railvv::harness {

std::vector<double> ResultsGrid::values() const {
  std::vector<double> x(points);
  for (int i = 0; i < points; ++i) {
    const double t = points > 1 ? static_cast<double>(i) / (points - 1) : 0.0;
    x[i] = spacing == Spacing::logarithmic ? from * std::pow(to / from, t) : from + t * (to - from);
  }
  return x;
}

double ResultsGrid::max_step() const {
  if (points < 2) throw std::logic_error("ResultsGrid: a grid needs two points at least");
  return spacing == Spacing::logarithmic ? std::pow(to / from, 1.0 / (points - 1)) : (to - from) / (points - 1);
}

double ResultsGrid::end_slack() const { return 1e-9 * std::max(std::abs(from), std::abs(to)); }

bool ResultsGrid::covers(double x) const { return x >= from - end_slack() && x <= to + end_slack(); }

std::vector<std::string> ExportedScenario::file_names() const {
  std::vector<std::string> names;
  for (const auto& f : data_files) names.push_back(f.second);
  for (const auto& f : written_files) names.push_back(f.first);
  return names;
}

const ResultsFile& ResultsRequest::file(const std::string& name) const {
  for (const ResultsFile& f : files)
    if (f.name == name) return f;
  throw std::logic_error("results request: no file '" + name + "'");
}

void ResultsTable::add_column(std::string header, std::vector<double> values) {
  if (!columns_.empty() && values.size() != rows()) {
    throw std::logic_error("results table: column '" + header + "' has " + std::to_string(values.size()) +
                           " rows, the table " + std::to_string(rows()));
  }
  headers_.push_back(std::move(header));
  columns_.push_back(std::move(values));
}

const std::vector<double>& ResultsTable::column(const std::string& header) const {
  for (std::size_t i = 0; i < headers_.size(); ++i)
    if (headers_[i] == header) return columns_[i];
  throw std::logic_error("results table: no column '" + header + "'");
}

double ResultsTable::value(const std::string& header) const {
  const std::vector<double>& c = column(header);
  if (c.size() != 1) throw std::logic_error("results table: column '" + header + "' is not one value");
  return c.front();
}

}  // namespace railvv::harness
