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

namespace {

// The loops on raw, non-aliasing pointers (q, v, the forces and the coefficients are distinct
// arrays): through Eigen::Ref the compiler cannot prove it, and keeps them scalar.
void predict_loop(Eigen::Index n, double* __restrict q, double* __restrict v, const double* __restrict f, const double* __restrict qq,
                  const double* __restrict qv, const double* __restrict vq, const double* __restrict vv, const double* __restrict fq,
                  const double* __restrict fv) {
  for (Eigen::Index i = 0; i < n; ++i) {
    const double q0 = q[i], v0 = v[i];
    q[i] = qq[i] * q0 + qv[i] * v0 + fq[i] * f[i];
    v[i] = vq[i] * q0 + vv[i] * v0 + fv[i] * f[i];
  }
}

void correct_loop(Eigen::Index n, double* __restrict q, double* __restrict v, const double* __restrict f_old,
                  const double* __restrict f_new, const double* __restrict rq, const double* __restrict rv) {
  for (Eigen::Index i = 0; i < n; ++i) {
    const double df = f_new[i] - f_old[i];
    q[i] += rq[i] * df;
    v[i] += rv[i] * df;
  }
}

}  // namespace

void ExactOscillators::predict(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v,
                               const Eigen::Ref<const Eigen::VectorXd>& f) const {
  predict_loop(q.size(), q.data(), v.data(), f.data(), qq_.data(), qv_.data(), vq_.data(), vv_.data(), fq_.data(), fv_.data());
}

void ExactOscillators::correct(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v,
                               const Eigen::Ref<const Eigen::VectorXd>& f_old,
                               const Eigen::Ref<const Eigen::VectorXd>& f_new) const {
  correct_loop(q.size(), q.data(), v.data(), f_old.data(), f_new.data(), rq_.data(), rv_.data());
}

}  // namespace railvv::simulation
