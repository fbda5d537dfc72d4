#include "model/calibration/boundary_calibration.hpp"

#include <ceres/ceres.h>
#include <ceres/covariance.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>
#include <ceres/manifold.h>

#include <algorithm>
#include <array>
#include <memory>
#include <vector>
#include <sstream>

namespace railvv::calibration {

namespace {

using Vector5 = Eigen::Matrix<double, 5, 1>;

// Unknowns in kN and mm.
simulation::BoundaryConditions boundary_of(const double* x) {
  simulation::BoundaryConditions b;
  b.outer_vertical_N = 1e3 * x[0];
  b.inner_vertical_N = 1e3 * x[1];
  b.lateral_N = 1e3 * x[2];
  b.outer_longitudinal_offset_m = 1e-3 * x[3];
  b.inner_longitudinal_offset_m = 1e-3 * x[4];
  return b;
}

// The steady state under the boundary x, started from the last one found: Ceres evaluates
// nearby boundaries one after the other, so Newton starts next to the answer. Every steady state
// found is kept by its boundary, so that the one at Ceres's final iterate is the one reported
// (a fresh solve there could land on another branch of the curving equilibrium).
struct SteadyStateResidual {
  struct Found {
    std::array<double, 5> x;
    simulation::SteadyState state;
  };
  const simulation::CoupledModel& model;
  const BoundaryTargets& targets;
  std::shared_ptr<std::vector<Found>> found = std::make_shared<std::vector<Found>>();

  bool operator()(double const* const* parameters, double* r) const { return (*this)(parameters[0], r); }
  bool operator()(const double* x, double* r) const {
    const simulation::CoupledModel candidate = model.with_boundary(boundary_of(x));
    simulation::SteadyState s;
    simulation::SteadyStateOptions o;
    if (!found->empty()) o.warm_start = &found->back().state;
    try {
      s = simulation::solve_steady_state(candidate, o);
    } catch (const std::runtime_error&) {
      if (!o.warm_start) return false;  // no steady state under these boundary forces: Ceres shortens its step
      // Newton stalled from the neighbour's solution (a contact point appearing between the two):
      // the cold start, once.
      try {
        s = simulation::solve_steady_state(candidate);
      } catch (const std::runtime_error&) {
        return false;
      }
    }
    for (std::size_t i = 0; i < targets.targets.size(); ++i) {
      const auto& [name, value] = targets.targets[i];
      r[i] = 1e-3 * (BoundaryTargets::measured(name, s) - value);  // kN
    }
    found->push_back({{x[0], x[1], x[2], x[3], x[4]}, std::move(s)});
    return true;
  }

  const simulation::SteadyState* at(const double* x) const {
    for (auto it = found->rbegin(); it != found->rend(); ++it) {
      if (std::equal(it->x.begin(), it->x.end(), x)) return &it->state;
    }
    return nullptr;
  }
};

}  // namespace

const std::vector<std::string>& BoundaryTargets::quantities() {
  static const std::vector<std::string> q{"outer_vertical_N", "inner_vertical_N", "lateral_sum_N", "outer_longitudinal_N",
                                          "inner_longitudinal_N"};
  return q;
}

BoundaryTargets BoundaryTargets::from(std::vector<std::pair<std::string, double>> chosen) {
  for (const auto& [name, value] : chosen) {
    if (std::find(quantities().begin(), quantities().end(), name) == quantities().end()) {
      throw std::invalid_argument("boundary calibration target '" + name + "' is not one of outer_vertical_N, "
                                  "inner_vertical_N, lateral_sum_N, outer_longitudinal_N, inner_longitudinal_N");
    }
  }
  if (chosen.empty()) throw std::invalid_argument("boundary calibration: no target chosen");
  return {std::move(chosen)};
}

double BoundaryTargets::measured(const std::string& name, const simulation::SteadyState& s) {
  const auto& outer = s.evaluation.wheels[0].forces;
  const auto& inner = s.evaluation.wheels[1].forces;
  if (name == "outer_vertical_N") return outer.vertical_N;
  if (name == "inner_vertical_N") return inner.vertical_N;
  if (name == "lateral_sum_N") return outer.lateral_N + inner.lateral_N;
  if (name == "outer_longitudinal_N") return outer.longitudinal_N;
  if (name == "inner_longitudinal_N") return inner.longitudinal_N;
  throw std::invalid_argument("unknown boundary calibration quantity '" + name + "'");
}

std::optional<double> BoundaryTargets::target(const std::string& name) const {
  for (const auto& [n, v] : targets) {
    if (n == name) return v;
  }
  return std::nullopt;
}

std::string BoundaryTargets::summary() const {
  std::ostringstream s;
  s << "targets:";
  for (const auto& [name, value] : targets) s << " " << name << " = " << value;
  return s.str();
}

std::string BoundaryCalibrationOptions::summary() const {
  std::ostringstream s;
  s << "Ceres trust region (Levenberg-Marquardt, dense QR), central differences (relative step " << relative_step
    << "), at most " << max_iterations << " iterations";
  return s.str();
}

std::string BoundaryCalibration::summary() const {
  std::ostringstream s;
  s << "calibrated " << boundary.summary() << " after " << iterations << " iterations (" << termination
    << "); residuals [N]: "
    << residual_N.transpose() << "; standard deviation per N of residual: vertical " << std::sqrt(covariance(0, 0))
    << " / " << std::sqrt(covariance(1, 1)) << " N, lateral " << std::sqrt(covariance(2, 2)) << " N, offsets "
    << std::sqrt(covariance(3, 3)) << " / " << std::sqrt(covariance(4, 4)) << " m\n"
    << steady.summary();
  return s.str();
}

BoundaryCalibration calibrate_boundary(const simulation::CoupledModel& model, const BoundaryTargets& targets,
                                       const BoundaryCalibrationOptions& o) {
  // Start from the rigid wheelset's equilibrium under the targets: the seats carry the vertical
  // targets less the weight and inertial loads of the canted frame and the roll moment of the
  // lateral loads about the rail heads; the lateral force is the lateral target less the
  // wheelset's own lateral inertial load; the bogie offsets balance the yaw moment of the
  // longitudinal targets with the longitudinal springs. A quantity without a target takes its
  // value under the default boundary (half the axle load per wheel, no lateral seat force, no yaw).
  const simulation::Scenario& sc = model.scenario();
  constexpr double g = 9.81;
  const double mass = model.wheelset().section().integrals(sc.wheelset.material.density_kg_per_m3).mass_kg;
  const double phi = sc.cant_angle_rad();
  const double centripetal = sc.curve.tangent() ? 0.0 : sc.run.speed_m_s * sc.run.speed_m_s / *sc.curve.radius_m;
  const double s_w = sc.contact.layout.taping_half_distance_m();
  const double lateral_inertial = mass * (centripetal * std::cos(phi) - g * std::sin(phi));
  const double vertical_inertial = mass * (g * std::cos(phi) + centripetal * std::sin(phi));
  const double lateral_sum = targets.target("lateral_sum_N").value_or(lateral_inertial);
  const double half_load = 0.5 * (sc.wheelset.axle_load_N - mass * g) + 0.5 * vertical_inertial;
  const double outer_vertical = targets.target("outer_vertical_N").value_or(half_load);
  const double inner_vertical = targets.target("inner_vertical_N").value_or(half_load);
  const double outer_longitudinal = targets.target("outer_longitudinal_N").value_or(0.0);
  const double inner_longitudinal = targets.target("inner_longitudinal_N").value_or(0.0);
  const double lateral_seat = lateral_sum - lateral_inertial;
  const double roll_moment = lateral_sum * sc.wheelset.nominal_radius_m;  // lateral loads at the rail heads
  const double vertical_share = 0.5 * (outer_vertical + inner_vertical - vertical_inertial);
  const double vertical_split = 0.5 * (outer_vertical - inner_vertical) - roll_moment / (2.0 * s_w);
  const double offset = (outer_longitudinal - inner_longitudinal) * s_w /
                        (2.0 * sc.suspension.longitudinal_stiffness_N_per_m * sc.wheelset.axle_box_y_m);
  double x[5] = {1e-3 * (vertical_share + vertical_split), 1e-3 * (vertical_share - vertical_split), 1e-3 * lateral_seat,
                 1e3 * offset, -1e3 * offset};

  // The steady state at that start by continuation in the yaw moment: from centred bogie offsets
  // up to the start's, each step warm-started from the last, since a cold Newton start cannot
  // reach the flange-contact branch a large yaw moment puts the wheelset on.
  auto* functor = new SteadyStateResidual{model, targets};
  const auto found = functor->found;
  // Where the start's yaw moment exceeds what the creep forces can balance, Ceres starts from the
  // last offsets that have a steady state.
  constexpr int kContinuationSteps = 8;
  const double offsets[2] = {x[3], x[4]};
  for (int k = 0; k <= kContinuationSteps; ++k) {
    double xk[5] = {x[0], x[1], x[2], offsets[0] * k / kContinuationSteps, offsets[1] * k / kContinuationSteps};
    double r[5];
    if (!(*functor)(xk, r)) {
      if (k == 0) {
        throw simulation::SteadyStateError("boundary calibration: no steady state at the start " + boundary_of(xk).summary());
      }
      break;
    }
    x[3] = xk[3];
    x[4] = xk[4];
  }

  ceres::Problem problem;
  ceres::NumericDiffOptions diff;
  diff.relative_step_size = o.relative_step;
  auto* cost = new ceres::DynamicNumericDiffCostFunction<SteadyStateResidual, ceres::CENTRAL>(functor, ceres::TAKE_OWNERSHIP, diff);
  cost->AddParameterBlock(5);
  cost->SetNumResiduals(static_cast<int>(targets.targets.size()));
  problem.AddResidualBlock(cost, nullptr, x);
  // Fewer targets than unknowns leave directions that no residual sees, along which the trust
  // region would wander onto boundaries without a steady state: an unknown whose quantity has no
  // target keeps its start (each vertical seat force its wheel's vertical target, the lateral force
  // the lateral sum, the two bogie offsets the longitudinal targets).
  std::vector<int> held;
  if (!targets.target("outer_vertical_N")) held.push_back(0);
  if (!targets.target("inner_vertical_N")) held.push_back(1);
  if (!targets.target("lateral_sum_N")) held.push_back(2);
  if (!targets.target("outer_longitudinal_N") && !targets.target("inner_longitudinal_N")) {
    held.push_back(3);
    held.push_back(4);
  }
  if (!held.empty()) problem.SetManifold(x, new ceres::SubsetManifold(5, held));
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = o.max_iterations;
  options.function_tolerance = o.function_tolerance;
  options.parameter_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.logging_type = ceres::SILENT;
  // The steady state has several branches (the lateral position of a wheelset in a curve is
  // set by flange and creep forces together): small trust regions keep the iterates, and the
  // warm-started steady states, on the branch they started from.
  options.initial_trust_region_radius = 1.0;
  options.max_trust_region_radius = 5.0;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    throw simulation::SteadyStateError("boundary calibration: Ceres found no usable solution: " + summary.BriefReport());
  }

  BoundaryCalibration c;
  c.boundary = boundary_of(x);
  const SteadyStateResidual finder{model, targets, found};
  const simulation::SteadyState* at_solution = finder.at(x);
  if (!at_solution) {
    throw simulation::SteadyStateError("boundary calibration: Ceres's solution was never evaluated (" +
                                       summary.BriefReport() + ")");
  }
  c.steady = *at_solution;
  c.termination = ceres::TerminationTypeToString(summary.termination_type);
  c.converged = summary.termination_type == ceres::CONVERGENCE;
  c.residual_N.resize(static_cast<Eigen::Index>(targets.targets.size()));
  for (std::size_t i = 0; i < targets.targets.size(); ++i) {
    c.residual_N(static_cast<Eigen::Index>(i)) = BoundaryTargets::measured(targets.targets[i].first, c.steady) - targets.targets[i].second;
  }
  c.iterations = static_cast<int>(summary.iterations.size());
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  // The common bogie offset moves the wheelset along the track and nothing else, and fewer targets
  // than unknowns leave more such directions: the pseudo-inverse drops them.
  co.null_space_rank = -1;
  ceres::Covariance covariance(co);
  std::vector<std::pair<const double*, const double*>> blocks{{x, x}};
  Eigen::Matrix<double, 5, 5, Eigen::RowMajor> cov_scaled;
  if (covariance.Compute(blocks, &problem) && covariance.GetCovarianceBlock(x, x, cov_scaled.data())) {
    // From (kN, mm) per kN² of residual to (N, m) per N².
    const Vector5 unit = (Vector5() << 1.0, 1.0, 1.0, 1e-6, 1e-6).finished();
    c.covariance = unit.asDiagonal() * cov_scaled * unit.asDiagonal();
  } else {
    c.covariance.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return c;
}

}  // namespace railvv::calibration
