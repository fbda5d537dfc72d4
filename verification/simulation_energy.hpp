// The mechanical energy of the coupled wheelset-track system at one state, by component: what an
// undamped, frictionless free vibration of the standing wheelset (V = 0, Omega = 0) conserves
// (verification/simulation/energy).
//
//   simulation::CentralDifference integ(model, h, start);
//   EnergyBudget e = energy_budget(model, integ.state(), integ.evaluation());
//   double E = e.total_J();
//
// Components, each from the model's own operators (so a term the coupling drops or doubles shows):
//   wheelset   1/2 qd.qd (mass-normalised modes) and 1/2 q.K q with K = CoupledModel::stiffness()
//   rails      1/2 |qdot_r|^2 + 1/2 omega_r^2 q_r^2 per free-rail mode (mass-normalised)
//   sleepers   1/2 m_d v_d^2 over (y, z, phi) of every sleeper
//   supports   1/2 k_e (b_e . u)^2 per SupportStation element per sleeper
//   suspension 1/2 k_x (u_x - offset)^2 + 1/2 k_y du_y^2 + 1/2 k_z du_z^2 per seat (du about the
//              seat reference, as CoupledModel::evaluate applies them)
//   Hertz      2/5 C p^(5/2) per contact point in contact (N = C p^(3/2), ContactForceModel)
//   loads      -F.q for the constant generalised forces: the weight and frame inertia of eq. (26)
//              (CoupledModel::inertial_force) and the prescribed seat forces
// Valid where the model is conservative: no damping, friction 0, Omega = 0 (no gyroscopic or
// centrifugal terms), no excitation. The Hertz term uses C of the table at the current lateral
// position, so it is a potential only while the lateral position moves little.
#pragma once

#include <optional>
#include <string>

#include "bench/case.hpp"
#include "model/simulation/coupled_model.hpp"

namespace railvv::verification {

// The scenario of that free vibration: tangent track, every damping of the model zeroed through
// its deck keys, then V = 0 and friction 0 (not admissible in a running deck: the creepages divide
// by V and a run needs friction > 0; with friction 0 the creep law returns no force whatever the
// creepage, and V = 0 gives Omega = 0: no gyroscopic, centrifugal or frame terms in eq. 26).
// The flexible wheelset or the rigid one; max_frequency_Hz empty: the track's default cut-off;
// The deck is read through `ctx` (its overrides apply).
simulation::Scenario undamped_standing_scenario(const harness::CaseContext& ctx, bool rigid, int sleepers,
                                                std::optional<double> max_frequency_Hz);

struct EnergyBudget {
  double wheelset_kinetic_J = 0.0;
  double wheelset_strain_J = 0.0;
  double rail_kinetic_J = 0.0;
  double rail_strain_J = 0.0;
  double sleeper_kinetic_J = 0.0;
  double support_J = 0.0;
  double suspension_J = 0.0;
  double hertz_J = 0.0;
  double load_J = 0.0;  // -F.q of the constant loads

  double total_J() const;
  // Sum of the components' magnitudes: the scale of the budget's rounding.
  double magnitude_J() const;
  EnergyBudget operator-(const EnergyBudget& other) const;
  std::string summary() const;
};

// `evaluation` must be the model's evaluation at `state` (it supplies the contact geometry and
// penetrations).
EnergyBudget energy_budget(const simulation::CoupledModel& model, const simulation::CoupledState& state,
                           const simulation::Evaluation& evaluation);

// The energy that the contact table's geometry adds to the budget between two successive
// evaluations, by the terms of eq. (38)-(39) that no force balances: a change of a point's
// undeformed distance delta at load N (-N d delta, the increment's -d delta term), a change of
// its Hertz constant at penetration p (2/5 p^(5/2) dC), and the Hertz energy of a point that
// enters or leaves the table's list while in contact. Trapezoidal in the step. With one contact
// point per wheel (delta = 0) and a constant C it is zero; summed over a run, E(t) minus it is
// what the rest of the coupling and the integrator must conserve. `slopes_balanced`: the model
// applies the table's slope force (contact::table_slope_force_N, [contact] penetration =
// "material_points"), whose work balances the delta and C terms: only the points that enter or
// leave the list in contact remain.
double table_geometry_energy_J(const simulation::Evaluation& before, const simulation::Evaluation& after,
                               bool slopes_balanced);

// The energy that eq. (38)'s increments add when a contact point moves over the deformed wheel or
// rail: n . (r(s_after) - r(s_before)) at the step's mean configuration, the part of the
// penetration's increment that is not a material displacement (the force does no work on it).
// Zero on undeformed bodies and for rigid translations; N times the deformation's gradient along
// the surface times the point's travel otherwise. Trapezoidal in the step.
class ContactPointMotion {
 public:
  explicit ContactPointMotion(const simulation::CoupledModel& model);
  double energy_J(const simulation::CoupledState& before, const simulation::Evaluation& eval_before,
                  const simulation::CoupledState& after, const simulation::Evaluation& eval_after) const;

 private:
  Eigen::Vector3d relative_m(geometry::Side wheel, const contact::ContactPoint& p, const Eigen::VectorXd& q,
                             const track::TrackState& track, double t_s) const;
  const simulation::CoupledModel& model_;
  std::array<wheelset::SurfaceModeTable, 2> surface_;
};

}  // namespace railvv::verification
