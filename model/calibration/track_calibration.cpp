#include "model/calibration/track_calibration.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <exception>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace railvv::calibration {

std::vector<FittedParameter> default_parameters(const track::TrackOptions& start, double factor) {
  std::vector<FittedParameter> out;
  for (TrackParameter p : default_fitted_parameters()) {
    const double v = value(start, p);
    out.push_back({p, v / factor, v * factor});
  }
  return out;
}

void CalibrationOptions::validate() const {
  if (global_max_evaluations < 1 && global != GlobalAlgorithm::none)
    throw std::invalid_argument("calibration.global.max_evaluations must be >= 1");
  if (local_max_evaluations < 1 && local != LocalAlgorithm::none)
    throw std::invalid_argument("calibration.local.max_evaluations must be >= 1");
  if (!(x_tolerance > 0.0)) throw std::invalid_argument("calibration.local.x_tolerance must be > 0");
  if (!(f_tolerance >= 0.0)) throw std::invalid_argument("calibration.local.f_tolerance must be >= 0");
  for (const auto& p : parameters) {
    const std::string key = std::string("calibration.fit.") + info(p.id).name;
    if (!(p.lower > 0.0) || !(p.upper > p.lower) || !std::isfinite(p.upper))
      throw std::invalid_argument(key + ": bounds must satisfy 0 < lower < upper (finite)");
  }
}

namespace {

double rms(const Eigen::VectorXd& r) { return std::sqrt(r.squaredNorm()); }

// The objective as a function of x = ln p, recording every evaluation.
class LogSpaceProblem {
 public:
  LogSpaceProblem(const TrackObjective& objective, const std::vector<FittedParameter>& params,
                  const track::TrackOptions& start)
      : objective_(objective), params_(params), start_(start) {}

  track::TrackOptions options_at(const std::vector<double>& x) const {
    track::TrackOptions o = start_;
    for (std::size_t i = 0; i < params_.size(); ++i) set_value(o, params_[i].id, std::exp(x[i]));
    return o;
  }
  Eigen::VectorXd residuals(const std::vector<double>& x) const {
    return objective_.residuals(options_at(x));
  }
  double evaluate(const std::vector<double>& x, FitEvaluation::Stage stage) {
    const double m = rms(residuals(x));
    best_ = history_.empty() ? m : std::min(best_, m);
    history_.push_back({stage, m, best_});
    return m * m;
  }
  std::vector<FitEvaluation>& history() { return history_; }

 private:
  const TrackObjective& objective_;
  const std::vector<FittedParameter>& params_;
  track::TrackOptions start_;
  std::vector<FitEvaluation> history_;
  double best_ = 0.0;
};

struct StageResult {
  std::vector<double> x;
  double J = 0.0;
  int evaluations = 0;
  std::string stop;
};

StageResult run_stage(nlopt::algorithm algorithm, LogSpaceProblem& problem, FitEvaluation::Stage stage,
                      std::vector<double> x0, const std::vector<double>& lo,
                      const std::vector<double>& hi, int max_evaluations, double x_tolerance,
                      double f_tolerance) {
  nlopt::opt opt(algorithm, static_cast<unsigned>(x0.size()));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_maxeval(max_evaluations);
  if (stage == FitEvaluation::Stage::local) {
    opt.set_xtol_abs(x_tolerance);
    opt.set_ftol_rel(f_tolerance);
    opt.set_initial_step(0.1);  // 10 % in every parameter
  }
  // NLopt's C++ wrapper swallows the message of an exception thrown in the callback: keep it.
  struct Context {
    LogSpaceProblem* problem;
    FitEvaluation::Stage stage;
    std::exception_ptr error;
    nlopt::opt* opt;
    int evaluations = 0;
  } ctx{&problem, stage, nullptr, &opt};
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>&, void* data) -> double {
        auto* c = static_cast<Context*>(data);
        ++c->evaluations;
        try {
          return c->problem->evaluate(x, c->stage);
        } catch (...) {
          c->error = std::current_exception();
          c->opt->force_stop();
          return std::numeric_limits<double>::max();
        }
      },
      &ctx);
  StageResult r;
  r.x = std::move(x0);
  nlopt::result code = nlopt::FAILURE;
  try {
    code = opt.optimize(r.x, r.J);
  } catch (const nlopt::roundoff_limited&) {
    code = nlopt::ROUNDOFF_LIMITED;  // the best point so far is in r.x: keep it
    r.J = opt.last_optimum_value();
  } catch (const nlopt::forced_stop&) {
    code = nlopt::FORCED_STOP;
  }
  if (ctx.error) std::rethrow_exception(ctx.error);
  r.evaluations = ctx.evaluations;
  r.stop = nlopt_result_to_string(static_cast<nlopt_result>(code));
  return r;
}

std::string format_percent(double fraction) {
  std::ostringstream o;
  o << std::setprecision(3) << 100.0 * fraction << "%";
  return o.str();
}

std::string verdict(double relative_uncertainty) {
  if (relative_uncertainty < 0.1) return "identifiable";
  if (relative_uncertainty < 0.5) return "weakly identifiable";
  return "not identifiable";
}

}  // namespace

CalibrationResult calibrate_track(const TrackObjective& objective, const CalibrationOptions& options_in) {
  CalibrationOptions options = options_in;
  const track::TrackOptions& start = objective.inputs().track;
  if (options.parameters.empty()) options.parameters = default_parameters(start);
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t m = options.parameters.size();
  std::vector<double> x0(m), lo(m), hi(m);
  for (std::size_t i = 0; i < m; ++i) {
    const auto& p = options.parameters[i];
    const double v = value(start, p.id);
    const std::string key = std::string("calibration.fit.") + info(p.id).name;
    if (!(v > 0.0))
      throw std::invalid_argument(key + ": the deck's value (the starting point) is " +
                                  std::to_string(v) + "; a fitted parameter must start > 0");
    if (v < p.lower || v > p.upper)
      throw std::invalid_argument(key + ": the deck's value " + std::to_string(v) +
                                  " lies outside the bounds [" + std::to_string(p.lower) + ", " +
                                  std::to_string(p.upper) + "]");
    x0[i] = std::log(v);
    lo[i] = std::log(p.lower);
    hi[i] = std::log(p.upper);
  }
  LogSpaceProblem problem(objective, options.parameters, start);
  CalibrationResult res;
  res.start = start;
  res.start_misfit = rms(problem.residuals(x0));

  std::vector<double> x_best = x0;
  double J_best = res.start_misfit * res.start_misfit;
  if (options.global != GlobalAlgorithm::none) {
    if (options.global == GlobalAlgorithm::crs2_lm) nlopt::srand(options.seed);
    const auto g = run_stage(nlopt_algorithm(options.global), problem, FitEvaluation::Stage::global, x0, lo, hi,
                             options.global_max_evaluations, 0.0, 0.0);
    res.global_evaluations = g.evaluations;
    res.global_stop = g.stop;
    if (g.J < J_best) x_best = g.x, J_best = g.J;
  }
  if (options.local != LocalAlgorithm::none) {
    const auto l = run_stage(nlopt_algorithm(options.local), problem, FitEvaluation::Stage::local, x_best, lo, hi,
                             options.local_max_evaluations, options.x_tolerance, options.f_tolerance);
    res.local_evaluations = l.evaluations;
    res.local_stop = l.stop;
    if (l.J <= J_best) x_best = l.x, J_best = l.J;
  }
  res.fitted = problem.options_at(x_best);
  res.misfit = rms(problem.residuals(x_best));
  res.history = std::move(problem.history());
  res.parameters = options.parameters;
  res.identifiability = analyse_identifiability(objective, options.parameters, res.fitted);
  for (std::size_t i = 0; i < m; ++i) {
    auto& e = res.identifiability.parameters[i];
    e.start = value(start, e.id);
    e.at_bound = std::abs(x_best[i] - lo[i]) < 1e-6 || std::abs(x_best[i] - hi[i]) < 1e-6;
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

Identifiability analyse_identifiability(const TrackObjective& objective,
                                        const std::vector<FittedParameter>& params,
                                        const track::TrackOptions& at) {
  const std::size_t m = params.size();
  std::vector<double> x(m);
  for (std::size_t i = 0; i < m; ++i) x[i] = std::log(value(at, params[i].id));
  const LogSpaceProblem problem(objective, params, at);
  const Eigen::VectorXd r = problem.residuals(x);
  // Jacobian of the residuals in ln p (central differences).
  constexpr double h = 1e-3;
  Eigen::MatrixXd G(r.size(), m);
  for (std::size_t j = 0; j < m; ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    G.col(j) = (problem.residuals(xp) - problem.residuals(xm)) / (2.0 * h);
  }
  Identifiability id;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(G, Eigen::ComputeThinV);
  id.singular_values = svd.singularValues();
  id.singular_vectors = svd.matrixV();
  const double dof = std::max<double>(1.0, static_cast<double>(r.size()) - static_cast<double>(m));
  const double s2 = r.squaredNorm() / dof;
  const double s_max = id.singular_values.size() ? id.singular_values(0) : 0.0;
  // C = s^2 V diag(1/sigma^2) V^T, over the directions the data resolves at all.
  std::vector<bool> resolved(m);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(m, m);
  for (std::size_t k = 0; k < m; ++k) {
    const double s = id.singular_values(k);
    resolved[k] = s > 1e-10 * s_max && s > 0.0;
    if (resolved[k])
      C += s2 / (s * s) * id.singular_vectors.col(k) * id.singular_vectors.col(k).transpose();
  }
  id.correlation = Eigen::MatrixXd::Identity(m, m);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < m; ++j)
      if (i != j && C(i, i) > 0.0 && C(j, j) > 0.0)
        id.correlation(i, j) = C(i, j) / std::sqrt(C(i, i) * C(j, j));
  for (std::size_t i = 0; i < m; ++i) {
    ParameterEstimate e;
    e.id = params[i].id;
    e.start = e.fitted = value(at, e.id);
    e.lower = params[i].lower;
    e.upper = params[i].upper;
    bool unresolved = false;  // part of a direction the data does not see at all
    for (std::size_t k = 0; k < m; ++k)
      if (!resolved[k] && std::abs(id.singular_vectors(i, k)) > 1e-3) unresolved = true;
    e.relative_uncertainty = unresolved ? std::numeric_limits<double>::infinity() : std::sqrt(C(i, i));
    for (std::size_t j = 0; j < m; ++j) {
      if (j == i || std::abs(id.correlation(i, j)) <= e.max_correlation) continue;
      e.max_correlation = std::abs(id.correlation(i, j));
      e.most_correlated = info(params[j].id).name;
    }
    e.verdict = verdict(e.relative_uncertainty);
    id.parameters.push_back(e);
  }
  return id;
}

std::vector<TrackParameter> CalibrationResult::fitted_ids() const {
  std::vector<TrackParameter> ids;
  for (const auto& p : parameters) ids.push_back(p.id);
  return ids;
}

std::string Identifiability::summary() const {
  std::ostringstream o;
  o << std::setprecision(4);
  o << std::left << std::setw(34) << "parameter" << std::right << std::setw(12) << "start"
    << std::setw(12) << "fitted" << std::setw(12) << "1-sigma" << std::setw(8) << "|corr|"
    << "  verdict\n";
  for (const auto& p : parameters) {
    o << std::left << std::setw(34) << info(p.id).name << std::right << std::setw(12) << p.start
      << std::setw(12) << p.fitted << std::setw(12)
      << (std::isfinite(p.relative_uncertainty) ? format_percent(p.relative_uncertainty) : "unbounded")
      << std::setw(8) << std::setprecision(2) << p.max_correlation << std::setprecision(4) << "  "
      << p.verdict << (p.at_bound ? " (at a bound)" : "")
      << (p.max_correlation > 0.95 ? " (correlated with " + p.most_correlated + ")" : "") << "\n";
  }
  o << "singular values of the residual Jacobian (relative to the largest):";
  for (Eigen::Index k = 0; k < singular_values.size(); ++k)
    o << " " << singular_values(k) / singular_values(0);
  return o.str();
}

std::string CalibrationResult::summary() const {
  std::ostringstream o;
  o << std::setprecision(4);
  o << "misfit (rms log) " << start_misfit << " at the start -> " << misfit << " fitted; "
    << global_evaluations << " global + " << local_evaluations << " local evaluations ("
    << (global_stop.empty() ? "no global stage" : global_stop) << ", "
    << (local_stop.empty() ? "no local stage" : local_stop) << "), "
    << seconds << " s\n"
    << identifiability.summary();
  return o.str();
}

}  // namespace railvv::calibration
