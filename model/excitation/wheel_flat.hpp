// A rounded wheel flat (Baeza et al. 2006; Nielsen & Igeland 1995 form): length l, depth d
// (by default l²/(16 R0), the rounded flat worn from a sharp one of the same length; the paper
// gives no depth), radial deviation -(d/2)(1 + cos(2π c / l)) for |c| <= l/2, where c is the
// circumferential distance from the flat's centre. It is a geometric irregularity
// only (the paper's Section 5.3: the wheel's inertia is unchanged), periodic in wheel revolutions.
//
//   RoundedWheelFlat flat(0.05, 0.46, /*centre_angle_rad=*/M_PI);   // throws if l > 2πR0/10
//   RoundedWheelFlat deep(0.05, 0.46, M_PI, /*depth_m=*/0.46e-3);    // another depth
//   double dz = flat.radial_deviation_m(rolled_distance_m);           // <= 0: material removed
//
// `centre_angle_rad` is where the flat's centre sits on the wheel at t = 0, measured from the
// contact point against the direction of rotation, so the flat reaches the rail after the wheel
// has rolled R0·angle.
#pragma once

#include <optional>
#include <string>

namespace railvv::excitation {

class RoundedWheelFlat {
 public:
  // `depth_m` empty: l²/(16 R0). Throws std::invalid_argument for a non-positive depth or one
  // deeper than the sharp flat of the same length, l²/(8 R0) (a chord cannot cut deeper).
  RoundedWheelFlat(double length_m, double wheel_radius_m, double centre_angle_rad,
                   std::optional<double> depth_m = std::nullopt);
  // l²/(16 R0), the default depth.
  static double rounded_depth_m(double length_m, double wheel_radius_m);
  double length_m() const { return length_m_; }
  double depth_m() const { return depth_m_; }
  double radius_m() const { return radius_m_; }
  double radial_deviation_m(double rolled_distance_m) const;
  // The deviation at circumferential distance c from the flat's centre (0 for |c| > l/2).
  double deviation_at_offset_m(double offset_m) const;
  // d/ds of the deviation, for the rate of change of the penetration (1/m·m = dimensionless).
  double slope(double rolled_distance_m) const;
  // Rolled distance at which the flat's centre first meets the rail.
  double first_impact_distance_m() const;
  std::string summary() const;
  // Circumferential distance of the contact point from the flat's centre, in [-C/2, C/2).
  double circumferential_offset_m(double rolled_distance_m) const;

 private:
  double length_m_;
  double radius_m_;
  double centre_m_;  // circumferential position of the centre at t = 0
  double depth_m_;
};

}  // namespace railvv::excitation
