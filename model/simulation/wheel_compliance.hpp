// The wheel's step compliance at both wheels' primary contact points, for the fast integrator's
// implicit contact (ImplicitContactSystem::wheel_position, wheel_velocity): G = Phi^T diag(r) Phi,
// 6 x 6, for the wheelset modes' position and velocity ramps r (ExactOscillators), Phi (modes x 6)
// the two primary points' shapes, the outer wheel's three columns first.
//
// Why it is cached: a point's shapes are its wheel's surface table interpolated linearly between
// two rows (SurfaceModeTable::stencil), Phi_w = (1 - t_w) A_w + t_w B_w. G is therefore a
// quadratic form in the weights (1 - t_w, t_w), whose coefficients, the weighted products of the
// four rows R = [A_outer B_outer A_inner B_inner] (M = R^T diag(r) R, 12 x 12), depend on the rows
// alone. They are summed over the modes only when a wheel's point moves to another pair of rows
// (the table's rows are 0.5 mm apart), and each step forms G = S^T M S from the weights S: a few
// hundred flops against the direct sums' 21 weighted dot products over the modes per matrix.
// Exact up to rounding (tests/test_fast_path.cpp checks it against the direct sums).
//
//   WheelCompliance c({&model.surface_table(Side::outer), &model.surface_table(Side::inner)},
//                     position_ramp, velocity_ramp);
//   c.update({inputs_outer.primary_surface_y_m, inputs_inner.primary_surface_y_m});  // per step (ContactInputs)
//   c.position(), c.velocity();                                              // G_q, G_v
#pragma once

#include <Eigen/Dense>
#include <array>

#include "model/wheelset/mode_sampler.hpp"

namespace railvv::simulation {

class WheelCompliance {
 public:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  // The tables by geometry::index(Side), kept by pointer (they must outlive this); the ramps per
  // wheelset mode. Throws std::invalid_argument when the ramps and the tables differ in modes.
  WheelCompliance(std::array<const wheelset::SurfaceModeTable*, 2> tables, const Eigen::ArrayXd& position_ramp,
                  const Eigen::ArrayXd& velocity_ramp);

  // G_q and G_v at each wheel's primary point y (on its table), by geometry::index(Side).
  void update(const std::array<double, 2>& y_m);
  const Matrix6d& position() const { return G_[0]; }
  const Matrix6d& velocity() const { return G_[1]; }

 private:
  using Matrix12d = Eigen::Matrix<double, 12, 12>;
  std::array<const wheelset::SurfaceModeTable*, 2> tables_;
  Eigen::ArrayXd position_ramp_, velocity_ramp_;
  // Each wheel's lower row whose products M_ holds (-1: none yet), and the four rows' shapes
  // (modes x 12: per wheel its lower row's three components, then its upper row's).
  std::array<int, 2> rows_{-1, -1};
  Eigen::Matrix<double, Eigen::Dynamic, 12> R_;
  std::array<Matrix12d, 2> M_;  // R^T diag(r) R for the position and the velocity ramp
  std::array<Matrix6d, 2> G_;
};

}  // namespace railvv::simulation
