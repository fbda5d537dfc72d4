// The vehicle's steady state in a constant-radius curve with cant (Section 2.2 of the paper: the
// low-frequency multibody run that gives the single wheelset its boundary conditions), solved as
// the equilibrium of VehicleModel with Ceres Solver, continued from level tangent track.
//
//   SteadyCurving s = solve_steady_curving(model, {speed_m_s, 1.0 / 1000.0, cant_rad});
//   s.state.wheelsets[0].wheels[0].forces.vertical_N;   // wheelset 1, outer wheel, on the rail
//   SeatLoads seats = s.state.wheelsets[0].seats;       // what [boundary] source = "vehicle" uses
//   std::cout << s.summary();
//
// The continuation: level tangent track first (the wheels lowered by their Hertz approach, every
// other unknown zero: the static state, solved), then curvature and cant raised together in
// steps to the deck's, each started from the secant through the last two solutions, or from the
// last where that fails (a step that does not converge is halved, down to min_step, and doubled
// again after each that does). The branch followed is therefore the one connected to the centred
// tangent-track state. Where it folds (no neighbouring equilibrium: a contact point's jump across
// the tread, which a vehicle runs through as a lateral jump), the wheelsets are shifted together by
// a few mm either way and the first shift that converges is taken; where none does, the target
// is solved at once (from the last state, then from tangent track). Each such jump is reported
// (SteadyCurving::jumps), so that a result on another branch never passes unnoticed. Where
// nothing converges (flange climb, a wheel lifting) a CurvingError says where. Every converged step is an
// equilibrium to force_tolerance_N on every body and moment arm of a metre.
// Levenberg-Marquardt with dense QR on central-difference derivatives (the contact table is
// piecewise linear in y, so its derivatives are one-sided at its rows; central differences at
// 1e-6 of a unit straddle a row only at it).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "model/io/computation_error.hpp"
#include "model/vehicle/vehicle_model.hpp"

namespace railvv::vehicle {

// What went wrong, for the deck layer to name the key a user would change.
class CurvingError : public ComputationError {
 public:
  enum class Kind { no_equilibrium, wheel_lift, outside_table };
  CurvingError(Kind kind, const std::string& what) : ComputationError(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

struct SteadyCurvingOptions {
  int continuation_steps = 8;         // steps of curvature and cant from tangent track, at most
  double min_step = 1.0 / 512.0;      // of the whole change, below which a failing step stops it
  double force_tolerance_N = 1e-3;    // every residual (N, or N m for the moments) at convergence
  int max_iterations = 100;           // of Levenberg-Marquardt per step and start
  int restarts = 3;                   // fresh starts of a step from where the last one stopped
  double min_wheel_load_N = 500.0;    // a wheel below it has lifted (its Hertz contact unloaded)
  std::string summary() const;
};

struct SteadyCurving {
  VehicleState state;
  CurvingConditions conditions;
  int continuation_steps = 0;   // taken, halvings included
  int iterations = 0;           // Levenberg-Marquardt's, summed over the steps
  double max_residual_N = 0.0;  // the largest residual at the solution (N or N m)
  // Each jump of the continuation to another branch: at which curvature, and how far the
  // wheelsets moved laterally (the largest of the four).
  struct Jump {
    double curvature_1_per_m = 0.0;
    double lateral_m = 0.0;
  };
  std::vector<Jump> jumps;
  std::string termination;      // Ceres's last message
  // True where a flanging wheel's Y/Q exceeds Nadal's limit at its contact angle.
  bool flange_climb() const;
  std::string summary() const;
};

SteadyCurving solve_steady_curving(const VehicleModel& model, const CurvingConditions& conditions,
                                   const SteadyCurvingOptions& options = {});

}  // namespace railvv::vehicle
