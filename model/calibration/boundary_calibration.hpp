// Calibration of the boundary conditions of Section 2.2 with Ceres Solver: the two seat vertical
// forces, the lateral force and the bogie's two longitudinal displacements at the seats, such that
// the steady state (steady_state.hpp) reproduces contact-force targets (by default five, chosen in
// the deck's [boundary.targets] or read from a check table by calibration/boundary_targets.hpp).
// This replaces the paper's low-frequency multi-body run (ADTreS): the default targets are the
// rigid multi-body column of Table 2 (references/validation/coupled/calibration.csv).
//
//   BoundaryTargets targets = BoundaryTargets::from({{"outer_vertical_N", 55e3}});
//   BoundaryCalibration c = calibrate_boundary(model, targets);
//   std::cout << c.summary();   // fitted boundary, residuals, covariance of the estimate
//
// Unknowns are scaled (kN, mm) and residuals are in kN, so the trust region sees a well
// conditioned problem; an unknown whose quantity has no target keeps its start value, so that
// fewer targets leave no direction that no residual sees (but the common bogie offset, which only
// moves the wheelset along the track); the derivatives are central differences of the steady state.
#pragma once

#include <Eigen/Dense>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/simulation/steady_state.hpp"

namespace railvv::calibration {

// The steady-state contact-force quantities to fit, each with its target, in N (forces of the
// wheel on the rail, docs/deck-reference.md#run-primary_suspension-boundary): any of outer_vertical_N, inner_vertical_N, lateral_sum_N,
// outer_longitudinal_N, inner_longitudinal_N.
struct BoundaryTargets {
  std::vector<std::pair<std::string, double>> targets;

  static const std::vector<std::string>& quantities();  // the five, in this order
  // Chosen in a deck ([boundary.targets], model/deck/scenario_deck.hpp); unknown names throw.
  static BoundaryTargets from(std::vector<std::pair<std::string, double>> chosen);
  // The quantity `name` of a steady state.
  static double measured(const std::string& name, const simulation::SteadyState& s);
  std::optional<double> target(const std::string& name) const;
  std::string summary() const;
};

struct BoundaryCalibrationOptions {
  int max_iterations = 25;
  double function_tolerance = 1e-12;
  double relative_step = 1e-4;  // of the central differences, on the scaled unknowns
  std::string summary() const;
};

struct BoundaryCalibration {
  simulation::BoundaryConditions boundary;
  simulation::SteadyState steady;
  Eigen::VectorXd residual_N;                // steady state minus targets, in the targets' order
  Eigen::Matrix<double, 5, 5> covariance;    // of (outer_vertical_N, inner_vertical_N, lateral_N,
                                             // outer offset m, inner offset m) per N² of residual
  int iterations = 0;
  // Ceres's termination. Without convergence the boundary is the least-squares optimum Ceres
  // reached (targets that the contact cannot deliver, e.g. creep forces beyond friction, leave a
  // residual): callers check residual_N, never just this flag.
  std::string termination;
  bool converged = false;
  std::string summary() const;
};

BoundaryCalibration calibrate_boundary(const simulation::CoupledModel& model, const BoundaryTargets& targets,
                                       const BoundaryCalibrationOptions& options = {});

}  // namespace railvv::calibration
