// The coupled wheelset-track system of the paper (Sections 2-4): the flexible (or rigid) wheelset
// of eq. (26) in Eulerian modal coordinates, the cyclic track of eq. (32) with its sleepers, and
// the wheel-rail contact forces between them (eqs. 34-41), with the boundary forces of Section 2.2
// at the two axle-box seats.
//
//   CoupledModel model = CoupledModel::build(scenario, cache_dir);
//   CoupledState s = model.initial_state();        // at rest, wheels just touching
//   Evaluation e;
//   model.evaluate(s, e);                          // forces and accelerations at s; advances the
//                                                  // incremental penetrations (eq. 38) to s
//
// Conventions: model/geometry/frame.hpp (Y_T towards the outside of the curve, wheels `outer`
// at +Y_T and `inner` at -Y_T). The wheelset runs at V along the track centre line; each rail's
// contact point is x = (s0 + V t) (R +- s)/R, periodic in that rail's cyclic length.
//
// This is the reference (substructured) formulation: free-rail modes plus support forces, and
// eq. (26) with its full matrices. A step costs about two products with the rails' support-mode
// matrices, one with the wheelset's dense matrices, and the contact evaluation.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "model/contact/contact_forces.hpp"
#include "model/contact/contact_table.hpp"
#include "model/excitation/excitation.hpp"
#include "model/simulation/scenario.hpp"
#include "model/track/rail_motion.hpp"
#include "model/track/track.hpp"
#include "model/track/track_dynamics.hpp"
#include "model/vehicle/steady_curving.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace railvv::simulation {

using geometry::Side;

struct CoupledState {
  double t_s = 0.0;
  Eigen::VectorXd q, qd;  // wheelset modal coordinates and rates
  track::TrackState track;
  std::array<contact::PenetrationState, 2> penetration{};
  // Displacements of the outer and inner seats about which the primary suspension's lateral and
  // vertical spring-dampers act (the steady state's own, so that they add stiffness and damping
  // to the motion without changing the prescribed steady forces).
  std::array<Eigen::Vector3d, 2> seat_reference{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // false: the next evaluation starts eq. (38) from the total approach beyond the table's rigid
  // kinematics; true: it advances the penetrations by their increments (eq. 38).
  bool penetration_started = false;
  // [contact] penetration = "material_points" only, per wheel: the last evaluation's configuration,
  // from which eq. (38)'s previous relative displacement is taken at this step's contact points.
  struct PreviousConfiguration {
    Eigen::VectorXd q;                                        // configuration(q)
    track::AxisVector rail_axis = track::AxisVector::Zero();  // the wheel's rail at its x then
    double irregularity_m = 0.0;                              // wheel deviation + rail height then
  };
  std::array<PreviousConfiguration, 2> previous_configuration{};
};

// What one wheel-rail pair does at an evaluation, for outputs and checks.
struct WheelRail {
  double rail_position_m = 0.0;        // x along the rail
  double lateral_relative_m = 0.0;     // wheelset minus rail lateral displacement (table input)
  double yaw_rad = 0.0;                // angle of attack of the wheelset
  contact::WheelContactGeometry geometry;
  int primary = 0;                     // the point with the least undeformed distance
  contact::WheelForces forces;
  std::array<double, contact::kMaxContactPoints> penetration_m{};
  double wheel_vertical_m = 0.0;       // wheel displacement at the primary contact, +Z_T
  double rail_vertical_m = 0.0;        // rail displacement at the primary contact, +Z_T
};

// The contact's inputs at one evaluation, for integrators that step the contact implicitly
// (FastIntegrator): the force model's input, the wheel's mode shapes at the primary point
// (modes x 3; its spin-mode row acts through the rates only, see configuration()) and every
// point's rail offset of eq. (33).
struct ContactInputs {
  contact::WheelInput input;
  double primary_surface_y_m = 0.0;  // where phi is sampled: the primary point on the wheel's surface table
  Eigen::Matrix<double, Eigen::Dynamic, 3> phi;
  std::array<Eigen::Vector2d, contact::kMaxContactPoints> rail_offset_m{};
};

// The scratch of CoupledModel::evaluate and evaluate_contact, sized on the first evaluation and
// reused, so that a step allocates nothing (no allocation inside a time step). Its contents mean
// nothing between calls.
struct EvaluationWorkspace {
  Eigen::VectorXd configuration;                      // CoupledModel::configuration(q)
  Eigen::VectorXd generalised_force;                  // on the wheelset
  std::array<Eigen::VectorXd, 2> rail_force;          // on each rail's modes, [geometry::index(side)]
  std::array<track::AxisVector, 2> rail_load{};       // on each rail's axis at its contact (eq. 33's E^T F)
  std::array<track::ModeShapes, 2> rail_shapes{track::ModeShapes(0), track::ModeShapes(0)};  // at the contact's x
};

struct Evaluation {
  Eigen::VectorXd qdd;                 // wheelset accelerations
  track::TrackRates track;
  std::array<WheelRail, 2> wheels;     // by geometry::index(Side)
  std::array<Eigen::Vector3d, 2> seat_force_N;  // on the wheelset at the outer / inner seat
  std::array<Eigen::Vector3d, 2> seat_displacement_m;  // of the outer / inner seat
  EvaluationWorkspace workspace;
};

class CoupledModel {
 public:
  using Warn = std::function<void(const std::string&)>;
  static CoupledModel build(const Scenario& scenario, const std::filesystem::path& cache_dir,
                            const Warn& warn = {});
  // The same model under other boundary conditions (the parts are shared, nothing is rebuilt).
  CoupledModel with_boundary(const BoundaryConditions& boundary) const;

  const Scenario& scenario() const { return *scenario_; }
  const wheelset::WheelsetModel& wheelset() const { return *wheelset_; }
  const track::Track& track() const { return *track_; }
  const track::TrackDynamics& track_dynamics() const { return *dynamics_; }
  const contact::ContactTable& contact_table() const { return *table_; }
  const excitation::Excitation& excitation() const { return excitation_; }
  const BoundaryConditions& boundary() const { return boundary_; }
  // The vehicle's steady curving the boundary came from ([boundary] source = "vehicle"); null
  // otherwise, and after with_boundary().
  const vehicle::SteadyCurving* vehicle_curving() const { return curving_.get(); }
  const contact::ContactForceModel& contact_forces() const { return *forces_; }
  const contact::RunningConditions& running_conditions() const { return running_; }
  // The wheel's mode shapes on its running surface, where evaluate_contact samples them.
  const wheelset::SurfaceModeTable& surface_table(Side wheel) const { return *surface_[geometry::index(wheel)]; }
  int wheelset_modes() const { return static_cast<int>(stiffness_.rows()); }
  // The rigid spin mode (the rigid mode with the largest projection on the spin field J u). Its
  // coordinate is cyclic: a rigid spin maps the axisymmetric wheelset onto itself, so only its
  // rate is physical (the spin perturbation); see configuration().
  int spin_mode() const { return spin_mode_; }
  // The modal coordinates that set the wheelset's configuration: q with the spin mode's entry
  // removed. Linearising the finite spin rotation in Eulerian coordinates leaves two artefacts
  // that grow with the spin angle: a convective velocity Omega (L Phi_s) q_s at the contact
  // points and a negative stiffness Omega^2 (A - C)_ss = -Omega^2 on the spin (identity 1 of
  // docs/modelling.md#terms-of-eq-26 makes every other entry of its row and column of A - C
  // vanish; docs/modelling.md#the-spin-coordinate-is-cyclic). The
  // stiffness row and column of the spin mode are therefore zero, and every position-dependent
  // term reads configuration(q). The second form writes into `out` (resized only when its size
  // differs: a workspace's vector, no allocation in a step).
  Eigen::VectorXd configuration(const Eigen::VectorXd& q) const;
  void configuration(const Eigen::VectorXd& q, Eigen::VectorXd& out) const;

  // At rest: no deformation, the centred wheelset touching undeformed rails (q = 0 puts the axle
  // at the contact table's centred contact height). Runs start from solve_steady_state()
  // instead (steady_state.hpp).
  CoupledState initial_state() const;
  // Forces and accelerations at `state`; advances the penetrations of eq. (38) to this state
  // (or starts them, on the first call) and records the loads for the rails' residual flexibility. Throws std::runtime_error when the wheelset leaves the
  // contact table's lateral range.
  void evaluate(CoupledState& state, Evaluation& out) const;

  // The parts of evaluate() for integrators that sum the rail's modes their own way
  // (FastIntegrator): one wheel's contact from its rail's motion at rail_position_m(wheel, t)
  // (fills `out`, adds the generalised contact forces to Q_wheelset, advances that wheel's
  // penetrations, and returns the load on the rail axis at x, eq. 33's E^T F); and the seat forces
  // of Section 2.2 (into out.seat_force_N / seat_displacement_m, added to Q_wheelset).
  // evaluate() is these two, then the linear operators.
  // `inputs`, when given, receives what an implicit contact step linearises; `workspace` is
  // scratch (EvaluationWorkspace).
  track::AxisVector evaluate_contact(Side wheel, CoupledState& state, const track::RailMotion& rail, WheelRail& out,
                                     Eigen::VectorXd& Q_wheelset, EvaluationWorkspace& workspace,
                                     ContactInputs* inputs = nullptr) const;
  void add_seat_forces(const CoupledState& state, Evaluation& out, Eigen::VectorXd& Q_wheelset) const;
  // The loads on wheel's rail that its residual flexibility responds to (TrackState::residual_loads,
  // docs/modelling.md#the-rails-residual-flexibility). The contact's load at x is recorded before the
  // supports are solved, which see it at once; the contact point sees it, and the supports' forces
  // (station harmonics), at the next evaluation. evaluate() does both; an integrator that evaluates
  // the parts calls them in that order.
  void record_contact_load(Side wheel, double contact_x_m, const track::AxisVector& rail_load, CoupledState& state) const;
  void record_support_loads(Side wheel, const Eigen::Ref<const Eigen::MatrixXd>& support_harmonics, CoupledState& state) const;

  // Rail coordinate of the contact on `wheel`'s rail at time t.
  double rail_position_m(Side wheel, double t_s) const;
  double rail_speed_m_s(Side wheel) const;
  // Offset (Y_T, Z_T) from the rail axis of a contact at distance eta from the track centre line:
  // laterally by the contact's distance from the rail axis, vertically at the top of the head
  // (the head's drop below its top at the flange root, a few mm, is neglected).
  Eigen::Vector2d rail_offset_m(Side wheel, double eta_m) const;
  // Rigid-body lateral displacement (at the taping line) and yaw of the wheelset.
  double lateral_displacement_m(Side wheel, const Eigen::VectorXd& q) const;
  double yaw_rad(const Eigen::VectorXd& q) const;
  Eigen::Vector3d seat_displacement_m(Side wheel, const Eigen::VectorXd& q) const { return seat_phi_[geometry::index(wheel)] * q; }
  // The stability limit of the explicit integrator at this model: 2 / (highest circular
  // frequency of the rails with supports, the wheelset, and the linearised contact).
  double stable_time_step_s() const;

  // The wheelset's linear operators: q'' + damping q' + stiffness q = inertial_force + Q.
  const Eigen::MatrixXd& damping() const { return damping_; }
  const Eigen::MatrixXd& stiffness() const { return stiffness_; }
  const Eigen::VectorXd& inertial_force() const { return inertial_force_; }

  std::string summary() const;

 private:
  CoupledModel() = default;
  void evaluate_wheel(Side wheel, CoupledState& state, WheelRail& out, EvaluationWorkspace& workspace) const;

  std::shared_ptr<const Scenario> scenario_;
  std::shared_ptr<const wheelset::WheelsetModel> wheelset_;
  std::shared_ptr<const track::Track> track_;
  std::shared_ptr<const track::TrackDynamics> dynamics_;
  std::shared_ptr<const contact::ContactTable> table_;
  std::shared_ptr<const contact::ContactForceModel> forces_;
  std::array<std::shared_ptr<const wheelset::SurfaceModeTable>, 2> surface_;
  // The seats' and the taping points' mode shapes Phi (3 x modes), row-major: a step takes dot
  // products of single rows (yaw, lateral displacement) and 3-row products with q, qd.
  using PointShapes = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
  std::array<PointShapes, 2> seat_phi_, taping_phi_;
  excitation::Excitation excitation_;
  BoundaryConditions boundary_;
  std::shared_ptr<const vehicle::SteadyCurving> curving_;
  contact::RunningConditions running_;
  Eigen::MatrixXd damping_, stiffness_;
  Eigen::VectorXd inertial_force_;
  double spin_rad_s_ = 0.0;
  int spin_mode_ = 0;
  double seat_y_m_ = 1.0;
};

}  // namespace railvv::simulation
