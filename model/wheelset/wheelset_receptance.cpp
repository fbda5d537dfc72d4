#include "model/wheelset/wheelset_receptance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "model/track/receptance_curve.hpp"

namespace railvv::wheelset {
namespace {

const char* to_string(ReceptanceAxis a) { return a == ReceptanceAxis::vertical ? "vertical" : "lateral"; }

std::vector<ReceptanceAxis> axes_of(ReceptanceAxis a) {
  if (a == ReceptanceAxis::both) return {ReceptanceAxis::vertical, ReceptanceAxis::lateral};
  return {a};
}

}  // namespace

Eigen::Vector3d axis_vector(ReceptanceAxis axis) {
  if (axis == ReceptanceAxis::both) throw std::invalid_argument("axis_vector: one axis, not both");
  return axis == ReceptanceAxis::vertical ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
}

TreadPoint tread_point(const WheelsetModel& wheelset, int side, double contact_y_m) {
  const auto [from, to] = wheelset.running_surface_m(side);
  const double y = side * (wheelset.options().rolling_circle_y_m + contact_y_m);
  if (!(y >= from && y <= to)) {
    std::ostringstream msg;
    msg << "receptance.contact_y_m = " << contact_y_m << " m puts the contact at y = " << y
        << " m, off the running surface of the " << (side > 0 ? "outer" : "inner") << " wheel of "
        << wheelset.section().source << " (y in [" << from << ", " << to << "] m, i.e. contact_y_m in ["
        << std::min(side * from, side * to) - wheelset.options().rolling_circle_y_m << ", "
        << std::max(side * from, side * to) - wheelset.options().rolling_circle_y_m << "] m)";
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
    responding = tread_point(wheelset, -o.side, o.contact_y_m);
    if (o.patch) responding.patch = o.patch(-o.side);
  }
  const std::vector<ReceptanceAxis> forces = axes_of(o.direction);
  const std::vector<ReceptanceAxis> responses =
      axes_of(o.cross_direction ? ReceptanceAxis::both : o.direction);
  const int n = wheelset.mode_count();
  Eigen::MatrixXd load(n, static_cast<Eigen::Index>(forces.size()));
  for (std::size_t k = 0; k < forces.size(); ++k)
    load.col(k) = tread_projection(wheelset, loaded, axis_vector(forces[k])).transpose();
  Eigen::MatrixXd probe(static_cast<Eigen::Index>(responses.size()), n);
  for (std::size_t i = 0; i < responses.size(); ++i) probe.row(i) = tread_projection(wheelset, responding, axis_vector(responses[i]));

  const ModalReceptance receptance(dynamics.stiffness, dynamics.damping);
  const std::string position = o.side > 0 ? "outer_tread" : "inner_tread";
  const std::string response = cross_wheel ? "cross_wheel" : "point";
  std::vector<WheelsetReceptanceRow> rows;
  const std::vector<double> freqs = track::log_frequencies(o.f_min_Hz, o.f_max_Hz, o.points);
  std::vector<Eigen::MatrixXcd> H;
  H.reserve(freqs.size());
  for (double f : freqs) H.push_back(receptance.at(f, probe, load));
  for (std::size_t k = 0; k < forces.size(); ++k)
    for (std::size_t i = 0; i < responses.size(); ++i) {
      if (!o.cross_direction && forces[k] != responses[i]) continue;
      for (std::size_t j = 0; j < freqs.size(); ++j)
        rows.push_back({freqs[j], position, to_string(forces[k]), response, to_string(responses[i]), H[j](i, k)});
    }
  return rows;
}

}  // namespace railvv::wheelset
