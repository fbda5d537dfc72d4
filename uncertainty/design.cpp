#include "uncertainty/design.hpp"

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/sobol.hpp>
#include <boost/random/uniform_01.hpp>
#include <boost/random/uniform_int_distribution.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <sstream>
#include <utility>

namespace railvv::uncertainty {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

// "oat, grid, lhs:N or sobol:N": every design kind as written.
std::string design_forms() {
  std::string forms;
  for (std::size_t i = 0; i < kDesignKindNames.size(); ++i) {
    const auto& [kind, name] = kDesignKindNames[i];
    forms += (i == 0 ? "" : i + 1 == kDesignKindNames.size() ? " or " : ", ") + std::string(name) +
             (Design::counted(kind) ? ":N" : "");
  }
  return forms;
}

std::optional<double> number(const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

int positive_count(const std::string& text, const std::string& what) {
  int n = 0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, n);
  if (ec != std::errc() || p != end || n < 1) {
    throw SweepError(what + ": expected a whole number >= 1, got '" + text + "'");
  }
  return n;
}

// A list value in its text form, for spec_text().
std::string plain_text(const deck::Override::Value& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return deck::Override{"", v, ""}.value_text();
}

deck::Override make_override(const Factor& f, deck::Override::Value v) {
  return {f.key, std::move(v), "--vary " + f.key + "=" + f.spec_text()};
}

}  // namespace

Factor Factor::parse(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw SweepError("--vary '" + argument + "': expected KEY=SPEC (e.g. run.speed_kmh=100,150,200 or contact.friction=0.3:0.4)");
  }
  Factor f;
  f.key = argument.substr(0, eq);
  const std::string spec = argument.substr(eq + 1);
  const std::string where = "--vary " + argument;
  if (spec.find(':') != std::string::npos) {
    const auto parts = split(spec, ':');
    if (parts.size() != 2 && parts.size() != 3) throw SweepError(where + ": a range is lo:hi or lo:hi:N");
    const auto lo = number(parts[0]), hi = number(parts[1]);
    if (!lo || !hi) {
      throw SweepError(where + ": a range lo:hi takes numbers (got '" + parts[0] + "' and '" + parts[1] +
                       "'); give a string key its values as a list v1,v2,...");
    }
    if (!(*lo < *hi)) throw SweepError(where + ": a range lo:hi needs lo < hi");
    f.range = FactorRange{*lo, *hi, std::nullopt};
    if (parts.size() == 3) {
      f.range->levels = positive_count(parts[2], where + ": levels N of lo:hi:N");
      if (*f.range->levels < 2) throw SweepError(where + ": a range needs at least 2 levels");
    }
    return f;
  }
  for (const std::string& v : split(spec, ',')) {
    if (v.empty()) throw SweepError(where + ": empty value in the list (expected v1,v2,...)");
    f.values.push_back(deck::Override::parse_value(v));
  }
  if (f.values.empty()) throw SweepError(where + ": empty list (expected v1,v2,... or lo:hi)");
  return f;
}

std::string Factor::spec_text() const {
  // Appended piecewise: GCC 12 warns (-Wrestrict, a known false positive) on "," + string.
  std::string s;
  if (range) {
    s.append(plain_text(range->lo)).append(":").append(plain_text(range->hi));
    if (range->levels) s.append(":").append(std::to_string(*range->levels));
    return s;
  }
  for (const auto& v : values) s.append(s.empty() ? "" : ",").append(plain_text(v));
  return s;
}

std::vector<deck::Override::Value> Factor::levels(int default_levels) const {
  if (!range) return values;
  const int n = range->levels.value_or(default_levels);
  std::vector<deck::Override::Value> out;
  for (int k = 0; k < n; ++k) {
    // The ends exactly, not lo + (hi - lo) * 1 with its rounding.
    out.emplace_back(k == n - 1 ? range->hi : range->lo + (range->hi - range->lo) * k / (n - 1));
  }
  return out;
}

deck::Override::Value Factor::at(double u) const {
  if (range) return range->lo + u * (range->hi - range->lo);
  const auto n = values.size();
  return values[std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)))];
}

Design Design::parse(const std::string& text) {
  const auto colon = text.find(':');
  const std::string name = text.substr(0, colon);
  const std::optional<Kind> kind = parsing::value_named(kDesignKindNames, name);
  if (!kind) throw SweepError("--design '" + text + "': expected " + design_forms());
  Design d;
  d.kind = *kind;
  if (!counted(d.kind)) {
    if (colon != std::string::npos) throw SweepError("--design " + text + ": " + name + " takes no point count");
    return d;
  }
  if (colon == std::string::npos) throw SweepError("--design " + text + ": expected " + name + ":N (N points)");
  d.points = positive_count(text.substr(colon + 1), "--design " + text + ": N");
  return d;
}

std::string Design::text() const {
  const std::string name = parsing::name_of(kDesignKindNames, kind);
  return counted(kind) ? name + ":" + std::to_string(points) : name;
}

namespace {

std::vector<DesignPoint> oat(const std::vector<Factor>& factors, int levels) {
  std::vector<DesignPoint> points{{0, {}}};
  for (const Factor& f : factors) {
    for (auto& v : f.levels(levels)) {
      points.push_back({static_cast<int>(points.size()), {make_override(f, std::move(v))}});
    }
  }
  return points;
}

std::vector<DesignPoint> grid(const std::vector<Factor>& factors, int levels) {
  std::vector<std::vector<deck::Override::Value>> values;
  std::size_t count = 1;
  for (const Factor& f : factors) {
    values.push_back(f.levels(levels));
    count *= values.back().size();
  }
  std::vector<DesignPoint> points;
  for (std::size_t i = 0; i < count; ++i) {
    DesignPoint p{static_cast<int>(i), {}};
    std::size_t rest = i;
    for (std::size_t k = factors.size(); k-- > 0;) {
      p.overrides.insert(p.overrides.begin(), make_override(factors[k], values[k][rest % values[k].size()]));
      rest /= values[k].size();
    }
    points.push_back(std::move(p));
  }
  return points;
}

// u[i][k]: the unit coordinate of point i along factor k.
std::vector<DesignPoint> from_unit_coordinates(const std::vector<Factor>& factors, const std::vector<std::vector<double>>& u) {
  std::vector<DesignPoint> points;
  for (std::size_t i = 0; i < u.size(); ++i) {
    DesignPoint p{static_cast<int>(i), {}};
    for (std::size_t k = 0; k < factors.size(); ++k) p.overrides.push_back(make_override(factors[k], factors[k].at(u[i][k])));
    points.push_back(std::move(p));
  }
  return points;
}

std::vector<std::vector<double>> latin_hypercube(std::size_t dimensions, int n, std::uint64_t seed) {
  boost::random::mt19937 generator(static_cast<std::uint32_t>(seed));
  boost::random::uniform_01<double> uniform;
  std::vector<std::vector<double>> u(n, std::vector<double>(dimensions));
  for (std::size_t k = 0; k < dimensions; ++k) {
    std::vector<int> strata(n);
    std::iota(strata.begin(), strata.end(), 0);
    // Fisher-Yates with Boost's distribution: the same permutation on every platform.
    for (int i = n - 1; i > 0; --i) {
      std::swap(strata[i], strata[boost::random::uniform_int_distribution<int>(0, i)(generator)]);
    }
    for (int i = 0; i < n; ++i) u[i][k] = (strata[i] + uniform(generator)) / n;
  }
  return u;
}

std::vector<std::vector<double>> sobol_points(std::size_t dimensions, int n, std::uint64_t first) {
  boost::random::sobol generator(dimensions);
  generator.discard((first - 1) * dimensions);
  std::vector<std::vector<double>> u(n, std::vector<double>(dimensions));
  for (auto& point : u) {
    for (double& x : point) x = std::ldexp(static_cast<double>(generator()), -64);
  }
  return u;
}

}  // namespace

std::vector<DesignPoint> make_points(const std::vector<Factor>& factors, const Design& d) {
  if (d.kind == Design::Kind::sobol && d.seed < 1) throw SweepError("--seed for sobol: the first point's index, >= 1");
  if (factors.empty()) throw SweepError("a sweep needs at least one --vary KEY=SPEC");
  for (std::size_t i = 0; i < factors.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (factors[i].key == factors[j].key) throw SweepError("--vary " + factors[i].key + " is given twice");
    }
  }
  switch (d.kind) {
    case Design::Kind::oat: return oat(factors, d.levels);
    case Design::Kind::grid: return grid(factors, d.levels);
    case Design::Kind::lhs: return from_unit_coordinates(factors, latin_hypercube(factors.size(), d.points, d.seed));
    case Design::Kind::sobol: return from_unit_coordinates(factors, sobol_points(factors.size(), d.points, d.seed));
  }
  return {};
}

std::string unit_of_key(const std::string& key) {
  // Longest suffixes first, so that `_Ns_per_m` is not read as `_m`.
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_Nms_per_rad", "Nm s/rad"}, {"_Nm_per_rad", "Nm/rad"}, {"_Ns_per_m", "Ns/m"}, {"_N_per_m", "N/m"},
      {"_kg_m2", "kg m^2"},         {"_kg_per_m3", "kg/m^3"},  {"_m_s", "m/s"},       {"_kmh", "km/h"},
      {"_Hz", "Hz"},                {"_rad", "rad"},           {"_kg", "kg"},         {"_Pa", "Pa"},
      {"_N", "N"},                  {"_m", "m"},               {"_s", "s"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    const std::string_view s(suffix);
    if (key.size() > s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0) return unit;
  }
  return "-";
}

}  // namespace railvv::uncertainty
