#include "model/track/track.hpp"

#include <sstream>
#include <stdexcept>

namespace railvv::track {

Eigen::Matrix<double, 3, 5> offset_matrix(const Eigen::Vector2d& e) {
  // u = w + psi x r with r = (0, e_y, e_z).
  Eigen::Matrix<double, 3, 5> E = Eigen::Matrix<double, 3, 5>::Zero();
  E(0, RailAxis::psiy) = e(1);
  E(0, RailAxis::psiz) = -e(0);
  E(1, RailAxis::wy) = 1.0;
  E(1, RailAxis::psix) = -e(1);
  E(2, RailAxis::wz) = 1.0;
  E(2, RailAxis::psix) = e(0);
  return E;
}

namespace {
const TrackOptions& validated(const TrackOptions& o, const Curve& c) {
  o.validate();
  if (c.radius_m && !(*c.radius_m > o.rail_half_distance_m))
    throw std::invalid_argument("curve.radius_m must exceed track.rail_half_distance_m");
  return o;
}
}  // namespace

Track::Track(const TrackOptions& options, const Curve& curve, const RailSection& section)
    : options_(validated(options, curve)),
      curve_(curve),
      section_(section),
      station_(options, section) {
  for (Side side : kSides) {
    rails_[geometry::index(side)] = std::make_unique<CyclicRail>(
        section, options.sleepers * bay_length_m(side), options.max_frequency_Hz,
        options.rail_modal_damping);
  }
}

Track Track::build(const TrackOptions& options, const Curve& curve) {
  options.validate();
  return Track(options, curve, options.load_rail_section());
}

double Track::rail_length_factor(Side side) const {
  return curve_.rail_length_factor(side, options_.rail_half_distance_m);
}

double Track::bay_length_m(Side side) const {
  return options_.sleeper_spacing_m * rail_length_factor(side);
}

double Track::rail_position_m(Side side, double centre_line_m) const {
  return centre_line_m * rail_length_factor(side);
}

RailPoint Track::point(Side side, double x, const Eigen::Vector2d& offset, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qdot, double rail_speed) const {
  const CyclicRail& r = rail(side);
  ModeShapes phi(r.mode_count());
  r.shapes(x, phi);
  return point(phi, offset, q, qdot, rail_speed);
}

RailPoint Track::point(const ModeShapes& phi, const Eigen::Vector2d& offset, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qdot, double rail_speed) {
  const auto E = offset_matrix(offset);
  RailPoint p;
  p.axis = phi.value * q;
  p.axis_slope = phi.slope * q;
  p.displacement_m = E * p.axis;
  p.material_velocity_m_s = E * (phi.value * qdot + rail_speed * p.axis_slope);
  return p;
}

Eigen::VectorXd Track::generalised_force(Side side, double x, const Eigen::Vector2d& offset,
                                         const Eigen::Vector3d& force,
                                         const Eigen::Vector3d& moment) const {
  const CyclicRail& r = rail(side);
  ModeShapes phi(r.mode_count());
  r.shapes(x, phi);
  AxisVector load = offset_matrix(offset).transpose() * force;
  load(RailAxis::psix) += moment(0);
  load(RailAxis::psiy) += moment(1);
  load(RailAxis::psiz) += moment(2);
  return phi.value.transpose() * load;
}

std::string Track::summary() const {
  std::ostringstream o;
  o << options_.summary() << "\n";
  if (curve_.tangent())
    o << "tangent track";
  else
    o << "curve R = " << *curve_.radius_m << " m, cant " << curve_.cant_m << " m";
  o << "; bays outer " << bay_length_m(Side::outer) << " m, inner " << bay_length_m(Side::inner)
    << " m\n"
    << "outer " << rail(Side::outer).summary() << "\ninner " << rail(Side::inner).summary();
  return o.str();
}

}  // namespace railvv::track
