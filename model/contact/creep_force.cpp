#include "model/contact/creep_force.hpp"

#include <cmath>
#include <stdexcept>

namespace railvv::contact {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

CreepForce kalker_linear(const EllipticContact& c, const Creepage& xi, double G) {
  const double ab = c.a_m * c.b_m;
  const double sab = std::sqrt(ab);
  return {-G * ab * c.kalker.c11 * xi.longitudinal,
          -G * ab * (c.kalker.c22 * xi.lateral + sab * c.kalker.c23 * xi.spin_per_m)};
}

CreepForce shen_hedrick_elkins(const EllipticContact& c, const Creepage& xi, double G,
                               double mu) {
  const CreepForce f = kalker_linear(c, xi, G);
  const double fr = std::hypot(f.longitudinal_N, f.lateral_N);
  const double limit = mu * c.normal_N;
  if (fr <= 0.0 || limit <= 0.0) return {0.0, 0.0};
  const double beta = fr / limit;
  const double saturated = beta <= 3.0 ? limit * (beta - beta * beta / 3.0 + beta * beta * beta / 27.0)
                                       : limit;
  const double scale = saturated / fr;
  return {f.longitudinal_N * scale, f.lateral_N * scale};
}

ShenHedrickElkinsTangent::ShenHedrickElkinsTangent(const EllipticContact& c, const Creepage& xi, double G, double mu)
    : c_(c), xi_(xi), G_(G), mu_(mu), limit_(mu * c.normal_N), ab_(c.a_m * c.b_m), sab_(std::sqrt(ab_)), f_(kalker_linear(c, xi, G)) {
  // F = f g(beta), beta = |f| / (mu N): g = 1 - beta/3 + beta^2/27 up to beta = 3, 1/beta beyond.
  fr_ = std::hypot(f_.longitudinal_N, f_.lateral_N);
  if (limit_ <= 0.0 || fr_ <= 0.0) return;  // g(0) = 1
  beta_ = fr_ / limit_;
  g_ = beta_ <= 3.0 ? 1.0 - beta_ / 3.0 + beta_ * beta_ / 27.0 : 1.0 / beta_;
  dg_ = beta_ <= 3.0 ? -1.0 / 3.0 + 2.0 * beta_ / 27.0 : -1.0 / (beta_ * beta_);
}

CreepForce ShenHedrickElkinsTangent::along(const EllipticContact& dc, const Creepage& dxi) const {
  if (limit_ <= 0.0) return {0.0, 0.0};
  // The linear forces' change: f_x ~ ab, f_y ~ ab xi_y and (ab)^1.5 phi.
  const double d_ab = dc.a_m * c_.b_m + c_.a_m * dc.b_m, d_ab15 = 1.5 * sab_ * d_ab;
  const CreepForce df{-G_ * c_.kalker.c11 * (d_ab * xi_.longitudinal + ab_ * dxi.longitudinal),
                      -G_ * (c_.kalker.c22 * (d_ab * xi_.lateral + ab_ * dxi.lateral) +
                             c_.kalker.c23 * (d_ab15 * xi_.spin_per_m + ab_ * sab_ * dxi.spin_per_m))};
  if (fr_ <= 0.0) return df;
  const double d_beta = (f_.longitudinal_N * df.longitudinal_N + f_.lateral_N * df.lateral_N) / (fr_ * limit_) -
                        beta_ * (mu_ * dc.normal_N) / limit_;
  return {df.longitudinal_N * g_ + f_.longitudinal_N * dg_ * d_beta, df.lateral_N * g_ + f_.lateral_N * dg_ * d_beta};
}

Fastsim::Fastsim(int nx, int ny) : nx_(nx), ny_(ny) {
  if (nx < 2 || ny < 2) throw std::invalid_argument("FASTSIM needs at least 2 x 2 cells");
}

CreepForce Fastsim::solve(const EllipticContact& c, const Creepage& xi, double G,
                          double mu) const {
  const double a = c.a_m, b = c.b_m;
  const double L1 = 8.0 * a / (3.0 * G * c.kalker.c11);
  const double L2 = 8.0 * a / (3.0 * G * c.kalker.c22);
  const double L3 = kPi * a * std::sqrt(a / b) / (4.0 * G * c.kalker.c23);
  const double p0 = 2.0 * c.normal_N / (kPi * a * b);
  const double dy = 2.0 * b / ny_;
  double fx = 0.0, fy = 0.0;
  for (int j = 0; j < ny_; ++j) {
    const double y = -b + (j + 0.5) * dy;
    const double ay = a * std::sqrt(std::max(0.0, 1.0 - (y / b) * (y / b)));
    const double dx = 2.0 * ay / nx_;
    // Tractions at the cell centres x_i = ay - (i - 1/2) dx, marching from the leading edge
    // (traction zero there); the midpoint sums are exact for the linear (stick) solution.
    double px = 0.0, py = 0.0, sx = 0.0, sy = 0.0;
    for (int i = 1; i <= nx_; ++i) {
      const double x = ay - (i - 0.5) * dx;
      const double h = i == 1 ? 0.5 * dx : dx;   // distance from the previous centre (or edge)
      const double xm = x + 0.5 * h;             // where the spin slip is taken over that step
      const double qx = px - (xi.longitudinal / L1 - xi.spin_per_m * y / L3) * h;
      const double qy = py - (xi.lateral / L2 + xi.spin_per_m * xm / L3) * h;
      const double bound = mu * p0 * std::max(0.0, 1.0 - (x / a) * (x / a) - (y / b) * (y / b));
      const double q = std::hypot(qx, qy);
      const double scale = q > bound ? bound / q : 1.0;
      px = qx * scale;
      py = qy * scale;
      sx += px * dx;
      sy += py * dx;
    }
    fx += sx * dy;
    fy += sy * dy;
  }
  return {fx, fy};
}

}  // namespace railvv::contact
