// The linearly implicit contact step of the fast integrator (FastIntegrator): the contact forces
// at the end of a step solved against the structure's point responses over that step, so that the
// contact's stiffness (Hertz) and its creep damping - large against the small modal point masses
// of the wheel and the rail at the contact - no longer set the step.
//
// Over a step each point's force ramps from F_n to F_{n+1} (the exact oscillators' first-order
// hold, on positions and velocities). With the state predicted under F_n held, the force there
// F*, and G_q, G_v the relative (wheel minus rail) displacements and velocities at the points per
// unit increment of the forces on the wheels (every mode's ramp coefficient through the points'
// shapes), one Newton step on F_{n+1} = F(x* + G_q D, v* + G_v D), D = F_{n+1} - F_n:
//
//   (I - J_x G_q - J_v G_v) D = F* - F_n + J_x k_q + J_v k_v,
//
// k_q, k_v the relative displacement and velocity the other forces' ramps add over the step,
// known before the contact's (the supports', solved first: left out, they would make the
// linearisation miss the rail's motion at the contact by a quarter at 4x the reference step and
// the contact ring at period two steps).
// J_x, J_v each point's force derivatives in its relative displacement and velocity
// (contact_jacobian, the force model's own derivatives, so Hertz, the ellipse's growth and
// the creep law's saturation are all in). Unknowns per point, not per wheel: two points on one
// rail head load the rail's torsion with opposite moments, a stiff, light motion that a wheel's
// total force cannot see. The wheel's compliance is taken at its primary point for all of its
// points (a wheel's points are a few mm apart on a stiff rim); the rail's is exact per point
// (its axis compliance through each point's offset).
//
//   ImplicitContactSystem sys;  ...fill per wheel...
//   ContactIncrements d = solve_contact_increments(sys);
//   d.force_change[w][i];   // F_{n+1} - F* of point i of wheel w
#pragma once

#include <Eigen/Dense>
#include <array>

#include "model/simulation/coupled_model.hpp"

namespace railvv::simulation {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix5d = Eigen::Matrix<double, 5, 5>;
constexpr int kPoints = contact::kMaxContactPoints;
template <class T>
using PerPoint = std::array<std::array<T, kPoints>, 2>;  // [wheel][point]

// Derivatives of each point's force on the wheel (trajectory frame) in its relative displacement
// (columns 0-2) and relative velocity (3-5).
struct ContactJacobian {
  std::array<Eigen::Matrix<double, 3, 6>, kPoints> point{};
};

ContactJacobian contact_jacobian(const CoupledModel& model, Side wheel, const WheelRail& at, const contact::WheelInput& in);

struct ImplicitContactSystem {
  std::array<ContactJacobian, 2> jacobian;             // by wheel index
  PerPoint<bool> in_contact{};
  PerPoint<Eigen::Vector3d> predicted_minus_old{};     // F* - F_n
  PerPoint<Eigen::Vector2d> rail_offset_m{};
  // The relative displacement and velocity that other forces' ramps add over the step (the
  // supports' through the rail), known before the contact's: in the linearisation, not unknowns.
  PerPoint<Eigen::Vector3d> known_displacement{}, known_velocity{};
  std::array<Matrix5d, 2> rail_position{}, rail_velocity{};  // each wheel's rail, axis compliance at x
  Matrix6d wheel_position = Matrix6d::Zero(), wheel_velocity = Matrix6d::Zero();  // primary points
};

struct ContactIncrements {
  PerPoint<Eigen::Vector3d> force_change{};  // F_{n+1} - F*
  PerPoint<Eigen::Vector3d> displacement{};  // G_q D + k_q: the relative displacement the ramps add
  PerPoint<Eigen::Vector3d> velocity{};      // G_v D + k_v
};

// Throws std::runtime_error when the system is singular (a non-physical linearisation).
ContactIncrements solve_contact_increments(const ImplicitContactSystem& system);

// The wheel's outputs (totals, points' normal forces and penetrations) moved from F* to F_{n+1}.
void apply_increments(Side wheel, const ContactIncrements& d, WheelRail& out);

}  // namespace railvv::simulation
