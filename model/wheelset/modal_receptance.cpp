#include "model/wheelset/modal_receptance.hpp"

#include <Eigen/LU>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace railvv::wheelset {

int spin_mode_of(const WheelsetModel& w) {
  const EulerianTensors& t = w.tensors();
  // int rho Phi^T J u = position[x z] - position[z x].
  const auto spin_projection = [&](int i) { return std::abs(t.position[2](i) - t.position[6](i)); };
  int spin = -1;
  for (int i = 0; i < w.mode_count(); ++i) {
    if (w.basis().modes[i].rigid && (spin < 0 || spin_projection(i) > spin_projection(spin))) spin = i;
  }
  if (spin < 0) throw std::logic_error("wheelset model without rigid modes: no spin mode");
  return spin;
}

ModalDynamics ModalDynamics::of(const WheelsetModel& wheelset, const FrameMotion& motion) {
  const Eq26 eq = wheelset.equations(motion);
  ModalDynamics d;
  d.spin_rad_s = eq.spin_rad_s;
  d.damping = eq.gyroscopic();
  d.damping.diagonal() += wheelset.modal_damping_coefficients();
  d.stiffness = eq.stiffness();
  d.spin_mode = spin_mode_of(wheelset);
  d.stiffness.row(d.spin_mode).setZero();
  d.stiffness.col(d.spin_mode).setZero();
  return d;
}

ModalReceptance::ModalReceptance(Eigen::MatrixXd stiffness, Eigen::MatrixXd damping)
    : stiffness_(std::move(stiffness)), damping_(std::move(damping)) {
  if (stiffness_.rows() != stiffness_.cols() || damping_.rows() != stiffness_.rows() || damping_.cols() != stiffness_.cols())
    throw std::invalid_argument("ModalReceptance: stiffness and damping must be square and of one size");
}

Eigen::MatrixXcd ModalReceptance::modal_response(double f_Hz, const Eigen::MatrixXd& load) const {
  using cd = std::complex<double>;
  if (!(f_Hz > 0.0)) throw std::invalid_argument("ModalReceptance: f must be > 0 (the free wheelset has rigid modes)");
  if (load.rows() != modes()) throw std::invalid_argument("ModalReceptance: load has the wrong number of modes");
  const double w = 2.0 * std::numbers::pi * f_Hz;
  Eigen::MatrixXcd D = stiffness_.cast<cd>() + cd(0.0, w) * damping_.cast<cd>();
  D.diagonal().array() -= w * w;
  return D.partialPivLu().solve(load.cast<cd>());
}

Eigen::MatrixXcd ModalReceptance::at(double f_Hz, const Eigen::MatrixXd& probe, const Eigen::MatrixXd& load) const {
  if (probe.cols() != modes()) throw std::invalid_argument("ModalReceptance: probe has the wrong number of modes");
  return probe.cast<std::complex<double>>() * modal_response(f_Hz, load);
}

}  // namespace railvv::wheelset
