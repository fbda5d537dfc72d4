#include "model/track/bloch_supports.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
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

BlochSupports::BlochSupports(const Track& track, const Eigen::MatrixXd& static_compliance)
    : N_(track.sleepers()),
      W_(station_harmonics(track.sleepers())),
      D_((W_.transpose() * W_).diagonal()),
      K_(track.station().stiffness()),
      C_(track.station().damping()),
      inverse_sleeper_inertia_(track.station().sleeper_inertia().cwiseInverse()),
      G_(static_compliance) {
  constexpr Family row_family[3] = {Family::lateral, Family::vertical, Family::torsion};
  // Where each Bloch index p lands among the harmonics: p and N - p meet in one, the sine's with
  // opposite signs (sin(2 pi (N - p) i / N) = -sin(2 pi p i / N)); the sine vanishes at every
  // station for p = 0, N/2 (harmonic 0 with sign 0).
  const int half = N_ / 2;
  for (std::vector<int>* v : {&folding_.cos_column, &folding_.sin_column}) v->resize(N_);
  for (std::vector<double>* v : {&folding_.sin_sign, &folding_.cos_factor, &folding_.sin_factor}) v->resize(N_);
  for (int p = 0; p < N_; ++p) {
    const int folded = std::min(p, N_ - p);
    const bool vanishes = folded == 0 || 2 * folded == N_;
    folding_.cos_column[p] = folded;
    folding_.sin_column[p] = vanishes ? 0 : half + folded;
    folding_.sin_sign[p] = vanishes ? 0.0 : p == folded ? 1.0 : -1.0;
    folding_.cos_factor[p] = D_(folding_.cos_column[p]);
    folding_.sin_factor[p] = folding_.sin_sign[p] * D_(folding_.sin_column[p]);
  }
  for (Side side : kSides) {
    const CyclicRail& rail = track.rail(side);
    // The Bloch folding needs sleeper i at exactly i L / N.
    const double bay = track.bay_length_m(side);
    if (std::abs(rail.length_m() - N_ * bay) > 1e-9 * rail.length_m()) {
      throw std::logic_error("BlochSupports: the cyclic rail is not N sleeper bays long");
    }
    for (int a = 0; a < 3; ++a) {
      RowFold& f = folds_[geometry::index(side)][a];
      f.first = -1;
      std::vector<int> column;
      std::vector<double> weight;
      for (int r = 0; r < rail.mode_count(); ++r) {
        const RailMode& m = rail.mode(r);
        if (m.family != row_family[a]) continue;
        if (f.first < 0) f.first = r;
        if (r != f.first + f.count) throw std::logic_error("BlochSupports: the rail's mode families are not contiguous");
        ++f.count;
        const int p = m.n % N_;
        const bool cosine = m.parity == Parity::cosine;
        column.push_back(cosine ? folding_.cos_column[p] : folding_.sin_column[p]);
        weight.push_back((cosine ? 1.0 : folding_.sin_sign[p]) * m.displacement_amplitude);
      }
      f.first = std::max(f.first, 0);
      f.column = Eigen::Map<Eigen::ArrayXi>(column.data(), static_cast<Eigen::Index>(column.size()));
      f.weight = Eigen::Map<Eigen::ArrayXd>(weight.data(), static_cast<Eigen::Index>(weight.size()));
    }
  }
  if (G_.size() != 0) {
    if (G_.rows() != 9 || G_.cols() != N_) throw std::logic_error("BlochSupports: the static compliance is not 9 x N");
    static_solve_.resize(half + 1);
    for (int p = 0; p <= half; ++p) static_solve_[p] = (Matrix9d::Identity() + K_ * G_.col(p).asDiagonal()).inverse();
  }
}

Eigen::MatrixXd BlochSupports::to_harmonics(const Eigen::MatrixXd& station_rows) const {
  return (station_rows * W_) * D_.cwiseInverse().asDiagonal();
}

Eigen::MatrixXd BlochSupports::to_stations(const Eigen::MatrixXd& harmonic_rows) const {
  Eigen::MatrixXd station_rows;
  to_stations(harmonic_rows, station_rows);
  return station_rows;
}

void BlochSupports::to_stations(const Eigen::MatrixXd& harmonic_rows, Eigen::MatrixXd& station_rows) const {
  station_rows.noalias() = harmonic_rows * W_.transpose();
}

void BlochSupports::harmonic_forces(const Eigen::MatrixXd& U, const Eigen::MatrixXd& V, Eigen::MatrixXd& F) const {
  // The elements are the same at every station: they act on each harmonic (column) alone, a
  // fixed-size 9 x 9 product each (a product of the whole 9 x N blocks goes through Eigen's
  // dynamic kernels, several times slower at this size).
  F.resize(9, N_);
  for (int p = 0; p < N_; ++p) {
    const Eigen::Map<const Eigen::Matrix<double, 9, 1>> u(U.col(p).data()), v(V.col(p).data());
    Eigen::Map<Eigen::Matrix<double, 9, 1>>(F.col(p).data()).noalias() = -(K_ * u + C_ * v);
  }
  add_static_compliance(F);
}

void BlochSupports::add_static_compliance(Eigen::MatrixXd& F) const {
  if (static_solve_.empty()) return;
  const int half = N_ / 2;
  for (int c = 0; c < N_; ++c) {
    Eigen::Map<Eigen::Matrix<double, 9, 1>> f(F.col(c).data());
    const Eigen::Matrix<double, 9, 1> free = f;
    f.noalias() = static_solve_[c <= half ? c : c - half] * free;
  }
}

void BlochSupports::sleeper_accelerations(const Eigen::MatrixXd& F, Eigen::MatrixXd& sleeper_acceleration) const {
  sleeper_acceleration = inverse_sleeper_inertia_.asDiagonal() * F.bottomRows(3);
}

void BlochSupports::fold_row(const double* cosine, const double* sine, int row, Eigen::MatrixXd& U) const {
  // folding_'s transpose written out by harmonic: as a scatter through folding_ it took 1 us more
  // per fast step (12 calls).
  const int half = N_ / 2;
  for (int p = 0; p <= half; ++p) U(row, p) = cosine[p] + (p > 0 && N_ - p != p ? cosine[N_ - p] : 0.0);
  for (int p = 1; 2 * p < N_; ++p) U(row, half + p) = sine[p] - sine[N_ - p];
}

void BlochSupports::unfold_row(const Eigen::MatrixXd& F, int row, double* cosine, double* sine) const {
  // A gather through each p's harmonic and factor (folding_): branch-free, 2.5 times the speed of
  // working them out per p (12 calls per step on the fast path).
  if (F.rows() != 9 || F.cols() != N_) throw std::logic_error("BlochSupports::unfold_row: the harmonic forces are not 9 x N");
  const double* f = F.data() + row;
  for (int p = 0; p < N_; ++p) {
    cosine[p] = folding_.cos_factor[p] * f[9 * folding_.cos_column[p]];
    sine[p] = folding_.sin_factor[p] * f[9 * folding_.sin_column[p]];
  }
}

void BlochSupports::set_step_response(const std::array<Eigen::ArrayXd, 2>& rail_position,
                                      const std::array<Eigen::ArrayXd, 2>& rail_velocity, double sleeper_position,
                                      double sleeper_velocity) {
  // A harmonic force increment dF^_p moves mode r (folded onto p) by ramp_r w_r D_p dF^_p and the
  // station coordinate U^_p = sum w_r q_r by sum w_r^2 ramp_r D_p dF^_p: diagonal per harmonic.
  Eigen::MatrixXd gq = Eigen::MatrixXd::Zero(9, N_), gv = Eigen::MatrixXd::Zero(9, N_);
  for (int j = 0; j < 2; ++j) {
    for (int a = 0; a < 3; ++a) {
      const RowFold& f = folds_[j][a];
      for (int k = 0; k < f.count; ++k) {
        const double w2 = f.weight(k) * f.weight(k) * D_(f.column(k));
        gq(3 * j + a, f.column(k)) += w2 * rail_position[j](f.first + k);
        gv(3 * j + a, f.column(k)) += w2 * rail_velocity[j](f.first + k);
      }
    }
  }
  gq.bottomRows(3).colwise() = sleeper_position * inverse_sleeper_inertia_;
  gv.bottomRows(3).colwise() = sleeper_velocity * inverse_sleeper_inertia_;
  const Eigen::MatrixXd g = G_.size() != 0 ? G_ : Eigen::MatrixXd::Zero(9, N_);
  // The cos and the sin harmonic of one Bloch index p gather the same modes (each wavenumber's cos /
  // sin pair, one frequency: CyclicRail's header) with the same D, so they share the step's matrix:
  // one per p = 0..N/2, which halves what the kernel streams through the cache per step.
  const int half = N_ / 2;
  for (int p = 1; 2 * p < N_; ++p) {
    const double scale = gq.col(p).norm() + gv.col(p).norm();
    if ((gq.col(half + p) - gq.col(p)).norm() + (gv.col(half + p) - gv.col(p)).norm() > 1e-12 * scale) {
      throw std::logic_error("BlochSupports::set_step_response: the cos and sin harmonics of Bloch index " + std::to_string(p) +
                             " respond differently (a mode without its cos / sin partner)");
    }
  }
  implicit_.resize(static_cast<std::size_t>(kImplicitSize) * (half + 1));
  for (int p = 0; p <= half; ++p) {
    const Matrix9d A = Matrix9d::Identity() + K_ * (gq.col(p) + g.col(p)).asDiagonal() + C_ * gv.col(p).asDiagonal();
    const Matrix9d M = A.inverse();
    Eigen::Map<Eigen::Matrix<double, 9, 27>> T(implicit_.data() + static_cast<std::size_t>(kImplicitSize) * p);
    T << Matrix9d::Identity() - M - M * K_ * g.col(p).asDiagonal(), -M * K_, -M * C_;
  }
}

namespace {

// F(:, c) = T_p [F_n(:, c); U(:, c); V(:, c)] for the harmonics c = p (cos) and half + p (sin, 0 <
// p < N/2) of every Bloch index p = 0..N/2, one T_p for both (27 column updates of 9 rows each,
// each column loaded once for the two), compiled for the machine's widest vectors.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void implicit_kernel(
    int N, const double* __restrict T, const double* __restrict old, const double* __restrict U, const double* __restrict V,
    double* __restrict F) {
  const int half = N / 2;
  for (int p = 0; p <= half; ++p) {
    const double* __restrict t = T + 9 * 27 * p;
    const bool has_sin = p > 0 && 2 * p < N;
    const int c = p, s = has_sin ? half + p : p;  // without a sin harmonic, the cos twice
    double out_c[9] = {}, out_s[9] = {};
    for (int block = 0; block < 3; ++block) {
      const double* __restrict x = block == 0 ? old : block == 1 ? U : V;
      for (int k = 0; k < 9; ++k) {
        const double xc = x[9 * c + k], xs = x[9 * s + k];
        const double* __restrict column = t + 9 * (9 * block + k);
        for (int i = 0; i < 9; ++i) {
          out_c[i] += column[i] * xc;
          out_s[i] += column[i] * xs;
        }
      }
    }
    for (int i = 0; i < 9; ++i) F[9 * c + i] = out_c[i];
    if (has_sin) {
      for (int i = 0; i < 9; ++i) F[9 * s + i] = out_s[i];
    }
  }
}

}  // namespace

void BlochSupports::implicit_forces(const Eigen::MatrixXd& old, const Eigen::MatrixXd& U, const Eigen::MatrixXd& V,
                                    Eigen::MatrixXd& F) const {
  if (static_cast<int>(implicit_.size()) != kImplicitSize * (N_ / 2 + 1)) {
    throw std::logic_error("BlochSupports::implicit_forces before set_step_response");
  }
  F.resize(9, N_);
  implicit_kernel(N_, implicit_.data(), old.data(), U.data(), V.data(), F.data());
}

void BlochSupports::add_displacement_response(const Eigen::MatrixXd& dU, Eigen::MatrixXd& F) const {
  if (static_cast<int>(implicit_.size()) != kImplicitSize * (N_ / 2 + 1)) {
    throw std::logic_error("BlochSupports::add_displacement_response before set_step_response");
  }
  const int half = N_ / 2;
  for (int c = 0; c < N_; ++c) {
    const int p = c <= half ? c : c - half;
    // T_p's middle block, -M K.
    const Eigen::Map<const Eigen::Matrix<double, 9, 9>> MK(implicit_.data() + static_cast<std::size_t>(kImplicitSize) * p + 81);
    Eigen::Map<Eigen::Matrix<double, 9, 1>>(F.col(c).data()).noalias() += MK * Eigen::Map<const Eigen::Matrix<double, 9, 1>>(dU.col(c).data());
  }
}

}  // namespace railvv::track
