#include "model/track/rail_residual.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace railvv::track {

namespace {

// The kernel's grid: about 1 mm, a whole number of points per bay so that every station sits on
// it. Linear interpolation then errs by (h k_c)^2 / 8, ~1e-4 of g at the shortest dropped
// wavelengths (k_c ~ 25 rad/m at 8 kHz).
constexpr double kGrid_m = 1e-3;

// g(i h) over one period (M points): the closed-form static flexibility at each point less the
// kept modes' static part, the latter summed for every point at once as an inverse real Fourier
// series (the kept modes are cos / sin pairs of wavenumber 2 pi n / L with 2 n < M).
std::vector<double> kernel_on_grid(const CyclicRail& rail, Family f, int M) {
  std::vector<std::complex<double>> spectrum(M, 0.0);
  for (const RailMode& m : rail.modes()) {
    if (m.family != f || m.n == 0 || m.parity != Parity::cosine) continue;
    if (2 * m.n >= M) throw std::logic_error("RailResidual: a kept mode lies beyond the kernel's grid");
    const double a = m.displacement_amplitude;
    const double kept = a * a / (m.omega_rad_s * m.omega_rad_s);
    spectrum[m.n] += 0.5 * kept;
    spectrum[M - m.n] += 0.5 * kept;
  }
  std::vector<std::complex<double>> kept_sum(M);
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::Unscaled);
  fft.inv(kept_sum.data(), spectrum.data(), M);
  std::vector<double> g(M);
  const double h = rail.length_m() / M;
  for (int i = 0; i < M; ++i) g[i] = rail.static_flexibility(f, i * h) - kept_sum[i].real();
  return g;
}

}  // namespace

RailResidual::RailResidual(const Track& track, const BlochSupports& harmonics)
    : N_(track.sleepers()), half_(track.sleepers() / 2), W_(harmonics.harmonics()), D_(harmonics.harmonic_norms()) {
  constexpr Family row_family[3] = {Family::lateral, Family::vertical, Family::torsion};
  n_xi_ = std::max(1, static_cast<int>(std::ceil(track.bay_length_m(Side::outer) / kGrid_m)));
  const int M = N_ * n_xi_;
  // cos and sin of 2 pi p m / N, by station m and Bloch index p <= N/2.
  Eigen::MatrixXd cs(N_, half_ + 1), sn(N_, half_ + 1);
  for (int m = 0; m < N_; ++m)
    for (int p = 0; p <= half_; ++p) {
      cs(m, p) = std::cos(2.0 * std::numbers::pi * p * m / N_);
      sn(m, p) = std::sin(2.0 * std::numbers::pi * p * m / N_);
    }
  for (Side side : kSides) {
    const int j = geometry::index(side);
    const CyclicRail& rail = track.rail(side);
    bay_m_[j] = track.bay_length_m(side);
    length_m_[j] = rail.length_m();
    step_m_[j] = rail.length_m() / M;
    for (int a = 0; a < 3; ++a) {
      Kernel& k = kernels_[j][a];
      k.g = kernel_on_grid(rail, row_family[a], M);
      // C_p(xi_i) + i S_p(xi_i) = sum over m of g(m d - xi_i) e^{i 2 pi p m / N}, xi_i = i h: the
      // points m d - xi_i are grid points (m n_xi - i).
      k.C.setZero(n_xi_ + 1, half_ + 1);
      k.S.setZero(n_xi_ + 1, half_ + 1);
      Eigen::VectorXd column(N_);
      for (int i = 0; i <= n_xi_; ++i) {
        for (int m = 0; m < N_; ++m) column(m) = k.g[((m * n_xi_ - i) % M + M) % M];
        k.C.row(i) = column.transpose() * cs;
        k.S.row(i) = column.transpose() * sn;
      }
    }
  }
}

RailLoads RailResidual::no_loads() const { return {Eigen::MatrixXd::Zero(3, N_), 0.0, Eigen::Vector3d::Zero()}; }

double RailResidual::compliance(Side side, Family f, double dx_m) const {
  const int j = geometry::index(side);
  const std::vector<double>& g = kernels_[j][index_of(f)].g;
  const int M = static_cast<int>(g.size());
  double t = std::fmod(dx_m / step_m_[j], static_cast<double>(M));
  if (t < 0.0) t += M;
  const int i = std::min(static_cast<int>(t), M - 1);
  const double w = t - i;
  return (1.0 - w) * g[i] + w * g[(i + 1) % M];
}

template <class Visit>
void RailResidual::for_each_weight(Side side, int f, double x_m, Visit&& visit) const {
  const int j = geometry::index(side);
  const Kernel& k = kernels_[j][f];
  double x = std::fmod(x_m, length_m_[j]);
  if (x < 0.0) x += length_m_[j];
  const int bay = std::min(static_cast<int>(x / bay_m_[j]), N_ - 1);
  const double t = std::min((x - bay * bay_m_[j]) / step_m_[j], static_cast<double>(n_xi_));
  const int i = std::min(static_cast<int>(t), n_xi_ - 1);
  const double w = t - i;
  // The phase 2 pi p bay / N, turned p by p.
  const std::complex<double> turn = std::polar(1.0, 2.0 * std::numbers::pi * bay / N_);
  std::complex<double> phase = 1.0;
  for (int p = 0; p <= half_; ++p, phase *= turn) {
    const double C = (1.0 - w) * k.C(i, p) + w * k.C(i + 1, p);
    const double S = (1.0 - w) * k.S(i, p) + w * k.S(i + 1, p);
    visit(p, p, phase.real() * C - phase.imag() * S);
    if (p > 0 && 2 * p < N_) visit(half_ + p, p, phase.imag() * C + phase.real() * S);
  }
}

Eigen::Vector3d RailResidual::at_contact(Side side, double x_m, const RailLoads& loads) const {
  Eigen::Vector3d u;
  for (int f = 0; f < 3; ++f) {
    double sum = 0.0;
    for_each_weight(side, f, x_m, [&](int column, int, double w) { sum += w * loads.station(f, column); });
    u(f) = sum + kernels_[geometry::index(side)][f].g[0] * loads.contact(f);
  }
  return u;
}

Eigen::MatrixXd RailResidual::harmonic_compliance() const {
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(9, N_);
  for (int j = 0; j < 2; ++j)
    for (int f = 0; f < 3; ++f) {
      const Eigen::MatrixXd& C = kernels_[j][f].C;
      for (int p = 0; p <= half_; ++p) {
        G(3 * j + f, p) = C(0, p);
        if (p > 0 && 2 * p < N_) G(3 * j + f, half_ + p) = C(0, p);
      }
    }
  return G;
}

void RailResidual::add_contact_at_stations(Side side, const RailLoads& loads, Eigen::Ref<Eigen::MatrixXd> rows) const {
  for (int f = 0; f < 3; ++f) {
    const double load = loads.contact(f);
    for_each_weight(side, f, loads.contact_x_m, [&](int column, int, double w) { rows(f, column) += w * load / D_(column); });
  }
}

RailResidual::SupportLoop RailResidual::support_loop(Side side, const BlochSupports& supports) const {
  const int j = geometry::index(side);
  SupportLoop loop(n_xi_ + 1);
  RailLoads unit = no_loads(), answer = no_loads();
  Eigen::MatrixXd displacement(9, N_), force(9, N_);
  for (int i = 0; i <= n_xi_; ++i) {
    const double x = i * step_m_[j];
    for (int f = 0; f < 3; ++f) {
      unit.contact_x_m = x;
      unit.contact = Eigen::Vector3d::Unit(f);
      displacement.setZero();
      force.setZero();
      add_contact_at_stations(side, unit, displacement.middleRows(3 * j, 3));
      supports.add_displacement_response(displacement, force);
      answer.station = force.middleRows(3 * j, 3);
      loop[i].col(f) = at_contact(side, x, answer);
    }
  }
  return loop;
}

Eigen::Matrix3d RailResidual::support_loop_at(Side side, double x_m, const SupportLoop& loop) const {
  const int j = geometry::index(side);
  double xi = std::fmod(x_m, bay_m_[j]);
  if (xi < 0.0) xi += bay_m_[j];
  const double t = std::min(xi / step_m_[j], static_cast<double>(n_xi_));
  const int i = std::min(static_cast<int>(t), n_xi_ - 1);
  const double w = t - i;
  return (1.0 - w) * loop[i] + w * loop[i + 1];
}

void RailResidual::to_harmonics(const Eigen::Ref<const Eigen::MatrixXd>& stations, Eigen::Ref<Eigen::MatrixXd> harmonics) const {
  harmonics.noalias() = stations * W_;
  harmonics.array().rowwise() /= D_.transpose().array();
}

void RailResidual::to_stations(const Eigen::Ref<const Eigen::MatrixXd>& harmonics, Eigen::Ref<Eigen::MatrixXd> stations) const {
  stations.noalias() = harmonics * W_.transpose();
}

}  // namespace railvv::track
