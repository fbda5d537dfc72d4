// The loads on one rail that its residual flexibility responds to (track::RailResidual): the
// supports' forces on the rail and the contact's load, the last step's, kept with the track's state
// (track::TrackState::residual_loads) so that both integrators and the static solve share them.
#pragma once

#include <Eigen/Dense>

namespace railvv::track {

struct RailLoads {
  // The supports' forces on the rail's (w_y, w_z, psi_x) at the stations, in station harmonics
  // (3 x N, BlochSupports' basis: the forces are these times W^T).
  Eigen::MatrixXd station;
  double contact_x_m = 0.0;
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();  // the contact's load on (w_y, w_z, psi_x)
};

}  // namespace railvv::track
