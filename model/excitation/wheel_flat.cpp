#include "model/excitation/wheel_flat.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace railvv::excitation {

double RoundedWheelFlat::rounded_depth_m(double length_m, double wheel_radius_m) {
  return length_m * length_m / (16.0 * wheel_radius_m);
}

RoundedWheelFlat::RoundedWheelFlat(double length_m, double wheel_radius_m, double centre_angle_rad,
                                   std::optional<double> depth_m)
    : length_m_(length_m), radius_m_(wheel_radius_m) {
  if (!(wheel_radius_m > 0.0)) throw std::invalid_argument("wheel flat: wheel radius must be > 0 m");
  const double circumference = 2.0 * M_PI * wheel_radius_m;
  if (!(length_m > 0.0)) throw std::invalid_argument("wheel flat: flat length must be > 0 m");
  if (length_m > circumference / 10.0) {
    std::ostringstream s;
    s << "wheel flat: length " << length_m << " m exceeds a tenth of the wheel circumference ("
      << circumference / 10.0 << " m); the rounded-flat form and the Eulerian wheelset do not hold there";
    throw std::invalid_argument(s.str());
  }
  if (!std::isfinite(centre_angle_rad)) throw std::invalid_argument("wheel flat: angle must be finite");
  centre_m_ = centre_angle_rad * wheel_radius_m;
  depth_m_ = depth_m.value_or(rounded_depth_m(length_m, wheel_radius_m));
  const double sharp_m = 2.0 * rounded_depth_m(length_m, wheel_radius_m);
  if (!(depth_m_ > 0.0) || depth_m_ > sharp_m * (1.0 + 1e-12)) {
    std::ostringstream s;
    s << "wheel flat: depth " << depth_m_ << " m must be > 0 and at most the sharp flat's l^2/(8 R0) = " << sharp_m
      << " m for a " << length_m << " m flat on R0 " << wheel_radius_m << " m";
    throw std::invalid_argument(s.str());
  }
}

double RoundedWheelFlat::circumferential_offset_m(double s) const {
  const double circumference = 2.0 * M_PI * radius_m_;
  double c = std::fmod(s - centre_m_, circumference);
  if (c < -0.5 * circumference) c += circumference;
  if (c >= 0.5 * circumference) c -= circumference;
  return c;
}

double RoundedWheelFlat::radial_deviation_m(double s) const { return deviation_at_offset_m(circumferential_offset_m(s)); }

double RoundedWheelFlat::deviation_at_offset_m(double c) const {
  if (std::abs(c) > 0.5 * length_m_) return 0.0;
  return -0.5 * depth_m_ * (1.0 + std::cos(2.0 * M_PI * c / length_m_));
}

double RoundedWheelFlat::slope(double s) const {
  const double c = circumferential_offset_m(s);
  if (std::abs(c) > 0.5 * length_m_) return 0.0;
  return 0.5 * depth_m_ * (2.0 * M_PI / length_m_) * std::sin(2.0 * M_PI * c / length_m_);
}

double RoundedWheelFlat::first_impact_distance_m() const {
  const double circumference = 2.0 * M_PI * radius_m_;
  double s = std::fmod(centre_m_, circumference);
  if (s < 0.0) s += circumference;
  return s;
}

std::string RoundedWheelFlat::summary() const {
  std::ostringstream s;
  s << "rounded wheel flat: length " << length_m_ * 1e3 << " mm, depth " << depth_m_ * 1e3
    << " mm on R0 " << radius_m_ << " m, centre reaches the rail after " << first_impact_distance_m()
    << " m";
  return s.str();
}

}  // namespace railvv::excitation
