// The linear limit of the coupled wheel-rail contact (verification/simulation/linear-limit): the
// dynamic normal force that a small harmonic rail irregularity z e^{i omega t} (both rails in
// phase, tangent track, centred wheelset: the two contacts are mirror images) produces,
//
//   N~ = z cos(gamma) / (alpha_wheel + alpha_contact + alpha_rail),   vertical force N~ cos(gamma),
//
// with every receptance along the contact normal n = (0, sigma sin(gamma), -cos(gamma)) (into the
// rail), time dependence e^{+i omega t}, computed apart from the coupled time integration:
//   alpha_wheel    n_o . Phi_o (K - omega^2 I + i omega C)^-1 (Phi_o^T n_o + Phi_i^T n_i): the
//                  wheelset's modes in the moving frame (CoupledModel::stiffness and damping, i.e.
//                  eq. 26 at this speed with modal damping) plus the primary suspension's springs and
//                  dampers; point plus cross receptance, for unit normal forces on both wheels.
//   alpha_contact  1 / k_H, the Hertz spring N = C p^(3/2) linearised at the steady load N0:
//                  k_H = 3/2 C^(2/3) N0^(1/3).
//   alpha_rail     the track's CoupledReceptance at the contact (rail head offset of the contact
//                  point), for unit forces along the normals on both rails, point plus cross-rail;
//                  without residual flexibility when the track is built so (the time-domain track
//                  is modally truncated, so the fair comparison uses the same truncation).
// The irregularity z enters the penetration as -n.e_z z = z cos(gamma) (eq. 38).
//
//   LinearContactCoupling lc(model, steady_state.evaluation, t_mid);
//   ContactReceptances r = lc.at(400.0);
//   std::complex<double> vertical_per_m = r.vertical_force_per_m();
#pragma once

#include <array>
#include <complex>
#include <memory>
#include <string>

#include "model/simulation/coupled_model.hpp"
#include "model/track/coupled_receptance.hpp"

namespace railvv::verification {

struct ContactReceptances {
  double f_Hz = 0.0;
  double gamma_rad = 0.0;
  std::complex<double> wheel_m_per_N, contact_m_per_N, rail_m_per_N;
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
  double hertz_stiffness_N_per_m() const { return k_hertz_; }

 private:
  Eigen::MatrixXd K_, C_;           // wheelset with the primary suspension
  Eigen::VectorXd load_;            // Phi_o^T n_o + Phi_i^T n_i
  Eigen::RowVectorXd probe_;        // n_o^T Phi_o
  double gamma_ = 0.0, k_hertz_ = 0.0;
  std::array<Eigen::Vector3d, 2> normal_;
  std::array<Eigen::Vector2d, 2> offset_;
  std::shared_ptr<const track::CoupledReceptance> track_;
};

}  // namespace railvv::verification
