#include "model/track/bloch_supports.hpp"

#include <cmath>
#include <stdexcept>

namespace railvv::track {

BlochSupports::BlochSupports(const Track& track)
    : N_(track.sleepers()),
      K_(track.station().stiffness()),
      C_(track.station().damping()),
      inverse_sleeper_inertia_(track.station().sleeper_inertia().cwiseInverse()),
      spectrum_(track.sleepers()),
      signal_(track.sleepers()) {
  fft_.SetFlag(Eigen::FFT<double>::Unscaled);
  constexpr Family row_family[3] = {Family::lateral, Family::vertical, Family::torsion};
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
      std::vector<int> p;
      std::vector<Complex> w;
      for (int r = 0; r < rail.mode_count(); ++r) {
        const RailMode& m = rail.mode(r);
        if (m.family != row_family[a]) continue;
        if (f.first < 0) f.first = r;
        if (r != f.first + f.count) throw std::logic_error("BlochSupports: the rail's mode families are not contiguous");
        ++f.count;
        p.push_back(m.n % N_);
        w.push_back(m.parity == Parity::cosine ? Complex(m.displacement_amplitude, 0.0) : Complex(0.0, -m.displacement_amplitude));
      }
      f.first = std::max(f.first, 0);
      f.p = Eigen::Map<Eigen::ArrayXi>(p.data(), static_cast<Eigen::Index>(p.size()));
      f.weight = Eigen::Map<Eigen::ArrayXcd>(w.data(), static_cast<Eigen::Index>(w.size()));
    }
  }
}

void BlochSupports::station_motion(const TrackState& s, Eigen::MatrixXd& U, Eigen::MatrixXd& V) {
  U.resize(9, N_);
  V.resize(9, N_);
  std::vector<Complex> Zq(N_), Zv(N_);
  for (int j = 0; j < 2; ++j) {
    for (int a = 0; a < 3; ++a) {
      const RowFold& f = folds_[j][a];
      std::fill(Zq.begin(), Zq.end(), Complex(0.0));
      std::fill(Zv.begin(), Zv.end(), Complex(0.0));
      for (int k = 0; k < f.count; ++k) {
        Zq[f.p(k)] += f.weight(k) * s.q[j](f.first + k);
        Zv[f.p(k)] += f.weight(k) * s.qdot[j](f.first + k);
      }
      // Hermitian parts (their transforms are real: Re of the one-sided sums), packed q + i v.
      for (int p = 0; p < N_; ++p) {
        const int m = (N_ - p) % N_;
        const Complex hq = 0.5 * (Zq[p] + std::conj(Zq[m])), hv = 0.5 * (Zv[p] + std::conj(Zv[m]));
        spectrum_[p] = hq + Complex(0.0, 1.0) * hv;
      }
      fft_.inv(signal_, spectrum_);
      for (int i = 0; i < N_; ++i) {
        U(3 * j + a, i) = signal_[i].real();
        V(3 * j + a, i) = signal_[i].imag();
      }
    }
  }
  U.bottomRows(3) = s.sleeper;
  V.bottomRows(3) = s.sleeper_rate;
}

void BlochSupports::add_support_forces(const TrackState& s, std::array<Eigen::VectorXd, 2>& Q,
                                       Eigen::MatrixXd& sleeper_acceleration) {
  station_motion(s, U_, V_);
  F_.noalias() = -(K_ * U_);
  F_.noalias() -= C_ * V_;
  // Rows 0..5 in pairs: one complex FFT carries two real rows.
  for (int row = 0; row < 6; row += 2) {
    for (int i = 0; i < N_; ++i) signal_[i] = Complex(F_(row, i), F_(row + 1, i));
    fft_.fwd(spectrum_, signal_);
    for (int half = 0; half < 2; ++half) {
      const int r = row + half, j = r / 3, a = r % 3;
      const RowFold& f = folds_[j][a];
      auto Qf = Q[j].segment(f.first, f.count);
      for (int k = 0; k < f.count; ++k) {
        const int p = f.p(k), m = (N_ - p) % N_;
        // The transform of row r alone, from the packed one.
        const Complex G = half == 0 ? 0.5 * (spectrum_[p] + std::conj(spectrum_[m]))
                                    : Complex(0.0, -0.5) * (spectrum_[p] - std::conj(spectrum_[m]));
        Qf(k) += (std::conj(f.weight(k)) * G).real();
      }
    }
  }
  sleeper_acceleration = inverse_sleeper_inertia_.asDiagonal() * F_.bottomRows(3);
}

}  // namespace railvv::track
