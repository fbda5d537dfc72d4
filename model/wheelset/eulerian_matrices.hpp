// Every matrix and vector of eq. (26), the wheelset's equation of motion in Eulerian modal
// coordinates q (docs/modelling.md#terms-of-eq-26 gives the origin and the property of each term):
//
//   q'' + (2 Omega V + 2 P) q' + (Omega^2 (A - C) + 2 Omega S + R - B + D) q
//       = Omega^2 c - 2 Omega U - H + N - G + Q_c + Q_s
//
//   EulerianTensors t = eulerian_tensors(basis);           // once per modal basis (cached)
//   Eq26 e = assemble_eq26(t, FrameMotion::steady_curve(41.67, 1000.0, 0.1, 0.46));
//   Eigen::MatrixXd G = e.gyroscopic(), K = e.stiffness(); Eigen::VectorXd f = e.inertial_force();
//
// The tensors hold the frame-independent integrals int rho Phi^T E_ab Phi, int rho Phi^T E_ab L Phi,
// int rho Phi^T L^2 Phi, int rho Phi^T (r d/dr) Phi, int rho Phi^T E_ab u and int rho Phi^T e_b (E_ab the
// unit 3x3 matrices); assemble_eq26 contracts them with the frame motion, so a new motion costs a
// few dense matrix sums. G includes the weight: G = int rho Phi^T dv (T^T p0'' - g), g in the frame;
// do not add the weight again to Q_s.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "model/wheelset/eulerian_integrals.hpp"
#include "model/wheelset/modal_analysis.hpp"

namespace railvv::wheelset {

// Motion of the trajectory frame and spin, all in trajectory-frame components: X_T forward, Y_T along
// the axle towards the OUTSIDE of the curve (the project's convention, docs/deck-reference.md#track: the outer rail
// and outer wheel at +Y_T), Z_T = X_T x Y_T up, the frame rolled by the cant.
struct FrameMotion {
  double spin_rad_s = 0.0;                                           // Omega about Y_T
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  // omega (omega~ = T^T T')
  Eigen::Vector3d angular_acceleration_rad_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d origin_acceleration_m_s2 = Eigen::Vector3d::Zero();  // T^T p0''
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d::Zero();              // g (weight per unit mass)

  // Running at `speed` on a constant curve of `radius` (centre at -Y_T; infinity: tangent track) with
  // cant angle `cant_rad` (outer rail raised), rolling radius R0: Omega = V/R0, yaw rate V/R about the
  // vertical (negative about Z_T), centripetal acceleration V^2/R towards -Y_T, gravity 9.81 m/s^2.
  static FrameMotion steady_curve(double speed_m_s, double radius_m, double cant_rad, double rolling_radius_m);
  std::string summary() const;
};

struct EulerianTensors {
  std::array<Eigen::MatrixXd, 9> mass;        // int rho Phi^T E_ab Phi         (index 3a + b)
  std::array<Eigen::MatrixXd, 9> convective;  // int rho Phi^T E_ab L Phi
  Eigen::MatrixXd convective2;                // int rho Phi^T L^2 Phi = A - C
  Eigen::MatrixXd radial;                     // int rho Phi^T (sum_{i=1,3} u_i d/du_i) Phi = C
  std::array<Eigen::VectorXd, 9> position;    // int rho Phi^T E_ab u
  Eigen::MatrixXd translation;                // modes x 3: int rho Phi^T e_b
  Eigen::VectorXd omega2;                     // D: squared free-mode circular frequencies
};

EulerianTensors eulerian_tensors(const ModalBasis& basis);

// The mode set of a basis as harmonic fields (for ModalIntegrator).
FieldSet mode_fields(const ModalBasis& basis);

struct Eq26 {
  double spin_rad_s = 0.0;
  Eigen::MatrixXd V, P, A, C, S, R, B;  // eqs. (14)-(20)
  Eigen::VectorXd D;                    // diagonal of D~
  Eigen::VectorXd c, U, H, N, G;        // eqs. (21)-(25)

  Eigen::MatrixXd gyroscopic() const;   // 2 Omega V + 2 P          (skew)
  Eigen::MatrixXd stiffness() const;    // Omega^2 (A - C) + 2 Omega S + R - B + D
  Eigen::VectorXd inertial_force() const;  // Omega^2 c - 2 Omega U - H + N - G
};

Eq26 assemble_eq26(const EulerianTensors& t, const FrameMotion& motion);

}  // namespace railvv::wheelset
