// The rolling drop of a wheel flat: how far the wheel centre falls when the flat's outline rolls
// over a rigid, straight rail, tabulated once per flat over the rolling position.
//
// The radial deviation z of a rounded flat (RoundedWheelFlat) is the outline's depth under the
// wheel centre. A rigid rail touches the outline at its lowest point instead, which lies under the
// centre only where the outline is level: on the flat's flanks the wheel rests on a point further
// along (D ~ |z| - R0 z'^2 / 2, z' = dz/dc: a tenth of a millimetre less on the default flat), and
// where the dip curves more than the wheel it bridges the hollow on two points (for the cosine form
// at its centre once d > l^2/(2 pi^2 R0), 0.275 mm for 50 mm on R0 = 0.46 m, below the default
// l^2/(16 R0) = 0.340 mm). The drop D is the envelope of the outline over the rail.
//
// Geometry. In the wheel's polar coordinates the outline is r(θ) = R0 + z(R0 θ), θ the material
// angle from the flat's centre, z <= 0. With the wheel rolled so that the material angle φ is under
// the centre (φ = c/R0, c the circumferential offset of the nominal contact point from the flat's
// centre), a material point θ lies at the angle θ - φ from the downward vertical, r(θ) cos(θ - φ)
// below the centre. The rail touches the outline where it reaches lowest, so the centre stands
//   h(φ) = max over θ of r(θ) cos(θ - φ)
// above the rail, and the drop is D(φ) = R0 - h(φ). θ = φ alone gives h >= R0 + z(R0 φ), hence
// D <= |z|; off the flat every point has r <= R0 and the one under the centre has R0, hence D = 0.
// For φ on the flat the maximum lies on the flat, edges included: points of the round part
// (r = R0) are lower the further they are from φ, and the nearest is the edge.
//
//   RoundedWheelFlat flat(0.05, 0.46, M_PI);
//   RollingDrop drop(flat);                        // about 2 million outline evaluations, ~30 ms
//   double w = drop.deviation_m(rolled_distance_m); // -D <= 0, in place of flat.radial_deviation_m
//
// What it leaves out: the contact point moves with the lowest point, up to l/2 along the rail
// from the nominal one, and over the hollow's centre it jumps from one shoulder to the other (the
// drop has a kink there); the contact model keeps the nominal point and takes -D as the wheel's
// radial deviation there. Random wheel roughness is added to -D, not enveloped with the flat.
#pragma once

#include <vector>

#include "model/excitation/wheel_flat.hpp"

namespace railvv::excitation {

class RollingDrop {
 public:
  // Tabulates D over the flat at kNodes equally spaced offsets, the flat's centre among them.
  explicit RollingDrop(const RoundedWheelFlat& flat);
  // -D at the nominal contact point after rolling s metres (<= 0; exactly 0 off the flat), linear
  // between the table's nodes (25 um apart on a 50 mm flat: at most D''Δc^2/8 ~ 2e-10 m off, D'' ~ 1/R0).
  double deviation_m(double rolled_distance_m) const;
  // d/ds of deviation_m: the table cell's secant slope.
  double slope(double rolled_distance_m) const;
  // D under the flat's centre, the deepest drop of the symmetric flat.
  double depth_m() const { return drop_m_[kNodes / 2]; }
  const RoundedWheelFlat& flat() const { return flat_; }

  static constexpr int kNodes = 2001;  // odd: the centre, where D has its kink, is a node

 private:
  double cell_position(double offset_m, int& cell) const;  // fraction within `cell`
  RoundedWheelFlat flat_;
  double node_spacing_m_;
  std::vector<double> drop_m_;  // D at c_k = -l/2 + k Δc
};

}  // namespace railvv::excitation
