#include "model/track/bloch_supports.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace railvv::track {

namespace {

// The real station harmonics of N sleepers: columns 0..N/2 cos(2 pi p i / N), then sin for
// 0 < p < N/2 (N columns in all, an orthogonal basis of R^N).
Eigen::MatrixXd station_harmonics(int N) {
  Eigen::MatrixXd W(N, N);
  const int half = N / 2;
  for (int i = 0; i < N; ++i) {
    for (int p = 0; p <= half; ++p) W(i, p) = std::cos(2.0 * std::numbers::pi * p * i / N);
    for (int p = 1; 2 * p < N; ++p) W(i, half + p) = std::sin(2.0 * std::numbers::pi * p * i / N);
  }
  return W;
}

}  // namespace

BlochSupports::BlochSupports(const Track& track)
    : N_(track.sleepers()),
      W_(station_harmonics(track.sleepers())),
      K_(track.station().stiffness()),
      C_(track.station().damping()),
      inverse_sleeper_inertia_(track.station().sleeper_inertia().cwiseInverse()) {
  constexpr Family row_family[3] = {Family::lateral, Family::vertical, Family::torsion};
  const int half = N_ / 2;
  for (Side side : kSides) {
    const CyclicRail& rail = track.rail(side);
    // The Bloch folding needs sleeper i at exactly i L / N.
    const double bay = track.bay_length_m(side);
    if (std::abs(rail.length_m() - N_ * bay) > 1e-9 * rail.length_m()) {
      throw std::logic_error("BlochSupports: the cyclic rail is not N sleeper bays long");
    }
    for (int a = 0; a < 3; ++a) {
      RowFold& f = folds_[index_of(side)][a];
      f.first = -1;
      std::vector<int> column;
      std::vector<double> weight;
      for (int r = 0; r < rail.mode_count(); ++r) {
        const RailMode& m = rail.mode(r);
        if (m.family != row_family[a]) continue;
        if (f.first < 0) f.first = r;
        if (r != f.first + f.count) throw std::logic_error("BlochSupports: the rail's mode families are not contiguous");
        ++f.count;
        const int p = m.n % N_, folded = std::min(p, N_ - p);
        if (m.parity == Parity::cosine) {
          column.push_back(folded);
          weight.push_back(m.displacement_amplitude);
        } else {
          // sin(2 pi (N - p) i / N) = -sin(2 pi p i / N); sin vanishes at every station for p = 0, N/2.
          const bool vanishes = folded == 0 || 2 * folded == N_;
          column.push_back(vanishes ? 0 : half + folded);
          weight.push_back(vanishes ? 0.0 : (p == folded ? 1.0 : -1.0) * m.displacement_amplitude);
        }
      }
      f.first = std::max(f.first, 0);
      f.column = Eigen::Map<Eigen::ArrayXi>(column.data(), static_cast<Eigen::Index>(column.size()));
      f.weight = Eigen::Map<Eigen::ArrayXd>(weight.data(), static_cast<Eigen::Index>(weight.size()));
    }
  }
}

void BlochSupports::station_motion(const TrackState& s, Eigen::MatrixXd& U, Eigen::MatrixXd& V) {
  Z_.setZero(N_, 12);
  for (int j = 0; j < 2; ++j) {
    for (int a = 0; a < 3; ++a) {
      const RowFold& f = folds_[j][a];
      const int col = 2 * (3 * j + a);
      const double* q = s.q[j].data() + f.first;
      const double* v = s.qdot[j].data() + f.first;
      for (int k = 0; k < f.count; ++k) {
        Z_(f.column(k), col) += f.weight(k) * q[k];
        Z_(f.column(k), col + 1) += f.weight(k) * v[k];
      }
    }
  }
  S_.noalias() = W_ * Z_;  // N x 12: station values
  U.resize(9, N_);
  V.resize(9, N_);
  for (int r = 0; r < 6; ++r) {
    U.row(r) = S_.col(2 * r).transpose();
    V.row(r) = S_.col(2 * r + 1).transpose();
  }
  U.bottomRows(3) = s.sleeper;
  V.bottomRows(3) = s.sleeper_rate;
}

void BlochSupports::add_support_forces(const TrackState& s, std::array<Eigen::VectorXd, 2>& Q,
                                       Eigen::MatrixXd& sleeper_acceleration) {
  station_motion(s, U_, V_);
  F_.noalias() = -(K_ * U_);
  F_.noalias() -= C_ * V_;
  G_.noalias() = W_.transpose() * F_.topRows(6).transpose();  // N x 6: harmonics of the rail forces
  for (int j = 0; j < 2; ++j) {
    for (int a = 0; a < 3; ++a) {
      const RowFold& f = folds_[j][a];
      const double* g = G_.col(3 * j + a).data();
      double* out = Q[j].data() + f.first;
      for (int k = 0; k < f.count; ++k) out[k] += f.weight(k) * g[f.column(k)];
    }
  }
  sleeper_acceleration = inverse_sleeper_inertia_.asDiagonal() * F_.bottomRows(3);
}

}  // namespace railvv::track
