// The exact step of many independent damped oscillators  q'' + c q' + k q = f(t), the linear part
// of the fast integrator (FastIntegrator): the free-rail modes, the diagonal of the wheelset's
// eq. (26) and the sleepers (k = c = 0). Over a step h:
//
//   predict:  (q, v) <- e^{A h} (q, v) + Gamma_0 f_n           f held at f_n (zero-order hold)
//   correct:  (q, v) <- (q, v) + Gamma_1 (f_{n+1} - f_n)       f ramped to f_{n+1} (first-order hold)
//
// so that predict then correct is the exact step under f linear over the step. Gamma_1's rows,
// position_ramp() (h^2/6 for k = c = 0) and velocity_ramp() (h/2), are the oscillators' responses
// over the step to a force increment, what an implicit force (ImplicitContact) solves against.
//
// with A = [0 1; -k -c] and Gamma_0, Gamma_1 from one 4 x 4 matrix exponential per oscillator
// (Van Loan's augmented matrix). For k = c = 0 the velocity is the central-difference step of
// CentralDifference (v + h/2 (a_n + a_{n+1}), predictor v + h a_n) and the position Newmark's
// linear-acceleration step (q + h v + h^2/3 a_n + h^2/6 a_{n+1}).
//
//   ExactOscillators rails(omega2, two_xi_omega, h);
//   rails.predict(q, v, f_old);  ...evaluate f_new at (q, v)...;  rails.correct(q, v, f_old, f_new);
#pragma once

#include <Eigen/Dense>

namespace railvv::simulation {

class ExactOscillators {
 public:
  ExactOscillators(const Eigen::VectorXd& stiffness, const Eigen::VectorXd& damping, double time_step_s);

  int size() const { return static_cast<int>(qq_.size()); }
  void predict(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v, const Eigen::Ref<const Eigen::VectorXd>& f) const;
  void correct(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v, const Eigen::Ref<const Eigen::VectorXd>& f_old,
               const Eigen::Ref<const Eigen::VectorXd>& f_new) const;
  const Eigen::ArrayXd& position_ramp() const { return rq_; }
  const Eigen::ArrayXd& velocity_ramp() const { return rv_; }
  // Oscillator i's coefficients, for kernels that lay the step out their own way (FastRail).
  struct Coefficients {
    double qq, qv, vq, vv;  // e^{A h}
    double fq, fv;          // hold of f_n
    double rq, rv;          // ramp of f_{n+1} - f_n
  };
  Coefficients coefficients(Eigen::Index i) const { return {qq_(i), qv_(i), vq_(i), vv_(i), fq_(i), fv_(i), rq_(i), rv_(i)}; }

 private:
  // Rows of e^{A h} (qq, qv; vq, vv), the hold of f (fq, fv) and the ramp on q and v (rq, rv).
  Eigen::ArrayXd qq_, qv_, vq_, vv_, fq_, fv_, rq_, rv_;
};

}  // namespace railvv::simulation
