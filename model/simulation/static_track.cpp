#include "model/simulation/static_track.hpp"

#include <sstream>
#include <stdexcept>

namespace railvv::simulation {

StaticTrack::StaticTrack(const track::TrackDynamics& dynamics, StaticTrackOptions options)
    : dynamics_(dynamics), options_(options) {
  const track::Track& t = dynamics.track();
  sleepers_ = t.sleepers();
  for (track::Side side : track::kSides) modes_[geometry::index(side)] = t.rail(side).mode_count();
  diagonal_ = Eigen::VectorXd::Zero(modes_[0] + modes_[1] + 3 * sleepers_);
  const track::Matrix9d K = t.station().stiffness();
  int offset = 0;
  for (track::Side side : track::kSides) {
    const int k = geometry::index(side);
    const track::CyclicRail& rail = t.rail(side);
    track::ModeShapes phi(rail.mode_count());
    for (int r = 0; r < rail.mode_count(); ++r) diagonal_(offset + r) = rail.mode(r).omega_rad_s * rail.mode(r).omega_rad_s;
    const Eigen::Matrix3d K_rail = K.block<3, 3>(3 * k, 3 * k);
    for (int i = 0; i < sleepers_; ++i) {
      rail.shapes(t.sleeper_position_m(side, i), phi);
      for (int r = 0; r < rail.mode_count(); ++r) {
        const Eigen::Vector3d b(phi.value(track::RailAxis::wy, r), phi.value(track::RailAxis::wz, r),
                                phi.value(track::RailAxis::psix, r));
        diagonal_(offset + r) += b.dot(K_rail * b);
      }
    }
    offset += rail.mode_count();
  }
  for (int i = 0; i < sleepers_; ++i) {
    for (int a = 0; a < 3; ++a) diagonal_(offset + 3 * i + a) = K(6 + a, 6 + a);
  }
}

Eigen::VectorXd StaticTrack::flatten(const track::TrackState& s) const {
  Eigen::VectorXd x(diagonal_.size());
  x << s.q[0], s.q[1], Eigen::Map<const Eigen::VectorXd>(s.sleeper.data(), 3 * sleepers_);
  return x;
}

track::TrackState StaticTrack::unflatten(const Eigen::VectorXd& x) const {
  track::TrackState s = dynamics_.rest_state();
  s.q[0] = x.head(modes_[0]);
  s.q[1] = x.segment(modes_[0], modes_[1]);
  s.sleeper = Eigen::Map<const Eigen::MatrixXd>(x.data() + modes_[0] + modes_[1], 3, sleepers_);
  return s;
}

Eigen::VectorXd StaticTrack::flatten_forces(const track::TrackRates& r) const {
  const Eigen::Vector3d m = dynamics_.track().station().sleeper_inertia();
  Eigen::VectorXd f(diagonal_.size());
  f << r.qddot[0], r.qddot[1], Eigen::VectorXd::Zero(3 * sleepers_);
  for (int i = 0; i < sleepers_; ++i) {
    f.segment<3>(modes_[0] + modes_[1] + 3 * i) = m.cwiseProduct(r.sleeper_acceleration.col(i));
  }
  return f;
}

Eigen::VectorXd StaticTrack::apply(const Eigen::VectorXd& x) const {
  const std::array<Eigen::VectorXd, 2> none{Eigen::VectorXd::Zero(modes_[0]), Eigen::VectorXd::Zero(modes_[1])};
  return -flatten_forces(dynamics_.rates(unflatten(x), none));
}

track::TrackState StaticTrack::solve(const std::array<Eigen::VectorXd, 2>& rail_forces) const {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(diagonal_.size());
  b.head(modes_[0]) = rail_forces[0];
  b.segment(modes_[0], modes_[1]) = rail_forces[1];
  return unflatten(solve_linear(b, Eigen::VectorXd::Zero(b.size())));
}

track::TrackState StaticTrack::solve(const std::array<Eigen::VectorXd, 2>& rail_forces,
                                     const std::array<track::RailLoads, 2>& contacts) const {
  if (dynamics_.residual() == nullptr) return solve(rail_forces);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(diagonal_.size());
  b.head(modes_[0]) = rail_forces[0];
  b.segment(modes_[0], modes_[1]) = rail_forces[1];
  const std::array<Eigen::VectorXd, 2> none{Eigen::VectorXd::Zero(modes_[0]), Eigen::VectorXd::Zero(modes_[1])};
  track::TrackState rest = dynamics_.rest_state();
  for (int j = 0; j < 2; ++j) {
    rest.residual_loads[j].contact_x_m = contacts[j].contact_x_m;
    rest.residual_loads[j].contact = contacts[j].contact;
  }
  // The supports' own loop through the residual is inside K (TrackDynamics::rates solves it), so
  // K x is linear and the contacts' residual displaces the pads as an imposed offset: its forces are
  // the rates at x = 0 under the loads (the affine part).
  const Eigen::VectorXd offset = flatten_forces(dynamics_.rates(rest, none));
  track::TrackState s = unflatten(solve_linear(b + offset, Eigen::VectorXd::Zero(b.size())));
  s.residual_loads = rest.residual_loads;
  const track::TrackRates r = dynamics_.rates(s, none);
  for (int j = 0; j < 2; ++j) s.residual_loads[j].station = r.support_harmonics[j];
  return s;
}

Eigen::VectorXd StaticTrack::solve_linear(const Eigen::VectorXd& b, Eigen::VectorXd x) const {
  const double b_norm = b.norm();
  if (b_norm == 0.0) return Eigen::VectorXd::Zero(b.size());
  Eigen::VectorXd r = b - apply(x), z = r.cwiseQuotient(diagonal_), p = z;
  if (r.norm() <= options_.relative_tolerance * b_norm) return x;
  double rz = r.dot(z);
  for (int it = 1; it <= options_.max_iterations; ++it) {
    const Eigen::VectorXd Ap = apply(p);
    const double alpha = rz / p.dot(Ap);
    x += alpha * p;
    r -= alpha * Ap;
    if (r.norm() <= options_.relative_tolerance * b_norm) {
      last_iterations_ = it;
      return x;
    }
    z = r.cwiseQuotient(diagonal_);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  std::ostringstream s;
  s << "static track: conjugate gradients did not reach a relative residual of " << options_.relative_tolerance
    << " in " << options_.max_iterations << " iterations (" << r.norm() / b_norm << ")";
  throw std::runtime_error(s.str());
}

}  // namespace railvv::simulation
