#include "model/track/rail_point_sampler.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace railvv::track {

RailPointSampler::RailPointSampler(const CyclicRail& rail)
    : two_pi_over_L_(2.0 * std::numbers::pi / rail.length_m()) {
  const int M = rail.mode_count();
  n_.resize(M);
  cosine_.resize(M);
  a_.resize(M);
  b_.resize(M);
  for (Family f : kFamilies) {
    Block& b = blocks_[index_of(f)];
    b.first = -1;
    b.displacement_row = f == Family::lateral ? RailAxis::wy : f == Family::vertical ? RailAxis::wz : RailAxis::psix;
    b.rotation_row = f == Family::lateral ? RailAxis::psiz : f == Family::vertical ? RailAxis::psiy : -1;
  }
  for (int r = 0; r < M; ++r) {
    const RailMode& m = rail.mode(r);
    Block& b = blocks_[index_of(m.family)];
    if (b.first < 0) b.first = r;
    if (r != b.first + b.count) throw std::logic_error("RailPointSampler: the rail's mode families are not contiguous");
    ++b.count;
    n_(r) = m.n;
    max_n_ = std::max(max_n_, m.n);
    cosine_(r) = m.parity == Parity::cosine;
    a_(r) = m.displacement_amplitude;
    b_(r) = m.family == Family::vertical ? -m.rotation_amplitude : m.rotation_amplitude;
    if (std::abs(m.wavenumber_per_m - two_pi_over_L_ * m.n) > 1e-9 * std::max(1.0, m.wavenumber_per_m)) {
      throw std::logic_error("RailPointSampler: a mode's wavenumber is not 2 pi n / L");
    }
  }
  for (Block& b : blocks_) b.first = std::max(b.first, 0);
  const Eigen::ArrayXd k = two_pi_over_L_ * n_.cast<double>();
  ak_ = a_ * k;
  bk_ = b_ * k;
}

void RailPointSampler::evaluate(double x, Trig& out) const {
  // e^{i n theta} for n = 0..max_n by angle addition, re-anchored every kAnchor wavenumbers.
  const double theta = two_pi_over_L_ * x;
  out.cos_n.resize(max_n_ + 1);
  out.sin_n.resize(max_n_ + 1);
  const std::complex<double> step(std::cos(theta), std::sin(theta));
  std::complex<double> e;
  for (int n = 0; n <= max_n_; ++n) {
    e = n % kAnchor == 0 ? std::complex<double>(std::cos(n * theta), std::sin(n * theta)) : e * step;
    out.cos_n(n) = e.real();
    out.sin_n(n) = e.imag();
  }
  // cosine parity: c = cos, s = sin; sine parity: c = sin, s = -cos (CyclicRail's header).
  out.c = cosine_.select(out.cos_n(n_), out.sin_n(n_));
  out.s = cosine_.select(out.sin_n(n_), -out.cos_n(n_));
}

RailMotion RailPointSampler::motion(const Trig& at, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const {
  RailMotion m;
  for (const Block& b : blocks_) {
    const auto c = at.c.segment(b.first, b.count), s = at.s.segment(b.first, b.count);
    const auto qa = q.array().segment(b.first, b.count), va = qdot.array().segment(b.first, b.count);
    const auto ac = a_.segment(b.first, b.count) * c;
    m.axis(b.displacement_row) = (ac * qa).sum();
    m.rate(b.displacement_row) = (ac * va).sum();
    m.slope(b.displacement_row) = -(ak_.segment(b.first, b.count) * s * qa).sum();
    if (b.rotation_row >= 0) {
      const auto bs = b_.segment(b.first, b.count) * s;
      m.axis(b.rotation_row) = (bs * qa).sum();
      m.rate(b.rotation_row) = (bs * va).sum();
      m.slope(b.rotation_row) = (bk_.segment(b.first, b.count) * c * qa).sum();
    }
  }
  return m;
}

void RailPointSampler::add_generalised_force(const Trig& at, const AxisVector& load, Eigen::VectorXd& Q) const {
  for (const Block& b : blocks_) {
    auto Qb = Q.array().segment(b.first, b.count);
    Qb += load(b.displacement_row) * a_.segment(b.first, b.count) * at.c.segment(b.first, b.count);
    if (b.rotation_row >= 0) Qb += load(b.rotation_row) * b_.segment(b.first, b.count) * at.s.segment(b.first, b.count);
  }
}

Eigen::Matrix<double, 5, 5> RailPointSampler::axis_compliance(const Trig& at, const Eigen::ArrayXd& gain) const {
  // A family's modes move only its displacement and rotation rows: a 2 x 2 block per family.
  Eigen::Matrix<double, 5, 5> G = Eigen::Matrix<double, 5, 5>::Zero();
  for (const Block& b : blocks_) {
    const auto g = gain.segment(b.first, b.count);
    const auto u = a_.segment(b.first, b.count) * at.c.segment(b.first, b.count);
    G(b.displacement_row, b.displacement_row) = (g * u * u).sum();
    if (b.rotation_row >= 0) {
      const auto r = b_.segment(b.first, b.count) * at.s.segment(b.first, b.count);
      G(b.rotation_row, b.rotation_row) = (g * r * r).sum();
      G(b.displacement_row, b.rotation_row) = G(b.rotation_row, b.displacement_row) = (g * u * r).sum();
    }
  }
  return G;
}

}  // namespace railvv::track
