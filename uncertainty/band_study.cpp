#include "uncertainty/band_study.hpp"

#include "bench/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace railvv::uncertainty {

namespace {

std::vector<StudyPoint> study_points(const StudyOptions& o) {
  std::vector<StudyPoint> points(1);
  for (std::size_t k = 0; k < o.factors.size(); ++k) {
    const Factor& f = o.factors[k];
    // Levels come from the factor's own range levels (input_ranges.csv) or its readings.
    for (auto& v : f.levels(2)) {
      StudyPoint p;
      p.kind = StudyPoint::Kind::oat;
      p.factor = static_cast<int>(k);
      p.overrides = {{f.key, std::move(v), "input_ranges.csv (OAT)"}};
      points.push_back(std::move(p));
    }
  }
  if (o.lhs_points > 0 && !o.factors.empty()) {
    Design d;
    d.kind = Design::Kind::lhs;
    d.points = o.lhs_points;
    d.seed = o.seed;
    for (DesignPoint& lhs : make_points(o.factors, d)) {
      StudyPoint p;
      p.kind = StudyPoint::Kind::lhs;
      p.overrides = std::move(lhs.overrides);
      points.push_back(std::move(p));
    }
  }
  return points;
}

}  // namespace

Study run_study(const harness::CaseContext& ctx, const StudyOptions& o, const Evaluate& evaluate) {
  Study s;
  s.factors = o.factors;
  s.points = study_points(o);
  s.threads = o.threads > 0 ? o.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  s.threads = std::min<int>(s.threads, static_cast<int>(s.points.size()));
  const auto start = std::chrono::steady_clock::now();
  std::size_t done = 0;
  std::mutex progress_mutex;
  harness::parallel_for(s.points.size(), s.threads, [&](std::size_t i) {
    StudyPoint& p = s.points[i];
    harness::CaseContext c = ctx;
    c.progress = [](double) {};
    c.decks_read = std::make_shared<std::atomic<int>>(0);
    c.overrides.insert(c.overrides.end(), o.fixed.begin(), o.fixed.end());
    c.overrides.insert(c.overrides.end(), p.overrides.begin(), p.overrides.end());
    const auto t0 = std::chrono::steady_clock::now();
    try {
      p.quantities = evaluate(c);
      p.ok = true;
    } catch (const std::exception& e) {
      p.message = e.what();
    }
    p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::lock_guard lock(progress_mutex);
    ctx.progress(static_cast<double>(++done) / s.points.size());
  });
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

int Study::failed() const {
  return static_cast<int>(std::count_if(points.begin(), points.end(), [](const StudyPoint& p) { return !p.ok; }));
}

std::optional<double> Study::nominal(const std::string& quantity) const {
  if (points.empty() || !points.front().ok) return std::nullopt;
  const auto it = points.front().quantities.find(quantity);
  if (it == points.front().quantities.end() || !std::isfinite(it->second)) return std::nullopt;
  return it->second;
}

std::optional<QuantityBand> Study::band(const std::string& quantity) const {
  std::optional<QuantityBand> b;
  for (const StudyPoint& p : points) {
    if (!p.ok) continue;
    const auto it = p.quantities.find(quantity);
    if (it == p.quantities.end() || !std::isfinite(it->second)) continue;
    if (!b) b = QuantityBand{it->second, it->second, 0};
    b->min = std::min(b->min, it->second);
    b->max = std::max(b->max, it->second);
    ++b->points;
  }
  return b;
}

std::vector<Swing> oat_swings(std::size_t factor_count, std::optional<double> nominal,
                              const std::vector<std::pair<std::size_t, double>>& values) {
  std::vector<Swing> out;
  for (std::size_t k = 0; k < factor_count; ++k) {
    std::optional<Swing> s;
    if (nominal) s = Swing{k, *nominal, *nominal};
    for (const auto& [factor, v] : values) {
      if (factor != k) continue;
      if (!s) s = Swing{k, v, v};
      s->low = std::min(s->low, v);
      s->high = std::max(s->high, v);
    }
    if (s) out.push_back(*s);
  }
  std::stable_sort(out.begin(), out.end(), [](const Swing& a, const Swing& b) { return a.swing() > b.swing(); });
  return out;
}

std::vector<Swing> Study::swings(const std::string& quantity) const {
  std::vector<std::pair<std::size_t, double>> values;
  for (const StudyPoint& p : points) {
    if (p.kind != StudyPoint::Kind::oat || !p.ok) continue;
    const auto it = p.quantities.find(quantity);
    if (it != p.quantities.end() && std::isfinite(it->second)) values.emplace_back(static_cast<std::size_t>(p.factor), it->second);
  }
  return oat_swings(factors.size(), nominal(quantity), values);
}

double reading_position(const Factor& f, const deck::Override::Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* l = std::get_if<long>(&v)) return static_cast<double>(*l);
  for (std::size_t i = 0; i < f.values.size(); ++i) {
    if (f.values[i] == v) return static_cast<double>(i);
  }
  return NAN;
}

}  // namespace railvv::uncertainty
