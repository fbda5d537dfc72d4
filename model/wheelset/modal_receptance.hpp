// The wheelset's modal dynamics as the coupled model integrates them, and the receptance that
// follows from them: one code path for the coupled simulation, `railvv receptance` and the
// verification cases.
//
//   ModalDynamics d = ModalDynamics::of(ws, FrameMotion::steady_curve(V, R, cant, R0));  // at speed
//   ModalDynamics rest = ModalDynamics::of(ws, FrameMotion{});                          // at rest
//   ModalReceptance h(d.stiffness, d.damping);      // may add springs first (primary suspension)
//   Eigen::MatrixXcd x = h.modal_response(f_Hz, load);   // n x Q modal amplitudes per unit force
//   Eigen::MatrixXcd H = h.at(f_Hz, probe, load);        // P x Q receptances, m/N
//
// Time dependence e^{i omega t}. With mass-normalised modes the modal mass is the identity, so
//     H(omega) = probe (K - omega^2 I + i omega C)^-1 load,
// probe (P x n) the rows e_i^T Phi(u_i) of the displacement directions at the response points,
// load (n x Q) the columns Phi(u_k)^T e_k of unit forces. The modal coordinates are Eulerian
// (eq. 26): Phi(u) q is the displacement of the material at the point u fixed in the trajectory
// frame, so at speed the receptance is the one at a point fixed in space (the contact), with the
// gyroscopic and convective terms of eq. (26) in C and K.
#pragma once

#include <Eigen/Core>

#include "model/wheelset/eulerian_matrices.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace railvv::wheelset {

// Eq. (26)'s left side with the modal damping, the spin mode's stiffness row and column zeroed: the
// spin is the rolling itself (its rate is Omega), so the centrifugal and curve terms must not pull
// on it.
struct ModalDynamics {
  Eigen::MatrixXd stiffness;  // Omega^2 (A - C) + 2 Omega S + R - B + D
  Eigen::MatrixXd damping;    // 2 Omega V + 2 P + diag(2 zeta omega_i)
  int spin_mode = -1;         // index of the rigid rotation about the axle
  double spin_rad_s = 0.0;

  static ModalDynamics of(const WheelsetModel& wheelset, const FrameMotion& motion);
};

// The rigid mode that rotates the wheelset about its axle (largest int rho Phi^T J u).
int spin_mode_of(const WheelsetModel& wheelset);

class ModalReceptance {
 public:
  ModalReceptance(Eigen::MatrixXd stiffness, Eigen::MatrixXd damping);

  // (K - omega^2 I + i omega C)^-1 load: the modal amplitudes per unit of each load column.
  Eigen::MatrixXcd modal_response(double f_Hz, const Eigen::MatrixXd& load) const;
  // probe * modal_response(f, load): m/N. probe.row(i) .* modal_response(...).col(k) is the
  // contribution of each mode to H(i, k).
  Eigen::MatrixXcd at(double f_Hz, const Eigen::MatrixXd& probe, const Eigen::MatrixXd& load) const;
  int modes() const { return static_cast<int>(stiffness_.rows()); }

 private:
  Eigen::MatrixXd stiffness_, damping_;
};

}  // namespace railvv::wheelset
