// The fast integration path of the coupled model ([run] integrator = "fast"): the same equations
// as CoupledModel::evaluate + CentralDifference (the reference path), integrated from their
// structure:
//
//  * the linear, diagonal parts exactly (ExactOscillators): every free-rail mode with its own
//    omega and damping, the diagonal of the wheelset's eq. (26), the sleepers as free masses,
//    each under its forces ramped from f_n to f_{n+1} over the step (first-order hold: predict
//    with f_n held, evaluate f_{n+1} at the prediction, correct positions and rates);
//  * the contact implicitly (ImplicitContact): f_{n+1} at every contact point solved, linearised
//    about the prediction, against the wheel's and the rails' point responses over the step -
//    one contact evaluation per step (and six of the force model alone for its derivatives);
//  * the sleeper supports implicitly too, through the Bloch structure of the equally spaced
//    sleepers (track::BlochSupports): the sleepers are stepped in station harmonics, where the
//    supports act harmonic by harmonic (a 9 x 9 matrix per harmonic, precomputed), so there is
//    no N x modes product and no transform per step, and the stiff pads against the rails' light
//    high modes no longer set the step. They are solved before the contact, whose implicit step
//    sees their change through the rails (FastRail::support_response): the truncated modes couple
//    a contact to the nearest sleepers within a step, and without it the contact's linearisation
//    misses a quarter of the rail's motion there at 4x the reference step and rings at period two;
//  * the seats and the off-diagonal part of eq. (26)'s gyroscopic and stiffness matrices
//    explicitly (forces at the prediction), slow against the step;
//  * the rails' modes in cos / sin pairs (FastRail): the last step's load and correction, the next
//    step's prediction, the sums at the moving contact and the fold onto the sleepers' harmonics
//    in one vectorised pass per step;
//  * eq. (26)'s off-diagonal coupling by its blocks between harmonics (BlockSparseMatrix);
//  * the wheel's step compliance at the contact from its surface tables' rows, their products
//    summed over the modes only when a point moves to other rows (WheelCompliance);
//  * the dense products left (those blocks, the supports' implicit step, the wheel's surface
//    sums) as plain loops compiled as target clones (AVX-512, AVX2,
//    baseline: the machine's widest vectors, picked at load time).
//
// The step is then set by accuracy (fast_time_step_s(): three times the reference's default).
// A run's first steps are taken in substeps (FastIntegratorOptions): a static steady state is not
// at rest in the dynamic model (the rigid tangent's lateral force leaves its 607 N for 1.9 kN
// within 14 us), and the first-order hold of a full step misses that start by 18 %, where the
// substeps follow the converged reference.
//
//   FastIntegrator integ(model, h, steady.state, {.phase_timing = true});
//   while (integ.state_for_outputs().t_s < T) integ.step();   // DivergenceError as CentralDifference
//   integ.timing();                                  // wall seconds in contact / wheelset / track
//   integ.state();                                   // the whole state, the track's brought up to date
//
// It models CoupledIntegrator (integrator.hpp), as CentralDifference does. A step's forces are
// one call (solve_forces) whose phases pass tokens, so that their order is the type's.
//
// evaluation() holds the contact, seat and point outputs as the reference's, the contact's moved to
// the end of the step along the linearisation (apply_increments); its qdd is the explicit
// (non-diagonal) acceleration the step holds, not the total one, and it has no rail or sleeper
// accelerations (FastRail holds the rails' forces, the sleepers are kept in harmonics). The whole
// state is checked for non-finite values every kFullCheckEvery steps, the wheelset's forces every
// step.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "model/simulation/block_sparse_matrix.hpp"
#include "model/simulation/central_difference.hpp"
#include "model/simulation/coupled_model.hpp"
#include "model/simulation/exact_oscillators.hpp"
#include "model/simulation/fast_rail.hpp"
#include "model/track/rail_loads.hpp"
#include "model/track/rail_residual.hpp"
#include "model/simulation/implicit_contact.hpp"
#include "model/simulation/integrator.hpp"
#include "model/simulation/wheel_compliance.hpp"
#include "model/track/bloch_supports.hpp"

namespace railvv::simulation {

struct FastIntegratorOptions {
  // The first start_steps steps are each taken as start_substeps steps of h / start_substeps (by
  // a second FastIntegrator), after which the integrator restarts from their state. The default,
  // three steps of the default fast step in thirds (the reference's default step), covers the
  // start's transient (~40 us); 0 or 1 turns it off.
  int start_steps = 3;
  int start_substeps = 3;
  // Whether the steps time their phases (timing(): contact / wheelset / track, the rails' passes),
  // at two clock reads a phase, 16 a step. Off by default: a step then reads no clock and
  // timing() is empty. `railvv perf`'s fast-path figures and the scaling sweep turn it on
  // (SimulationOptions::phase_timing).
  bool phase_timing = false;
};

class FastIntegrator {
 public:
  // Throws std::invalid_argument when h is not positive or an option is negative.
  FastIntegrator(const CoupledModel& model, double time_step_s, CoupledState initial, const FastIntegratorOptions& options = {});
  ~FastIntegrator();

  void step();
  // The whole state. The steps leave the rails' modal coordinates in FastRail's layout (a load
  // pending) and the sleepers' in their harmonics; this brings the state's up to date first, when a
  // step came since: a pass over both rails' modes (FastRail::state) and the sleepers' transform,
  // which the steps defer on purpose (one pass over the modes a step, not two). Hence not const.
  const CoupledState& state();
  // The state without bringing the track's coordinates up to date: what simulate()'s outputs
  // read, which use none of them.
  const CoupledState& state_for_outputs() const;
  const Evaluation& evaluation() const { return evaluation_; }
  double time_step_s() const { return h_; }
  long steps() const { return steps_; }
  // Empty unless FastIntegratorOptions::phase_timing.
  std::optional<StepTiming> timing() const { return phase_timing_ ? std::optional<StepTiming>(timing_) : std::nullopt; }

 private:
  // Which forces a pass solves: a step's (implicit contact and supports, the rails' prediction
  // and the ramp's correction) or those at a state to start from (explicit, no correction).
  enum class Forces { at_state, step };
  // The forces of a step or a start, in the one order they need: every force at state_ but the
  // supports' (evaluate), the supports (solve_supports: the contact's implicit step sees their
  // change through the rails), the contact (finish_contact), the sleepers and the rails' loads
  // (finish_supports). Each phase returns the token the next one takes, and only the phase before
  // can make it, so no other order compiles.
  void solve_forces(Forces forces);
  class Evaluated;
  class SupportsSolved;
  class ContactSolved;
  // Every force at state_ (the predicted state, in a step; a step: the rails' prediction too)
  // but the supports': the contact and its generalised forces on the wheelset, the seats and
  // off-diagonal eq. (26); the rails' station motion folded into station_u_, station_v_.
  Evaluated evaluate(Forces forces);
  // The supports' forces; in a step, those at the end of the step (BlochSupports::implicit_forces)
  // in place of those at the predicted state. Given to the rails (FastRail::support_forces).
  SupportsSolved solve_supports(Forces forces, Evaluated);
  // The contact's rail loads; in a step, first the force at the end of the step (ImplicitContact)
  // in place of the predicted one.
  ContactSolved finish_contact(Forces forces, SupportsSolved);
  // The sleepers' accelerations and the rails' loads; in a step, with the ramp's correction.
  void finish_supports(Forces forces, ContactSolved);
  // The forces at state_ for a step to start from (the set-up, the end of the start's substeps).
  void start_from_state();

  static constexpr long kFullCheckEvery = 64;
  const CoupledModel& model_;
  double h_;
  CoupledState state_;
  bool track_current_ = true;
  Evaluation evaluation_;
  long steps_ = 0;
  bool phase_timing_;
  StepTiming timing_;

  // While the start's substeps run (FastIntegratorOptions), the integrator that takes them.
  std::unique_ptr<FastIntegrator> start_;
  int start_steps_ = 0, start_substeps_ = 1;
  ExactOscillators wheelset_;
  std::unique_ptr<track::BlochSupports> supports_;
  std::array<FastRail, 2> rails_;
  ExactOscillators sleepers_;
  // Off-diagonal parts of eq. (26)'s [stiffness damping] (explicit), applied to [q; qd].
  BlockSparseMatrix coupling_off_;
  Eigen::VectorXd wheelset_coordinates_;
  // Per wheel: the contact's load on its rail axis, the contact inputs and each point's force on
  // the wheel at f_n.
  std::array<track::AxisVector, 2> rail_load_;
  std::array<ContactInputs, 2> contact_inputs_;
  PerPoint<Eigen::Vector3d> contact_force_old_{};
  // The wheelset's position ramp with the spin mode's entry zero.
  Eigen::ArrayXd wheelset_position_ramp_;
  // The wheel's step compliance at both primary points (through wheelset_position_ramp_).
  WheelCompliance wheel_compliance_;
  // Per rail: the rails' residual flexibility at the contact under its own load (g(0) of each
  // family on the diagonal of the axis's (w_y, w_z, psi_x); zero without it), which the implicit
  // contact carries beside the modes' step compliance.
  std::array<Eigen::Matrix<double, 5, 5>, 2> residual_at_contact_;
  // Per rail: the contact's compliance through the supports the residual ties it to
  // (RailResidual::support_loop), at this step; empty without the residual.
  std::array<track::RailResidual::SupportLoop, 2> support_loop_;
  // The change of one rail's support forces over the step, as loads (no contact load); the
  // change of a contact's load from its predicted value, and the station displacement it causes.
  track::RailLoads support_change_, contact_change_;
  Eigen::MatrixXd station_change_;
  // f_n, kept for the velocity ramp.
  Eigen::VectorXd wheelset_force_old_;
  // The sleepers in station harmonics (3 x N): coordinates, rates, explicit accelerations.
  Eigen::MatrixXd sleeper_, sleeper_rate_, sleeper_force_, sleeper_force_old_;
  // The station harmonics' motion (9 x N: the rails' rows folded by FastRail, the sleepers'), and
  // the support forces in harmonics now and at f_n.
  Eigen::MatrixXd station_u_, station_v_;
  Eigen::MatrixXd support_force_, support_force_old_;
};

static_assert(CoupledIntegrator<FastIntegrator>);

}  // namespace railvv::simulation
