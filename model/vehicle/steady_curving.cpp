#include "model/vehicle/steady_curving.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <ceres/ceres.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>

namespace railvv::vehicle {

using geometry::Side;

namespace {

struct Equilibrium {
  const VehicleModel* model;
  CurvingConditions conditions;
  bool operator()(double const* const* x, double* r) const { return model->residual(x[0], conditions, r); }
};

struct StepResult {
  bool converged = false;
  int iterations = 0;
  double max_residual_N = 0.0;
  std::string termination;
};

double max_residual_N(const VehicleModel& model, const VehicleModel::Unknowns& x, const CurvingConditions& c) {
  VehicleModel::Unknowns r{};
  if (!model.residual(x.data(), c, r.data())) return INFINITY;
  double m = 0.0;
  for (double v : r) m = std::max(m, std::abs(v));
  return 1e3 * m;  // kN -> N
}

// One Levenberg-Marquardt solve of the equilibrium at c from x (x is the solution on success).
StepResult solve_at(const VehicleModel& model, const CurvingConditions& c, VehicleModel::Unknowns& x,
                    const SteadyCurvingOptions& options) {
  VehicleModel::Unknowns trial = x;
  StepResult s;
  // The contact table's fields are piecewise linear in y, so the residual has kinks; where an
  // equilibrium lies at one, the trust region can shrink onto it without reaching the root. A
  // fresh start from where it stopped (a new trust region) crosses the kink.
  for (int attempt = 0; attempt < options.restarts + 1 && !s.converged; ++attempt) {
    ceres::Problem problem;
    auto* cost = new ceres::DynamicNumericDiffCostFunction<Equilibrium, ceres::CENTRAL>(new Equilibrium{&model, c});
    cost->AddParameterBlock(kUnknowns);
    cost->SetNumResiduals(kUnknowns);
    problem.AddResidualBlock(cost, nullptr, trial.data());
    ceres::Solver::Options o;
    o.linear_solver_type = ceres::DENSE_QR;
    o.max_num_iterations = options.max_iterations;
    // The residual is an equilibrium (zero at the solution): tolerances at rounding, and the
    // verdict is the residual itself, checked below.
    o.function_tolerance = 1e-20;
    o.gradient_tolerance = 1e-20;
    o.parameter_tolerance = 1e-14;
    o.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(o, &problem, &summary);
    s.iterations += static_cast<int>(summary.iterations.size());
    s.termination = summary.message;
    s.max_residual_N = max_residual_N(model, trial, c);
    s.converged = s.max_residual_N <= options.force_tolerance_N;
  }
  if (s.converged) x = trial;
  return s;
}

// One start of a jump to another branch at c: where it converges, the jump is recorded (the
// largest lateral move of the four wheelsets) and x becomes its solution.
bool jump_from(const VehicleModel& model, const CurvingConditions& c, VehicleModel::Unknowns start, VehicleModel::Unknowns& x,
               const SteadyCurvingOptions& options, SteadyCurving& out) {
  const StepResult step = solve_at(model, c, start, options);
  out.iterations += step.iterations;
  ++out.continuation_steps;
  if (!step.converged) return false;
  double moved_m = 0.0;
  for (int w = 1; w <= kWheelsets; ++w) {
    const int i = VehicleModel::lateral_unknown(w);
    moved_m = std::max(moved_m, 1e-3 * std::abs(start[i] - x[i]));
  }
  out.jumps.push_back({c.curvature_1_per_m, moved_m});
  x = start;
  return true;
}

// Where the branch followed from tangent track folds (a contact point's jump across the tread
// leaves the lateral equilibrium with no neighbour), the vehicle jumps: the wheelsets shifted
// together by a few mm either way, the first shift that converges at c is the branch taken.
bool jump(const VehicleModel& model, const CurvingConditions& c, VehicleModel::Unknowns& x, const SteadyCurvingOptions& options,
          SteadyCurving& out) {
  for (double shift_mm : {0.5, 1.0, 2.0, 4.0, -0.5, -1.0, -2.0, -4.0}) {
    VehicleModel::Unknowns start = x;
    for (int w = 1; w <= kWheelsets; ++w) start[VehicleModel::lateral_unknown(w)] += shift_mm;
    if (jump_from(model, c, start, x, options, out)) return true;
  }
  return false;
}

// The path's last resort where its continuation stalls short of c (the path raises curvature and
// cant together, through conditions the target itself never has): c solved at once, from the
// last state and then from tangent track.
bool direct(const VehicleModel& model, const CurvingConditions& c, VehicleModel::Unknowns& x, const SteadyCurvingOptions& options,
            SteadyCurving& out) {
  return jump_from(model, c, x, x, options, out) || jump_from(model, c, model.tangent_start(), x, options, out);
}

std::string describe(const CurvingConditions& c) {
  std::ostringstream s;
  s << "V = " << c.speed_m_s * 3.6 << " km/h, ";
  if (c.curvature_1_per_m == 0.0) {
    s << "tangent track";
  } else {
    s << "R = " << 1.0 / c.curvature_1_per_m << " m";
  }
  s << ", cant angle " << c.cant_angle_rad * 1e3 << " mrad";
  return s.str();
}

}  // namespace

std::string SteadyCurvingOptions::summary() const {
  std::ostringstream s;
  s << "steady curving: Ceres Levenberg-Marquardt (dense QR, central differences), " << continuation_steps
    << " continuation steps from level tangent track on the secant (halved to " << min_step
    << " of the change at most, then a jump of the wheelsets by 0.5-4 mm, then the target at once), residual <= "
    << force_tolerance_N << " N on every body, at most " << max_iterations << " iterations a start and " << restarts
    << " restarts a step, wheel lift below " << min_wheel_load_N << " N";
  return s.str();
}

bool SteadyCurving::flange_climb() const {
  for (const WheelsetCurving& w : state.wheelsets) {
    for (const WheelCurving& wheel : w.wheels) {
      if (wheel.climbs_flange()) return true;
    }
  }
  return false;
}

std::string SteadyCurving::summary() const {
  std::ostringstream s;
  s << "steady curving at " << describe(conditions) << ": " << continuation_steps << " steps, " << iterations
    << " iterations, " << jumps.size() << " jump(s) to another branch, largest residual " << max_residual_N << " N"
    << " (" << termination << ")\n";
  for (int w = 0; w < kWheelsets; ++w) {
    const WheelsetCurving& ws = state.wheelsets[w];
    s << "  wheelset " << w + 1 << ": y " << ws.lateral_m * 1e3 << " mm, angle of attack " << ws.angle_of_attack_rad * 1e3
      << " mrad";
    for (Side side : geometry::kSides) {
      const WheelCurving& wc = ws.wheels[geometry::index(side)];
      s << "; " << geometry::name(side) << " Q " << wc.forces.vertical_N * 1e-3 << " kN, Y " << wc.forces.lateral_N * 1e-3
        << " kN, X " << wc.forces.longitudinal_N * 1e-3 << " kN, Y/Q " << wc.y_over_q << (wc.flange_contact ? " (flange)" : "");
    }
    s << "\n";
  }
  s << "  curving resistance " << state.curving_resistance_N << " N";
  return s.str();
}

SteadyCurving solve_steady_curving(const VehicleModel& model, const CurvingConditions& conditions,
                                   const SteadyCurvingOptions& options) {
  SteadyCurving out;
  out.conditions = conditions;
  VehicleModel::Unknowns x = model.tangent_start();
  const auto at = [&](double lambda) {
    return CurvingConditions{conditions.speed_m_s, lambda * conditions.curvature_1_per_m, lambda * conditions.cant_angle_rad};
  };
  StepResult step = solve_at(model, at(0.0), x, options);
  out.iterations += step.iterations;
  ++out.continuation_steps;
  if (!step.converged) {
    throw CurvingError(CurvingError::Kind::no_equilibrium,
                       "vehicle: no equilibrium on level tangent track at " + describe(at(0.0)) + " (largest residual " +
                           std::to_string(step.max_residual_N) + " N: " + step.termination + ")");
  }
  const bool curved = conditions.curvature_1_per_m != 0.0 || conditions.cant_angle_rad != 0.0;
  const double full_step = 1.0 / std::max(1, options.continuation_steps);
  double lambda = 0.0, h = full_step;
  // The last two converged states: the next step starts from their secant's extrapolation (the
  // path's tangent), and from the last state alone where that fails.
  VehicleModel::Unknowns previous = x;
  double previous_lambda = -1.0;
  while (curved && lambda < 1.0) {
    const double next = std::min(1.0, lambda + h);
    VehicleModel::Unknowns trial = x;
    if (previous_lambda >= 0.0) {
      const double ratio = (next - lambda) / (lambda - previous_lambda);
      for (int i = 0; i < kUnknowns; ++i) trial[i] += ratio * (x[i] - previous[i]);
    }
    step = solve_at(model, at(next), trial, options);
    if (!step.converged && previous_lambda >= 0.0) {
      out.iterations += step.iterations;
      trial = x;
      step = solve_at(model, at(next), trial, options);
    }
    out.iterations += step.iterations;
    ++out.continuation_steps;
    if (step.converged) {
      previous = x;
      previous_lambda = lambda;
      x = trial;
      lambda = next;
      h = std::min(full_step, 2.0 * h);
      continue;
    }
    h *= 0.5;
    if (h < options.min_step && jump(model, at(lambda + h), x, options, out)) {
      previous_lambda = -1.0;  // a new branch: no secant across the jump
      lambda += h;
      h = full_step;
      continue;
    }
    if (h < options.min_step && direct(model, conditions, x, options, out)) {
      lambda = 1.0;
      break;
    }
    if (h < options.min_step) {
      throw CurvingError(CurvingError::Kind::no_equilibrium,
                         "vehicle: the steady curving has no equilibrium beyond " + describe(at(lambda)) + " on the way to " +
                             describe(conditions) + " (largest residual " + std::to_string(step.max_residual_N) + " N: " +
                             step.termination + "); flange climb or a curve tighter than the profiles allow");
    }
  }
  out.state = model.state(x.data(), conditions);
  out.max_residual_N = max_residual_N(model, x, conditions);
  out.termination = step.termination;
  for (int w = 0; w < kWheelsets; ++w) {
    const WheelsetCurving& ws = out.state.wheelsets[w];
    const double margin = 0.02 * (model.table().lateral_max_m() - model.table().lateral_min_m());
    if (ws.lateral_m > model.table().lateral_max_m() - margin || ws.lateral_m < model.table().lateral_min_m() + margin) {
      throw CurvingError(CurvingError::Kind::outside_table,
                         "vehicle: wheelset " + std::to_string(w + 1) + " sits at " + std::to_string(ws.lateral_m * 1e3) +
                             " mm, at the edge of the contact table's lateral range at " + describe(conditions));
    }
    for (Side side : geometry::kSides) {
      const double q = ws.wheels[geometry::index(side)].forces.vertical_N;
      if (q < options.min_wheel_load_N) {
        throw CurvingError(CurvingError::Kind::wheel_lift, "vehicle: the " + std::string(geometry::name(side)) + " wheel of wheelset " +
                                                               std::to_string(w + 1) + " lifts (" + std::to_string(q) + " N) at " +
                                                               describe(conditions));
      }
    }
  }
  return out;
}

}  // namespace railvv::vehicle
