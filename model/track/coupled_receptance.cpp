#include "model/track/coupled_receptance.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace railvv::track {

namespace {
// The rows (w_y, w_z, psi_x) of the axis vector: the family index equals the row.
Eigen::Vector3d support_rows(const AxisVector& v) {
  return {v(RailAxis::wy), v(RailAxis::wz), v(RailAxis::psix)};
}
}  // namespace

AxisLoad AxisLoad::force(Side side, double x_m, const Eigen::Vector2d& offset,
                         const Eigen::Vector3d& direction) {
  Eigen::Vector3d f = direction;
  f(0) = 0.0;  // longitudinal forces load psi_y / psi_z, which the supports do not see
  return {side, x_m, support_rows(offset_matrix(offset).transpose() * f)};
}

AxisProbe AxisProbe::displacement(Side side, double x_m, const Eigen::Vector2d& offset,
                                  const Eigen::Vector3d& direction) {
  Eigen::Vector3d d = direction;
  d(0) = 0.0;
  return {side, x_m, support_rows(offset_matrix(offset).transpose() * d)};
}

CoupledReceptance::CoupledReceptance(const Track& track, std::vector<AxisLoad> loads,
                                     std::vector<AxisProbe> probes)
    : track_(track), loads_(std::move(loads)), probes_(std::move(probes)) {
  for (Side side : kSides) {
    const CyclicRail& rail = track.rail(side);
    for (Family f : kFamilies) {
      FamilyModes& fm = family_modes_[3 * geometry::index(side) + index_of(f)];
      const int n_max = rail.max_wavenumber_index(f);
      fm.by_n.assign(n_max + 1, {});
      fm.k.resize(n_max + 1);
      for (int n = 0; n <= n_max; ++n) fm.k[n] = 2.0 * std::numbers::pi * n / rail.length_m();
      for (const RailMode& m : rail.modes()) {
        if (m.family != f || m.parity != Parity::cosine) continue;
        if (m.rigid()) {
          fm.rigid_amplitude = m.displacement_amplitude;
          continue;
        }
        const double a = m.displacement_amplitude;
        if (a == 0.0) continue;
        fm.by_n[m.n].push_back({m.omega_rad_s * m.omega_rad_s,
                                2.0 * rail.modal_damping() * m.omega_rad_s, a * a});
      }
    }
  }
  for (const auto& l : loads_) {
    std::vector<std::vector<cd>> ph;
    for (int f = 0; f < 3; ++f) ph.push_back(phases(geometry::index(l.side), f, l.x_m));
    load_phase_.push_back(std::move(ph));
  }
  for (const auto& p : probes_) {
    std::vector<std::vector<cd>> ph;
    std::vector<std::vector<double>> dc;
    for (int f = 0; f < 3; ++f) ph.push_back(phases(geometry::index(p.side), f, p.x_m));
    for (const auto& l : loads_) {
      for (int f = 0; f < 3; ++f) {
        const FamilyModes& fm = modes(geometry::index(p.side), f);
        std::vector<double> c(fm.k.size(), 0.0);
        if (l.side == p.side)
          for (std::size_t n = 0; n < c.size(); ++n) c[n] = std::cos(fm.k[n] * (p.x_m - l.x_m));
        dc.push_back(std::move(c));
      }
    }
    probe_phase_.push_back(std::move(ph));
    direct_cos_.push_back(std::move(dc));
  }
  add_residual_flexibility(1, residual_[0]);
  add_residual_flexibility(2, residual_[1]);
}

void CoupledReceptance::add_residual_flexibility(int order, Residual& r) {
  const int N = track_.sleepers();
  r.Ht = Eigen::MatrixXd::Zero(6, N);
  r.Ft = Eigen::MatrixXcd::Zero(6, N);
  r.probe.assign(probes_.size(), Eigen::MatrixXcd::Zero(6, N));
  r.direct.assign(probes_.size(), Eigen::Matrix<double, 6, 1>::Zero());
  if (!track_.options().residual_flexibility) return;
  if (order == 1) {
    add_static_residual(r);
    return;
  }
  const double half_N = 0.5 * N;
  for (Side side : kSides) {
    const CyclicRail& rail = track_.rail(side);
    const int j = geometry::index(side);
    for (Family f : kFamilies) {
      const int jf = 3 * j + index_of(f);
      const std::vector<double> res = rail.residual_coefficients(f, order);
      const double dk = 2.0 * std::numbers::pi / rail.length_m();
      for (std::size_t n = 1; n < res.size(); ++n) {
        if (res[n] == 0.0) continue;
        const int p_plus = static_cast<int>(n % N), p_minus = static_cast<int>((N - n % N) % N);
        r.Ht(jf, p_plus) += half_N * res[n];
        r.Ht(jf, p_minus) += half_N * res[n];
        const double k = dk * n;
        for (const auto& l : loads_) {
          const double c = l.components(index_of(f));
          if (l.side != side || c == 0.0) continue;
          const cd e = std::polar(1.0, k * l.x_m);
          r.Ft(jf, p_plus) += half_N * res[n] * c * std::conj(e);
          r.Ft(jf, p_minus) += half_N * res[n] * c * e;
        }
        for (std::size_t pr = 0; pr < probes_.size(); ++pr) {
          if (probes_[pr].side != side) continue;
          const cd e = std::polar(1.0, k * probes_[pr].x_m);
          r.probe[pr](jf, p_plus) += 0.5 * res[n] * e;
          r.probe[pr](jf, p_minus) += 0.5 * res[n] * std::conj(e);
          for (const auto& l : loads_)
            if (l.side == side)
              r.direct[pr](jf) +=
                  res[n] * std::cos(k * (probes_[pr].x_m - l.x_m)) * l.components(index_of(f));
        }
      }
    }
  }
}

void CoupledReceptance::add_static_residual(Residual& r) {
  // The alias sums of the dropped modes' A^2 / omega^2 are the station DFTs of their kernel g
  // (CyclicRail::residual_compliance, exact in closed form), which the time domain uses too
  // (docs/modelling.md#the-rails-residual-flexibility): the sum over n = +-p (mod N) of
  // (N / 2) res[n] e^{-i k_n x} is the sum over stations m of g(m d - x) e^{-i 2 pi p m / N}.
  const int N = track_.sleepers();
  Eigen::FFT<double> fft;
  Eigen::VectorXd samples(N);
  Eigen::VectorXcd spectrum(N);
  for (Side side : kSides) {
    const CyclicRail& rail = track_.rail(side);
    const int j = geometry::index(side);
    const double d = track_.bay_length_m(side);
    for (Family f : kFamilies) {
      const int jf = 3 * j + index_of(f);
      auto dft_of = [&](double x_m) -> const Eigen::VectorXcd& {  // sum over m of g(m d - x) e^{-i 2 pi p m / N}
        for (int m = 0; m < N; ++m) samples(m) = rail.residual_compliance(f, m * d - x_m);
        fft.fwd(spectrum, samples);
        return spectrum;
      };
      r.Ht.row(jf) = dft_of(0.0).real().transpose();
      for (const auto& l : loads_) {
        const double c = l.components(index_of(f));
        if (l.side == side && c != 0.0) r.Ft.row(jf) += c * dft_of(l.x_m).transpose();
      }
      for (std::size_t pr = 0; pr < probes_.size(); ++pr) {
        if (probes_[pr].side != side) continue;
        r.probe[pr].row(jf) = dft_of(probes_[pr].x_m).conjugate().transpose() / N;  // g even: g(x - m d)
        for (const auto& l : loads_)
          if (l.side == side) r.direct[pr](jf) += rail.residual_compliance(f, probes_[pr].x_m - l.x_m) * l.components(index_of(f));
      }
    }
  }
}

std::vector<CoupledReceptance::cd> CoupledReceptance::phases(int rail, int family, double x) const {
  const FamilyModes& fm = modes(rail, family);
  std::vector<cd> e(fm.k.size());
  for (std::size_t n = 0; n < e.size(); ++n) e[n] = std::polar(1.0, fm.k[n] * x);
  return e;
}

std::vector<std::complex<double>> CoupledReceptance::solve(double f_Hz,
                                                           const SupportStation& station) const {
  const int N = track_.sleepers();
  const double w = 2.0 * std::numbers::pi * f_Hz;
  const Matrix6c Z = station.condensed_dynamic_stiffness(w);

  // Flexible modal coefficients a_n = sum over branches A^2 / (w_r^2 - w^2 + 2 i xi w_r w).
  std::vector<cd> a[6];
  for (int jf = 0; jf < 6; ++jf) {
    const FamilyModes& fm = family_modes_[jf];
    a[jf].assign(fm.by_n.size(), cd(0.0));
    for (std::size_t n = 0; n < fm.by_n.size(); ++n)
      for (const Branch& b : fm.by_n[n])
        a[jf][n] += b.amplitude2 / cd(b.omega2 - w * w, b.two_xi_omega * w);
  }
  // Bloch sums over the sleeper index: H~(p) and the transformed free-rail response F~(p).
  const double half_N = 0.5 * N;
  Eigen::MatrixXcd Ht = Eigen::MatrixXcd::Zero(6, N), Ft = Eigen::MatrixXcd::Zero(6, N);
  Eigen::Matrix<cd, 6, 1> total_load = Eigen::Matrix<cd, 6, 1>::Zero();
  for (int jf = 0; jf < 6; ++jf) {
    for (std::size_t n = 0; n < a[jf].size(); ++n) {
      const int p_plus = static_cast<int>(n % N), p_minus = static_cast<int>((N - n % N) % N);
      Ht(jf, p_plus) += half_N * a[jf][n];
      Ht(jf, p_minus) += half_N * a[jf][n];
    }
  }
  for (std::size_t l = 0; l < loads_.size(); ++l) {
    const int j = geometry::index(loads_[l].side);
    for (int f = 0; f < 3; ++f) {
      const double c = loads_[l].components(f);
      if (c == 0.0) continue;
      const int jf = 3 * j + f;
      total_load(jf) += c;
      const auto& e = load_phase_[l][f];
      for (std::size_t n = 0; n < a[jf].size(); ++n) {
        const int p_plus = static_cast<int>(n % N), p_minus = static_cast<int>((N - n % N) % N);
        Ft(jf, p_plus) += half_N * a[jf][n] * c * std::conj(e[n]);
        Ft(jf, p_minus) += half_N * a[jf][n] * c * e[n];
      }
    }
  }
  const double w2 = w * w;
  Ht += (residual_[0].Ht + w2 * residual_[1].Ht).cast<cd>();
  Ft += residual_[0].Ft + w2 * residual_[1].Ft;
  // Solve each Bloch index; p = 0 carries the rigid modes as bordered unknowns alpha.
  Eigen::MatrixXcd Rt(6, N);
  Eigen::Matrix<cd, 6, 1> alpha = Eigen::Matrix<cd, 6, 1>::Zero();
  for (int p = 0; p < N; ++p) {
    Matrix6c M = Ht.col(p).asDiagonal() * Z;
    M.diagonal().array() += 1.0;
    if (p > 0) {
      Rt.col(p) = Z * M.partialPivLu().solve(Ft.col(p));
      continue;
    }
    Eigen::Matrix<cd, 12, 12> B = Eigen::Matrix<cd, 12, 12>::Zero();
    Eigen::Matrix<cd, 12, 1> rhs;
    B.topLeftCorner<6, 6>() = M;
    for (int jf = 0; jf < 6; ++jf) {
      const double A0 = family_modes_[jf].rigid_amplitude;
      B(jf, 6 + jf) = -N * A0;
      B.block<1, 6>(6 + jf, 0) = A0 * Z.row(jf);
      B(6 + jf, 6 + jf) = -w * w;
      rhs(jf) = Ft(jf, 0);
      rhs(6 + jf) = A0 * total_load(jf);
    }
    const Eigen::Matrix<cd, 12, 1> sol = B.fullPivLu().solve(rhs);
    Rt.col(0) = Z * sol.head<6>();
    alpha = sol.tail<6>();
  }
  // Probe responses: direct free-rail term - reactions (inverse transform) + rigid modes.
  std::vector<cd> out(probes_.size(), cd(0.0));
  for (std::size_t pr = 0; pr < probes_.size(); ++pr) {
    const int j = geometry::index(probes_[pr].side);
    for (int f = 0; f < 3; ++f) {
      const double wgt = probes_[pr].weights(f);
      if (wgt == 0.0) continue;
      const int jf = 3 * j + f;
      cd u = family_modes_[jf].rigid_amplitude * alpha(jf);
      for (std::size_t l = 0; l < loads_.size(); ++l) {
        if (geometry::index(loads_[l].side) != j || loads_[l].components(f) == 0.0) continue;
        const auto& c = direct_cos_[pr][3 * l + f];
        cd h(0.0);
        for (std::size_t n = 0; n < a[jf].size(); ++n) h += a[jf][n] * c[n];
        u += h * loads_[l].components(f);
      }
      const auto& e = probe_phase_[pr][f];
      cd reaction(0.0);
      for (std::size_t n = 0; n < a[jf].size(); ++n) {
        const int p_plus = static_cast<int>(n % N), p_minus = static_cast<int>((N - n % N) % N);
        reaction += a[jf][n] * (e[n] * Rt(jf, p_plus) + std::conj(e[n]) * Rt(jf, p_minus));
      }
      for (int order = 0; order < 2; ++order) {
        const Residual& r = residual_[order];
        const double scale = order == 0 ? 1.0 : w2;
        reaction += 2.0 * scale * (r.probe[pr].row(jf).array() * Rt.row(jf).array()).sum();
        u += scale * r.direct[pr](jf);
      }
      u -= 0.5 * reaction;
      out[pr] += wgt * u;
    }
  }
  return out;
}

}  // namespace railvv::track
