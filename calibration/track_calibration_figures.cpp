#include "calibration/track_calibration_figures.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace railvv::calibration_cases {

using namespace railvv::calibration;

harness::Figure convergence_figure(const CalibrationResult& r) {
  harness::Figure fig;
  fig.name = "convergence";
  fig.title = "Convergence: rms log misfit per evaluation (" + std::to_string(r.global_evaluations) +
              " global, " + std::to_string(r.local_evaluations) + " local)";
  fig.x_label = "evaluation";
  fig.y_label = "rms log misfit sqrt(J)";
  fig.axes = harness::Figure::Axes::log_y;
  harness::Series global{"global stage", {}, {}, harness::Series::Style::points};
  harness::Series local{"local stage", {}, {}, harness::Series::Style::points};
  harness::Series best{"best so far", {}, {}, harness::Series::Style::lines};
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    auto& s = r.history[i].stage == FitEvaluation::Stage::global ? global : local;
    s.x.push_back(static_cast<double>(i + 1));
    s.y.push_back(r.history[i].misfit);
    best.x.push_back(static_cast<double>(i + 1));
    best.y.push_back(r.history[i].best);
  }
  fig.series = {global, local, best};
  return fig;
}

namespace {

harness::Figure frequency_figure(std::string name, std::string title, std::string y_label,
                                 harness::Figure::Axes axes) {
  harness::Figure fig;
  fig.name = std::move(name);
  fig.title = std::move(title);
  fig.x_label = "frequency (Hz)";
  fig.y_label = std::move(y_label);
  fig.axes = axes;
  return fig;
}

void add_receptance_figures(const ReceptanceData& data, const Prediction& start,
                            const Prediction& fitted, std::vector<harness::Figure>& out) {
  using harness::Series;
  harness::Figure mag = frequency_figure("fit_magnitude", "Receptance magnitude: data, start and fitted model",
                                         "|receptance| (m/N)", harness::Figure::Axes::log_log);
  harness::Figure phase = frequency_figure("fit_phase", "Receptance phase: data and fitted model",
                                           "phase (deg)", harness::Figure::Axes::log_x);
  for (std::size_t s = 0; s < data.series.size(); ++s) {
    const auto& series = data.series[s];
    const std::string label = std::string(track::to_string(series.position)) + " " +
                              geometry::name(series.direction);
    Series d{"data, " + label, {}, {}, Series::Style::points};
    Series f0{"start, " + label, {}, {}, Series::Style::lines};
    Series f1{"fitted, " + label, {}, {}, Series::Style::lines};
    Series pd = d, pf = f1;
    for (std::size_t k = 0; k < series.points.size(); ++k) {
      const auto& p = series.points[k];
      d.x.push_back(p.f_Hz), d.y.push_back(p.magnitude_m_per_N);
      f0.x.push_back(p.f_Hz), f0.y.push_back(std::abs(start.receptance[s][k]));
      f1.x.push_back(p.f_Hz), f1.y.push_back(std::abs(fitted.receptance[s][k]));
      if (p.phase_deg) pd.x.push_back(p.f_Hz), pd.y.push_back(*p.phase_deg);
      pf.x.push_back(p.f_Hz), pf.y.push_back(std::arg(fitted.receptance[s][k]) * 180.0 / std::numbers::pi);
    }
    mag.series.insert(mag.series.end(), {d, f0, f1});
    if (series.has_phase()) phase.series.insert(phase.series.end(), {pd, pf});
  }
  out.push_back(std::move(mag));
  if (!phase.series.empty()) out.push_back(std::move(phase));
}

void add_decay_figure(const DecayData& data, const Prediction& start, const Prediction& fitted,
                      std::vector<harness::Figure>& out) {
  using harness::Series;
  harness::Figure fig = frequency_figure("fit_decay_rate", "Track decay rate: data, start and fitted model",
                                         "decay rate (dB/m)", harness::Figure::Axes::log_log);
  for (std::size_t s = 0; s < data.series.size(); ++s) {
    const std::string label = geometry::name(data.series[s].direction);
    Series d{"data, " + label, {}, {}, Series::Style::points};
    Series f0{"start, " + label, {}, {}, Series::Style::lines};
    Series f1{"fitted, " + label, {}, {}, Series::Style::lines};
    for (std::size_t k = 0; k < data.series[s].points.size(); ++k) {
      const double f = data.series[s].points[k].f_Hz;
      d.x.push_back(f), d.y.push_back(data.series[s].points[k].decay_dB_per_m);
      f0.x.push_back(f), f0.y.push_back(start.decay_dB_per_m[s][k]);
      f1.x.push_back(f), f1.y.push_back(fitted.decay_dB_per_m[s][k]);
    }
    fig.series.insert(fig.series.end(), {d, f0, f1});
  }
  out.push_back(std::move(fig));
}

}  // namespace

std::vector<harness::Figure> fit_figures(const TrackObjective& objective, const CalibrationResult& r) {
  const Prediction start = objective.predict(r.start);
  const Prediction fitted = objective.predict(r.fitted);
  std::vector<harness::Figure> out;
  if (objective.data().receptance) add_receptance_figures(*objective.data().receptance, start, fitted, out);
  if (objective.data().decay) add_decay_figure(*objective.data().decay, start, fitted, out);
  return out;
}

std::vector<harness::Figure> calibration_figures(const TrackObjective& objective,
                                                 const CalibrationResult& r) {
  std::vector<harness::Figure> figs{convergence_figure(r)};
  for (auto& f : fit_figures(objective, r)) figs.push_back(std::move(f));
  return figs;
}


}  // namespace railvv::calibration_cases
