// The linear limit of the coupled wheel-rail contact (verification/simulation/linear-limit): the
// dynamic normal forces that a small harmonic rail irregularity z e^{i omega t} (both rails in
// phase, tangent track, centred wheelset: the two wheels are mirror images, loaded alike)
// produces at the P points of a wheel in contact (S1002 on UIC60 1:40 touches at two points near
// the centred position), the receptance coupling of wheelset, Hertz springs and track:
//
//   (A_wheel + A_contact + A_rail) N~ = z c,   c_i = cos(gamma_i),   vertical force sum_i N~_i c_i,
//
// which for one point is F = z cos^2(gamma) / (alpha_wheel + alpha_contact + alpha_rail). Every
// receptance is along the contact normals n_i = (0, sigma sin(gamma_i), -cos(gamma_i)) (into the
// rail), time dependence e^{+i omega t}, computed apart from the coupled time integration:
//   A_wheel(i,k)  n_i . Phi_i (K - omega^2 I + i omega C)^-1 (Phi_k^T n_k + the mirror point's on
//                 the other wheel): the wheelset's modes in the moving frame (CoupledModel::stiffness
//                 and damping: eq. 26 at this speed with modal damping, wheelset::ModalReceptance as
//                 `railvv receptance` uses it) plus the primary suspension's springs and dampers;
//                 point plus cross receptance, as both wheels carry N~_k.
//   A_contact     diag(1 / k_H,i), the Hertz springs N = C p^(3/2) linearised at the steady loads:
//                 k_H = 3/2 C^(2/3) N0^(1/3).
//   A_rail(i,k)   the track's CoupledReceptance along n_i at point i for unit forces along n_k at
//                 point k on both rails (point plus cross-rail); without residual flexibility when
//                 the track is built so (the time-domain track is modally truncated).
// The irregularity enters each penetration as -n_i.e_z z = z cos(gamma_i) (eq. 38).
//
//   LinearContactCoupling lc(model, steady_state.evaluation, t_mid);
//   ContactReceptances r = lc.at(400.0);
//   std::complex<double> vertical_per_m = r.vertical_force_per_m();
#pragma once

#include <array>
#include <vector>
#include <complex>
#include <memory>
#include <string>

#include "model/simulation/coupled_model.hpp"
#include "model/track/coupled_receptance.hpp"
#include "model/wheelset/modal_receptance.hpp"

namespace railvv::verification {

struct ContactReceptances {
  double f_Hz = 0.0;
  Eigen::VectorXd cos_gamma;                   // per point in contact
  Eigen::MatrixXcd wheel_m_per_N, contact_m_per_N, rail_m_per_N;  // P x P
  // Dynamic vertical contact force per unit of rail irregularity, N/m (complex, e^{i omega t}).
  std::complex<double> vertical_force_per_m() const;
  std::string summary() const;
};

class LinearContactCoupling {
 public:
  // `steady`: the model's evaluation at its steady state (the contacts' geometry and loads);
  // t_s: the time whose contact positions on the rails the track receptance uses.
  LinearContactCoupling(const simulation::CoupledModel& model, const simulation::Evaluation& steady, double t_s);
  ContactReceptances at(double f_Hz) const;
  int points() const { return static_cast<int>(k_hertz_.size()); }
  // Per point in contact (the outer wheel's table slots, in order).
  const Eigen::VectorXd& hertz_stiffness_N_per_m() const { return k_hertz_; }
  const Eigen::VectorXd& cos_gamma() const { return cos_gamma_; }

 private:
  // The wheelset with the primary suspension, in the model's modal dynamics (the receptance that
  // `railvv receptance` writes for structure = "wheelset", plus the suspension).
  std::shared_ptr<const wheelset::ModalReceptance> wheel_;
  Eigen::MatrixXd load_;     // n x P: Phi_k^T n_k on both wheels
  Eigen::MatrixXd probe_;    // P x n: n_i^T Phi_i on the outer wheel
  Eigen::VectorXd k_hertz_, cos_gamma_;
  std::vector<std::shared_ptr<const track::CoupledReceptance>> track_;  // per loaded point k
};

}  // namespace railvv::verification
