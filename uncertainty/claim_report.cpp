#include "uncertainty/claim_report.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "reports/claim_bands.hpp"
#include "reports/tornado.hpp"
#include "bench/number_format.hpp"

namespace railvv::uncertainty {

namespace {

std::string axis(const std::string& name, const std::string& unit) {
  return name + (unit.empty() || unit == "-" ? "" : " [" + unit + "]");
}

harness::Figure tornado(const Study& s, const std::string& q, const std::string& unit, double paper) {
  std::vector<reports::TornadoBar> bars;
  for (const Swing& w : s.swings(q)) {
    const Factor& factor = s.factors[w.factor];
    bars.push_back({factor.key + " = " + factor.spec_text(), w.low, w.high});
  }
  std::vector<reports::TornadoLine> lines;
  if (const auto v0 = s.nominal(q)) lines.push_back({"model, nominal reading", *v0});
  lines.push_back({"paper", paper});
  return reports::tornado_figure(
      {"tornado-" + q, "Tornado: " + q + ", each input of input_ranges.csv alone", axis(q, unit)},
      std::move(bars), lines);
}

harness::Figure against_input(const Study& s, const std::string& q, const std::string& unit, double paper, std::size_t k) {
  const Factor& factor = s.factors[k];
  harness::Figure f;
  f.name = q + "-vs-" + factor.key;
  f.title = q + " against its dominant input " + factor.key + " (line: the others nominal; points: the Latin hypercube)";
  f.x_label = axis(factor.key, unit_of_key(factor.key)) + (factor.range ? "" : " (reading " + factor.spec_text() + ")");
  f.y_label = axis(q, unit);
  harness::Series oat{"one at a time", {}, {}, harness::Series::Style::linespoints};
  harness::Series lhs{"Latin hypercube", {}, {}, harness::Series::Style::points};
  double lo = INFINITY, hi = -INFINITY;
  for (const StudyPoint& p : s.points) {
    if (!p.ok || p.kind == StudyPoint::Kind::nominal) continue;
    if (p.kind == StudyPoint::Kind::oat && p.factor != static_cast<int>(k)) continue;
    const auto v = p.quantities.find(q);
    if (v == p.quantities.end() || !std::isfinite(v->second)) continue;
    const deck::Override* o = nullptr;
    for (const auto& x : p.overrides) {
      if (x.key == factor.key) o = &x;
    }
    if (!o) continue;
    const double x = reading_position(factor, o->value);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    (p.kind == StudyPoint::Kind::oat ? oat : lhs).x.push_back(x);
    (p.kind == StudyPoint::Kind::oat ? oat : lhs).y.push_back(v->second);
  }
  f.series.push_back(std::move(oat));
  f.series.push_back(std::move(lhs));
  if (lo < hi) f.series.push_back({"paper", {lo, hi}, {paper, paper}, harness::Series::Style::lines});
  return f;
}

}  // namespace

void add_claim_bands(harness::Outcome& out, const Study& s, const references::CheckTable& table,
                     const std::vector<std::string>& claims) {
  std::vector<reports::ClaimBand> bands;
  for (const std::string& q : claims) {
    const references::CheckRow* row = table.find(q);
    if (!row || row->closed_form()) {
      throw std::logic_error(table.file.string() + ": the swept claim '" + q + "' needs a row with the paper's value");
    }
    reports::ClaimBand b;
    b.quantity = q;
    b.unit = row->unit;
    b.paper = *row->reference;
    b.points_total = static_cast<int>(s.points.size());
    const auto band = s.band(q);
    if (!band) {
      // No point gave it: the check is an ERROR (not finite), and no row is written.
      out.measure(q + "_paper_inside_band", NAN);
      out.note(q + ": no point of the band study gave a value (" + std::to_string(s.failed()) + " of " +
               std::to_string(s.points.size()) + " failed)");
      continue;
    }
    b.band_min = band->min;
    b.band_max = band->max;
    b.points = band->points;
    b.paper_inside = band->contains(b.paper);
    const auto swings = s.swings(q);
    std::string reaches;  // the inputs whose OAT range alone contains the paper's value, largest swing first
    for (const Swing& w : swings) {
      if (w.low <= b.paper && b.paper <= w.high) reaches += (reaches.empty() ? "" : ", ") + s.factors[w.factor].key;
    }
    // An input that moves nothing dominates nothing.
    if (!swings.empty() && swings.front().swing() > 0.0) {
      b.dominant_input = s.factors[swings.front().factor].key;
      b.dominant_swing = swings.front().swing();
    } else {
      b.dominant_input = "none (no input moves it)";
    }
    if (b.paper_inside) b.explained_by = reaches.empty() ? "the inputs together (dominant " + b.dominant_input + ")" : reaches;
    out.measure(q + "_paper_inside_band", b.paper_inside ? 1.0 : 0.0);
    out.report(q + "_band_min", b.band_min, b.unit);
    out.report(q + "_band_max", b.band_max, b.unit);
    if (const auto v0 = s.nominal(q)) out.report(q + "_band_nominal_fast", *v0, b.unit);
    out.report(q + "_dominant_swing", b.dominant_swing, b.unit);
    std::ostringstream note;
    note << q << ": band " << b.band_text() << " over " << b.points << " of " << b.points_total
         << " points; paper " << harness::format_number(b.paper) << (b.paper_inside ? " inside" : " outside")
         << "; dominant input " << b.dominant_input << " (one-at-a-time swing " << harness::format_number(b.dominant_swing, 4)
         << ")" << (reaches.empty() ? "; no input alone reaches the paper's value" : "; alone reaching the paper's value: " + reaches);
    out.note(note.str());
    out.add_figure(tornado(s, q, b.unit, b.paper));
    if (b.dominant_swing > 0.0) out.add_figure(against_input(s, q, b.unit, b.paper, swings.front().factor));
    bands.push_back(std::move(b));
  }
  out.add_table(reports::claim_bands_table(bands));
  std::ostringstream summary;
  int oat = 0, lhs = 0;
  for (const StudyPoint& p : s.points) {
    oat += p.kind == StudyPoint::Kind::oat;
    lhs += p.kind == StudyPoint::Kind::lhs;
  }
  double point_s = 0.0;
  for (const StudyPoint& p : s.points) point_s += p.wall_s;
  summary << "Band study: " << s.points.size() << " points (the nominal reading, " << oat << " one at a time, " << lhs
          << " Latin hypercube) over";
  for (const Factor& f : s.factors) summary << " " << f.key << " = " << f.spec_text() << ";";
  summary << " " << s.threads << " threads, " << harness::format_number(s.wall_s, 3) << " s wall (" << harness::format_number(point_s, 3)
          << " s summed over the points); " << s.failed() << " failed";
  for (const StudyPoint& p : s.points) {
    if (!p.ok) {
      summary << "; first failure:";
      for (const auto& o : p.overrides) summary << " " << o.key << " = " << o.value_text();
      summary << ": " << p.message;
      break;
    }
  }
  out.note(summary.str());
  out.report("band_study_points", static_cast<double>(s.points.size()), "-");
  out.report("band_study_failed", static_cast<double>(s.failed()), "-");
  out.report_timing("band_study_wall_s", s.wall_s, "s");
}

}  // namespace railvv::uncertainty
