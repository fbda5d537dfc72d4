#include "uncertainty/consistent_reading.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace railvv::uncertainty {

double Claim::miss(double value) const {
  const double deviation = std::abs(value - reference);
  if (!(allowed > 0.0)) return deviation > 0.0 ? 1.0 : 0.0;
  return std::max(0.0, deviation / allowed - 1.0);
}

int ReadingEvaluation::met() const {
  int n = 0;
  for (std::size_t i = 0; i < values.size(); ++i) n += values[i].measured && misses[i] == 0.0;
  return n;
}

const char* to_string(ReadingEvaluation::Stage stage) {
  switch (stage) {
    case ReadingEvaluation::Stage::nominal: return "nominal";
    case ReadingEvaluation::Stage::lhs: return "lhs";
    case ReadingEvaluation::Stage::local: return "local";
  }
  return "?";
}

void ConsistentReadingOptions::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("consistent reading: " + what); };
  if (lhs_points < 1) fail("lhs_points " + std::to_string(lhs_points) + ": expected at least 1");
  if (local_evaluations < 0) fail("local_evaluations " + std::to_string(local_evaluations) + ": expected 0 or more");
  if (!(initial_step > 0.0 && initial_step <= 1.0)) fail("initial_step " + std::to_string(initial_step) + ": expected (0, 1] of each range");
  if (!(x_tolerance > 0.0 && x_tolerance < 1.0)) fail("x_tolerance " + std::to_string(x_tolerance) + ": expected (0, 1) of each range");
  if (!(unmeasured_miss > 0.0 && std::isfinite(unmeasured_miss))) fail("unmeasured_miss: expected a positive number of tolerances");
}

std::string ConsistentReadingOptions::summary() const {
  std::ostringstream s;
  s << "  lhs_points        " << lhs_points << "  (the first stage's Latin hypercube over every input)\n"
    << "  seed              " << seed << "  (of the hypercube)\n"
    << "  local_algorithm   " << calibration::nlopt_name(local_algorithm) << "  (NLopt, derivative-free, bound-constrained, over the ranges)\n"
    << "  local_evaluations " << local_evaluations << "  (at most, in the local stage)\n"
    << "  initial_step      " << initial_step << "  (of each range)\n"
    << "  x_tolerance       " << x_tolerance << "  (of each range)\n"
    << "  unmeasured_miss   " << unmeasured_miss << "  (tolerances, for a claim whose run failed at a point)\n";
  return s.str();
}

namespace {

ReadingEvaluation evaluated(ReadingEvaluation::Stage stage, deck::Overrides point, std::vector<ClaimValue> values,
                            const std::vector<Claim>& claims, const ConsistentReadingOptions& o) {
  if (values.size() != claims.size()) {
    throw std::logic_error("consistent reading: the evaluator gave " + std::to_string(values.size()) + " values for " +
                           std::to_string(claims.size()) + " claims");
  }
  ReadingEvaluation e;
  e.stage = stage;
  e.point = std::move(point);
  e.values = std::move(values);
  for (std::size_t i = 0; i < claims.size(); ++i) {
    const ClaimValue& v = e.values[i];
    e.misses.push_back(v.measured && std::isfinite(v.value) ? claims[i].miss(v.value) : o.unmeasured_miss);
    e.objective += e.misses.back();
  }
  return e;
}

const deck::Override& override_of(const deck::Overrides& point, const std::string& key) {
  for (const auto& o : point) {
    if (o.key == key) return o;
  }
  throw std::logic_error("consistent reading: the point sets no " + key);
}

}  // namespace

ConsistentReading search_consistent_reading(const std::vector<Factor>& factors, const std::vector<Claim>& claims,
                                            const ConsistentReadingOptions& o, const ClaimEvaluator& evaluate,
                                            const std::vector<ClaimValue>& nominal_values) {
  o.validate();
  if (claims.empty()) throw std::invalid_argument("consistent reading: no claim to meet");
  if (factors.empty()) throw std::invalid_argument("consistent reading: no input to vary");
  for (const Factor& f : factors) {
    if (!f.range && f.values.empty()) throw std::invalid_argument("consistent reading: " + f.key + " has neither a range nor readings");
  }
  const auto start = std::chrono::steady_clock::now();
  ConsistentReading r;
  r.factors = factors;
  r.claims = claims;
  r.options = o;
  r.evaluations.push_back(evaluated(ReadingEvaluation::Stage::nominal, {}, nominal_values, claims, o));
  const auto run = [&](ReadingEvaluation::Stage stage, deck::Overrides point) -> const ReadingEvaluation& {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<ClaimValue> values = evaluate(point);
    r.evaluations.push_back(evaluated(stage, std::move(point), std::move(values), claims, o));
    r.evaluations.back().wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r.evaluations.back();
  };

  Design lhs;
  lhs.kind = Design::Kind::lhs;
  lhs.points = o.lhs_points;
  lhs.seed = o.seed;
  std::size_t best_lhs = 0;
  for (DesignPoint& p : make_points(factors, lhs)) {
    for (auto& x : p.overrides) x.origin = "consistent reading (hypercube)";
    const double objective = run(ReadingEvaluation::Stage::lhs, std::move(p.overrides)).objective;
    if (best_lhs == 0 || objective < r.evaluations[best_lhs].objective) best_lhs = r.evaluations.size() - 1;
  }

  // The local stage: the ranges free on [0, 1] each, the readings fixed at the hypercube's best.
  std::vector<std::size_t> free;
  for (std::size_t k = 0; k < factors.size(); ++k) {
    if (factors[k].range) free.push_back(k);
  }
  const deck::Overrides fixed_point = r.evaluations[best_lhs].point;
  if (o.local_algorithm == calibration::LocalAlgorithm::none || o.local_evaluations == 0) {
    r.local_result = "not run (local_algorithm " + std::string(calibration::nlopt_name(o.local_algorithm)) + ", local_evaluations " + std::to_string(o.local_evaluations) + ")";
  } else if (free.empty()) {
    r.local_result = "not run (no input with a range)";
  } else if (r.evaluations[best_lhs].objective == 0.0) {
    r.local_result = "not run (the hypercube's best point meets every claim)";
  } else {
    const auto to_point = [&](const std::vector<double>& x) {
      deck::Overrides point = fixed_point;
      for (std::size_t j = 0; j < free.size(); ++j) {
        const FactorRange& range = *factors[free[j]].range;
        for (auto& ov : point) {
          if (ov.key != factors[free[j]].key) continue;
          ov.value = range.lo + std::clamp(x[j], 0.0, 1.0) * (range.hi - range.lo);
          ov.origin = "consistent reading (local)";
        }
      }
      return point;
    };
    std::vector<double> x0;
    for (std::size_t k : free) {
      const FactorRange& range = *factors[k].range;
      const double v = std::get<double>(override_of(fixed_point, factors[k].key).value);
      x0.push_back(std::clamp((v - range.lo) / (range.hi - range.lo), 0.0, 1.0));
    }
    nlopt::opt opt(calibration::nlopt_algorithm(o.local_algorithm), static_cast<unsigned>(free.size()));
    opt.set_lower_bounds(std::vector<double>(free.size(), 0.0));
    opt.set_upper_bounds(std::vector<double>(free.size(), 1.0));
    opt.set_maxeval(o.local_evaluations);
    opt.set_initial_step(o.initial_step);
    opt.set_xtol_abs(o.x_tolerance);
    // Every claim met (objective 0): nothing left to gain. NLopt stops below stopval, strictly.
    opt.set_stopval(std::numeric_limits<double>::min());
    // NLopt's C++ wrapper swallows the message of an exception thrown in the callback: keep it.
    struct Context {
      std::function<double(const std::vector<double>&)> objective;
      nlopt::opt* opt;
      std::exception_ptr error;
    } ctx{[&, start = x0](const std::vector<double>& x) {
            // NLopt evaluates its start first: the hypercube's best point, already run (the cases
            // are deterministic), whose readings its scaled copy would only round.
            if (x == start) return r.evaluations[best_lhs].objective;
            return run(ReadingEvaluation::Stage::local, to_point(x)).objective;
          },
          &opt, nullptr};
    opt.set_min_objective(
        [](const std::vector<double>& x, std::vector<double>&, void* data) -> double {
          auto* c = static_cast<Context*>(data);
          try {
            return c->objective(x);
          } catch (...) {
            c->error = std::current_exception();
            c->opt->force_stop();
            return std::numeric_limits<double>::max();
          }
        },
        &ctx);
    double objective = 0.0;
    nlopt::result code = nlopt::FAILURE;
    try {
      code = opt.optimize(x0, objective);
    } catch (const nlopt::roundoff_limited&) {
      code = nlopt::ROUNDOFF_LIMITED;
    } catch (const nlopt::forced_stop&) {
      code = nlopt::FORCED_STOP;
    }
    if (ctx.error) std::rethrow_exception(ctx.error);
    r.local_result = nlopt_result_to_string(static_cast<nlopt_result>(code));
  }
  for (std::size_t i = 1; i < r.evaluations.size(); ++i) {
    if (r.evaluations[i].objective < r.evaluations[r.best_index].objective) r.best_index = i;
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace railvv::uncertainty
