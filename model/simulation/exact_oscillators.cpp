#include "model/simulation/exact_oscillators.hpp"

#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace railvv::simulation {

ExactOscillators::ExactOscillators(const Eigen::VectorXd& k, const Eigen::VectorXd& c, double h) {
  if (k.size() != c.size()) throw std::invalid_argument("ExactOscillators: stiffness and damping differ in size");
  if (!(h > 0.0)) throw std::invalid_argument("ExactOscillators: the time step must be > 0");
  const Eigen::Index n = k.size();
  for (Eigen::ArrayXd* a : {&qq_, &qv_, &vq_, &vv_, &fq_, &fv_, &rq_, &rv_}) a->resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    // State (q, h v, h^2 f, h^2 df) in time s = t / h, so that the matrix is well scaled
    // (entries k h^2, c h, 1): dq/ds = h v, d(h v)/ds = -k h^2 q - c h (h v) + h^2 f, and f
    // ramps by df = f_{n+1} - f_n over the step.
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    M(0, 1) = 1.0;
    M(1, 0) = -k(i) * h * h;
    M(1, 1) = -c(i) * h;
    M(1, 2) = 1.0;
    M(2, 3) = 1.0;
    const Eigen::Matrix4d E = M.exp();
    qq_(i) = E(0, 0), qv_(i) = E(0, 1) * h, fq_(i) = E(0, 2) * h * h, rq_(i) = E(0, 3) * h * h;
    vq_(i) = E(1, 0) / h, vv_(i) = E(1, 1), fv_(i) = E(1, 2) * h, rv_(i) = E(1, 3) * h;
  }
}

void ExactOscillators::predict(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v,
                               const Eigen::Ref<const Eigen::VectorXd>& f) const {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double q0 = q(i), v0 = v(i);
    q(i) = qq_(i) * q0 + qv_(i) * v0 + fq_(i) * f(i);
    v(i) = vq_(i) * q0 + vv_(i) * v0 + fv_(i) * f(i);
  }
}

void ExactOscillators::correct(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v,
                               const Eigen::Ref<const Eigen::VectorXd>& f_old,
                               const Eigen::Ref<const Eigen::VectorXd>& f_new) const {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double df = f_new(i) - f_old(i);
    q(i) += rq_(i) * df;
    v(i) += rv_(i) * df;
  }
}

}  // namespace railvv::simulation
