// The motion of a rail's axis at one point x: the axis vector (w_y, w_z, psi_x, psi_y, psi_z) of
// eq. (33), its x-derivative and its time rate. Everything the contact needs from the rail is in
// these fifteen numbers, however the modal sums behind them are evaluated (dense shapes in the
// reference path, track::RailPointSampler in the fast path).
//
//   track::RailMotion m = track::motion(shapes_at_x, q, qdot);
//   track::RailPoint p = track::point(m, {e_y, e_z}, rail_speed_m_s);   // eqs. (33), (37)
#pragma once

#include "model/track/track.hpp"

namespace railvv::track {

struct RailMotion {
  AxisVector axis = AxisVector::Zero();   // at x
  AxisVector slope = AxisVector::Zero();  // d/dx
  AxisVector rate = AxisVector::Zero();   // d/dt at fixed x
};

inline RailMotion motion(const ModeShapes& phi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  RailMotion m;
  m.axis = phi.value * q;
  m.slope = phi.slope * q;
  m.rate = phi.value * qdot;
  return m;
}

// The point at offset (e_y, e_z) from the axis: displacement (eq. 33) and material velocity
// (eq. 37, E (d/dt + V d/dx) axis), as Track::point gives from the shapes.
inline RailPoint point(const RailMotion& m, const Eigen::Vector2d& offset_yz_m, double rail_speed_m_s) {
  const auto E = offset_matrix(offset_yz_m);
  RailPoint p;
  p.axis = m.axis;
  p.axis_slope = m.slope;
  p.displacement_m = E * m.axis;
  p.material_velocity_m_s = E * (m.rate + rail_speed_m_s * m.slope);
  return p;
}

}  // namespace railvv::track
