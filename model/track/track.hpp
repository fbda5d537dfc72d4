// The cyclic curved track of Section 3: two free cyclic Timoshenko rails (outer and inner, each with
// its own length N d (R +- s)/R) on N discrete support stations (pads, rigid sleeper, ballast).
// This is the model the coupled simulation and the receptance both use.
//
//   track::Track track = track::Track::build(options, curve);    // loads the rail section
//   const track::CyclicRail& outer = track.rail(track::Side::outer);
//   double x = track.rail_position_m(track::Side::outer, s_centre);  // centre-line s -> rail x
//   // contact point at offset (e_y, e_z) from the rail axis (eq. 33), material velocity (eq. 37):
//   track::RailPoint p = track.point(track::Side::outer, x, {e_y, e_z}, q, qdot, V_rail);
//   // generalised forces on the rail modes of a force F (and moment M) at that point:
//   Eigen::VectorXd Q = track.generalised_force(track::Side::outer, x, {e_y, e_z}, F, M);
//
// Sleeper i sits at x_i = i * bay_length_m(side) on each rail (i = 0..N-1), so both rails share the
// sleeper index; positions are rail arc lengths, periodic in rail(side).length_m(). The speed of the
// contact point along a rail is V * rail_length_factor (V on the centre line).
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>

#include "model/track/curve.hpp"
#include "model/track/cyclic_rail.hpp"
#include "model/track/support_station.hpp"
#include "model/track/track_options.hpp"

namespace railvv::track {

// E_j of eq. (33): displacement (x, y, z) of a point at offset (0, e_y, e_z) from the rail axis,
// for small rotations, from the axis vector (w_y, w_z, psi_x, psi_y, psi_z).
Eigen::Matrix<double, 3, 5> offset_matrix(const Eigen::Vector2d& offset_yz_m);

struct RailPoint {
  AxisVector axis;                      // (w_y, w_z, psi_x, psi_y, psi_z) at x
  AxisVector axis_slope;                // d/dx of the same
  Eigen::Vector3d displacement_m;       // x_r of eq. (33), components along X_T, Y_T, Z_T
  Eigen::Vector3d material_velocity_m_s;  // eq. (37): E (d/dt + V d/dx) axis
};

class Track {
 public:
  Track(const TrackOptions& options, const Curve& curve, const RailSection& section);
  static Track build(const TrackOptions& options, const Curve& curve);

  const TrackOptions& options() const { return options_; }
  const Curve& curve() const { return curve_; }
  const RailSection& section() const { return section_; }
  const CyclicRail& rail(Side side) const { return *rails_[geometry::index(side)]; }
  const SupportStation& station() const { return station_; }
  int sleepers() const { return options_.sleepers; }
  double bay_length_m(Side side) const;
  double sleeper_position_m(Side side, int i) const { return i * bay_length_m(side); }
  // Rail arc length of the point abreast of centre-line position s.
  double rail_position_m(Side side, double centre_line_m) const;
  double rail_length_factor(Side side) const;

  RailPoint point(Side side, double x, const Eigen::Vector2d& offset_yz_m, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& qdot, double rail_speed_m_s) const;
  // The same from the rail's mode shapes at x, already evaluated (CyclicRail::shapes): the
  // points of one wheel share x, so the inner loop evaluates the shapes once per rail.
  static RailPoint point(const ModeShapes& shapes_at_x, const Eigen::Vector2d& offset_yz_m, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& qdot, double rail_speed_m_s);
  // Generalised forces on the modes of rail `side` of a force F (X_T, Y_T, Z_T) applied at the
  // offset point, and a moment M (about X_T, Y_T, Z_T).
  Eigen::VectorXd generalised_force(Side side, double x, const Eigen::Vector2d& offset_yz_m,
                                    const Eigen::Vector3d& force_N,
                                    const Eigen::Vector3d& moment_Nm = Eigen::Vector3d::Zero()) const;

  std::string summary() const;

 private:
  TrackOptions options_;
  Curve curve_;
  RailSection section_;
  std::unique_ptr<CyclicRail> rails_[2];
  SupportStation station_;
};

}  // namespace railvv::track
