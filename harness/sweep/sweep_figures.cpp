#include "harness/sweep/sweep_figures.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

#include "reports/tornado.hpp"

namespace railvv::harness::sweep {

namespace {

std::optional<double> value_of(const PointResult& r, const std::string& quantity) {
  for (const Quantity& q : r.quantities) {
    if (q.name == quantity) return q.value;
  }
  return std::nullopt;
}

// Which factor an oat point varies (points 1.. take the factors' levels in order).
std::vector<std::size_t> oat_factor_of_point(const SweepOptions& o) {
  std::vector<std::size_t> factor{0};  // point 0: nominal (not used)
  for (std::size_t k = 0; k < o.factors.size(); ++k) {
    for (std::size_t n = o.factors[k].levels(o.design.levels).size(); n > 0; --n) factor.push_back(k);
  }
  return factor;
}

// The x coordinate of a key's value: the number, or a string's position in the --vary list.
double x_of(const Factor& f, const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  if (auto [p, ec] = std::from_chars(text.data(), end, v); ec == std::errc() && p == end) return v;
  for (std::size_t i = 0; i < f.values.size(); ++i) {
    if (const auto* s = std::get_if<std::string>(&f.values[i]); s && *s == text) return static_cast<double>(i);
  }
  return NAN;
}

// The quantities in the order of the lowest-index point that has each, with their units.
std::vector<std::pair<std::string, std::string>> quantities(const std::vector<PointResult>& results) {
  std::vector<std::pair<std::string, std::string>> q;
  for (const PointResult& r : results) {
    for (const Quantity& x : r.quantities) {
      if (std::none_of(q.begin(), q.end(), [&](const auto& p) { return p.first == x.name; })) q.emplace_back(x.name, x.unit);
    }
  }
  return q;
}

const PointResult* nominal(const std::vector<PointResult>& results) {
  for (const PointResult& r : results) {
    if (r.index == 0 && r.ok) return &r;
  }
  return nullptr;
}

std::string axis(const std::string& name, const std::string& unit) { return name + " [" + unit + "]"; }

std::vector<Figure> oat_figures(const SweepOptions& o, const std::vector<PointResult>& results) {
  std::vector<Figure> figures;
  const PointResult* nom = nominal(results);
  for (const auto& [quantity, unit] : quantities(results)) {
    std::vector<reports::TornadoBar> bars;
    for (const Swing& s : oat_swings(o, results, quantity)) {
      bars.push_back({o.factors[s.factor].key + " = " + o.factors[s.factor].spec_text(), s.low, s.high});
    }
    std::vector<reports::TornadoLine> lines;
    if (const auto v = nom ? value_of(*nom, quantity) : std::nullopt) lines.push_back({"nominal", *v});
    figures.push_back(reports::tornado_figure(
        {"tornado-" + quantity, "Tornado: " + quantity + ", each key alone (" + o.case_id + ")",
         axis(quantity, unit)},
        std::move(bars), lines));
  }
  const auto factor_of = oat_factor_of_point(o);
  for (std::size_t k = 0; k < o.factors.size(); ++k) {
    Figure f;
    f.name = "line-" + o.factors[k].key;
    f.title = "Each quantity against " + o.factors[k].key + ", others nominal (" + o.case_id + ")";
    f.x_label = axis(o.factors[k].key, unit_of_key(o.factors[k].key));
    f.y_label = "change from the nominal value [%]";
    for (const auto& [quantity, unit] : quantities(results)) {
      const auto v0 = nom ? value_of(*nom, quantity) : std::nullopt;
      if (!v0 || *v0 == 0.0) continue;
      Series s{quantity, {}, {}, Series::Style::linespoints};
      for (const PointResult& r : results) {
        if (r.index == 0 || !r.ok || static_cast<std::size_t>(r.index) >= factor_of.size() || factor_of[r.index] != k) continue;
        if (auto v = value_of(r, quantity)) {
          s.x.push_back(x_of(o.factors[k], r.values.at(k)));
          s.y.push_back(100.0 * (*v / *v0 - 1.0));
        }
      }
      f.series.push_back(std::move(s));
    }
    figures.push_back(std::move(f));
  }
  return figures;
}

std::vector<Figure> scatter_figures(const SweepOptions& o, const std::vector<PointResult>& results) {
  std::vector<Figure> figures;
  for (const auto& [quantity, unit] : quantities(results)) {
    for (std::size_t k = 0; k < o.factors.size(); ++k) {
      Figure f;
      f.name = "scatter-" + quantity + "-vs-" + o.factors[k].key;
      f.title = quantity + " against " + o.factors[k].key + " (" + o.design.text() + ", " + o.case_id + ")";
      f.x_label = axis(o.factors[k].key, unit_of_key(o.factors[k].key));
      f.y_label = axis(quantity, unit);
      Series s{"points", {}, {}, Series::Style::points};
      for (const PointResult& r : results) {
        if (!r.ok || r.values.size() != o.factors.size()) continue;
        if (auto v = value_of(r, quantity)) {
          s.x.push_back(x_of(o.factors[k], r.values[k]));
          s.y.push_back(*v);
        }
      }
      f.series.push_back(std::move(s));
      figures.push_back(std::move(f));
    }
  }
  return figures;
}

}  // namespace

std::vector<Swing> oat_swings(const SweepOptions& o, const std::vector<PointResult>& results, const std::string& quantity) {
  const auto factor_of = oat_factor_of_point(o);
  const PointResult* nom = nominal(results);
  std::vector<std::pair<std::size_t, double>> values;
  for (const PointResult& r : results) {
    if (r.index == 0 || !r.ok || static_cast<std::size_t>(r.index) >= factor_of.size()) continue;
    if (auto v = value_of(r, quantity)) values.emplace_back(factor_of[r.index], *v);
  }
  return uncertainty::oat_swings(o.factors.size(), nom ? value_of(*nom, quantity) : std::nullopt, values);
}

std::vector<Figure> sweep_figures(const SweepOptions& o, const std::vector<PointResult>& results) {
  return o.design.kind == Design::Kind::oat ? oat_figures(o, results) : scatter_figures(o, results);
}

}  // namespace railvv::harness::sweep
