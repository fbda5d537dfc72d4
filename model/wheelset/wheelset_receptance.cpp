#include "model/wheelset/wheelset_receptance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "model/track/receptance_curve.hpp"

namespace railvv::wheelset {

TreadPoint tread_point(const WheelsetModel& wheelset, geometry::Side side, double contact_y_m) {
  const auto [from, to] = wheelset.running_surface_m(side);
  const double sign = geometry::side_sign(side);
  const double y = sign * (wheelset.options().rolling_circle_y_m + contact_y_m);
  if (!(y >= from && y <= to)) {
    std::ostringstream msg;
    msg << "receptance.contact_y_m = " << contact_y_m << " m puts the contact at y = " << y
        << " m, off the running surface of the " << geometry::name(side) << " wheel of "
        << wheelset.section().source << " (y in [" << from << ", " << to << "] m, i.e. contact_y_m in ["
        << std::min(sign * from, sign * to) - wheelset.options().rolling_circle_y_m << ", "
        << std::max(sign * from, sign * to) - wheelset.options().rolling_circle_y_m << "] m)";
    throw WheelsetError(msg.str());
  }
  return {y, wheelset.section().outer_radius_at(y)};
}

Eigen::RowVectorXd tread_projection(const WheelsetModel& wheelset, const TreadPoint& p, const Eigen::Vector3d& e) {
  return e.transpose() * contact_modes(wheelset.sampler(), wheelset.section(), p.y_m, std::numbers::pi,
                                      p.patch ? &*p.patch : nullptr).phi;
}

std::vector<WheelsetReceptanceRow> wheelset_receptance_curve(const WheelsetModel& wheelset, const ModalDynamics& dynamics,
                                                             const WheelsetReceptanceOptions& o) {
  const bool cross_wheel = o.response == WheelReceptanceResponse::cross_wheel;
  TreadPoint loaded = tread_point(wheelset, o.side, o.contact_y_m);
  if (o.patch) loaded.patch = o.patch(o.side);
  TreadPoint responding = loaded;
  if (cross_wheel) {
    responding = tread_point(wheelset, geometry::opposite(o.side), o.contact_y_m);
    if (o.patch) responding.patch = o.patch(geometry::opposite(o.side));
  }
  const std::vector<geometry::Direction> forces = geometry::directions_of(o.direction);
  const std::vector<geometry::Direction> responses =
      geometry::directions_of(o.cross_direction ? geometry::Direction::both : o.direction);
  const int n = wheelset.mode_count();
  Eigen::MatrixXd load(n, static_cast<Eigen::Index>(forces.size()));
  for (std::size_t k = 0; k < forces.size(); ++k)
    load.col(k) = tread_projection(wheelset, loaded, geometry::unit_vector(forces[k])).transpose();
  Eigen::MatrixXd probe(static_cast<Eigen::Index>(responses.size()), n);
  for (std::size_t i = 0; i < responses.size(); ++i) probe.row(i) = tread_projection(wheelset, responding, geometry::unit_vector(responses[i]));

  const ModalReceptance receptance(dynamics.stiffness, dynamics.damping);
  const std::string position = parsing::name_of(kTreadPositionNames, o.side);
  const std::string response = parsing::name_of(kWheelReceptanceResponseNames, o.response);
  std::vector<WheelsetReceptanceRow> rows;
  const std::vector<double> freqs = track::log_frequencies(o.f_min_Hz, o.f_max_Hz, o.points);
  std::vector<Eigen::MatrixXcd> H;
  H.reserve(freqs.size());
  for (double f : freqs) H.push_back(receptance.at(f, probe, load));
  for (std::size_t k = 0; k < forces.size(); ++k)
    for (std::size_t i = 0; i < responses.size(); ++i) {
      if (!o.cross_direction && forces[k] != responses[i]) continue;
      for (std::size_t j = 0; j < freqs.size(); ++j)
        rows.push_back({freqs[j], position, geometry::name(forces[k]), response, geometry::name(responses[i]), H[j](i, k)});
    }
  return rows;
}

}  // namespace railvv::wheelset
