// The NLopt driver of the track calibration: a global stage over the whole box of bounds, then a
// local stage from the best point found, on the objective of model/calibration/track_objective.hpp;
// then a local sensitivity / identifiability analysis at the optimum.
//
//   calibration::CalibrationOptions opts;                       // or deck::read_calibration(...)
//   opts.parameters = calibration::default_parameters(start);  // vertical pad, sleeper, ballast
//   calibration::CalibrationResult res = calibration::calibrate_track(objective, opts);
//   std::cout << res.summary();
//   track::TrackOptions fitted = res.fitted;
//
// Variables. The optimiser works on x_i = ln(p_i): the parameters span decades, a box [p/10, 10 p]
// becomes a cube of side ln 100, and a step in x is a relative change of p.
// Algorithms: model/calibration/nlopt_algorithm.hpp; either stage may be "none" (skipped: no
// stage at all leaves the start, analysed).
// Stopping rules. Global stage: max_evaluations (DIRECT-L and CRS2 have no convergence test
// worth trusting). Local stage: max_evaluations, x_tolerance (absolute, on ln p: 1e-4 stops when
// no parameter moves by more than 0.01 %), f_tolerance (relative, on J).
// Identifiability. The Jacobian G of the residuals with respect to ln p at the optimum (central
// differences, step 1e-3) gives the linearised covariance of ln p, C = s^2 (G^T G)^-1 with
// s^2 = J / (n - m) the residual variance (n residuals, m parameters): sqrt(C_ii) is the relative
// 1-sigma uncertainty the data's scatter leaves on p_i, C_ij / sqrt(C_ii C_jj) the correlations,
// and the singular values of G (with their right singular vectors) the directions of parameter
// space the data pins down or not. Verdict per parameter: "identifiable" when the relative
// uncertainty is below 10 %, "weakly identifiable" below 50 %, else "not identifiable"; a
// parameter is also "not identifiable" where G has (numerically) no column for it.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "model/calibration/nlopt_algorithm.hpp"
#include "model/calibration/track_objective.hpp"
#include "model/calibration/track_parameter.hpp"

namespace railvv::calibration {

struct FittedParameter {
  TrackParameter id;
  double lower = 0.0;  // bounds, in the parameter's unit; the start is the deck's value
  double upper = 0.0;
};

// The bounds [p / factor, p * factor] around a start p where none are given ([calibration]
// bound_factor): a decade either way.
inline constexpr double kDefaultBoundFactor = 10.0;

// The default choice: vertical pad, sleeper and ballast parameters within a factor `factor` of
// the deck's values. Parameters whose deck value is 0 cannot be fitted on a log scale: error.
std::vector<FittedParameter> default_parameters(const track::TrackOptions& start,
                                                double factor = kDefaultBoundFactor);

struct CalibrationOptions {
  std::vector<FittedParameter> parameters;  // empty: default_parameters(start)
  GlobalAlgorithm global = GlobalAlgorithm::direct_l;
  int global_max_evaluations = 200;
  LocalAlgorithm local = LocalAlgorithm::bobyqa;
  int local_max_evaluations = 400;
  double x_tolerance = 1e-4;   // on ln p
  double f_tolerance = 1e-10;  // relative, on J
  unsigned seed = 1;           // CRS2's random population
  ObjectiveOptions objective;

  void validate() const;  // std::invalid_argument naming the [calibration] key
};

// One evaluation of the objective by the optimiser (CalibrationResult::history, in call order).
struct FitEvaluation {
  enum class Stage { global, local } stage;
  double misfit = 0.0;  // sqrt(J) of this evaluation
  double best = 0.0;    // best sqrt(J) so far
};

struct ParameterEstimate {
  TrackParameter id;
  double start = 0.0, fitted = 0.0, lower = 0.0, upper = 0.0;
  double relative_uncertainty = 0.0;  // 1 sigma, from the covariance of ln p
  double max_correlation = 0.0;       // largest |correlation| with another parameter
  std::string most_correlated;        // that parameter's name
  bool at_bound = false;
  std::string verdict;  // "identifiable", "weakly identifiable", "not identifiable"
};

// The local sensitivity of the residuals to ln p at one point, and what it says about each
// parameter (see the top of this header).
struct Identifiability {
  std::vector<ParameterEstimate> parameters;  // start and fitted: the value at the point
  Eigen::VectorXd singular_values;            // of the residual Jacobian, descending
  Eigen::MatrixXd singular_vectors;           // right singular vectors (columns), in ln p
  Eigen::MatrixXd correlation;
  std::string summary() const;
};

// At `at` (the other parameters as in the objective's start), for the parameters `params`.
Identifiability analyse_identifiability(const TrackObjective& objective,
                                        const std::vector<FittedParameter>& params,
                                        const track::TrackOptions& at);

struct CalibrationResult {
  track::TrackOptions start, fitted;
  std::vector<FittedParameter> parameters;  // what was fitted, with its bounds
  double start_misfit = 0.0;  // sqrt(J) at the start
  double misfit = 0.0;        // sqrt(J) at the optimum
  std::vector<FitEvaluation> history;
  int global_evaluations = 0, local_evaluations = 0;
  std::string global_stop, local_stop;  // NLopt's result codes; empty: no such stage
  Identifiability identifiability;      // at the optimum; its parameters carry the start values
  double seconds = 0.0;

  std::vector<TrackParameter> fitted_ids() const;
  std::string summary() const;
};

CalibrationResult calibrate_track(const TrackObjective& objective, const CalibrationOptions& options);

}  // namespace railvv::calibration
