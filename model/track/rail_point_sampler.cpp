#include "model/track/rail_point_sampler.hpp"

#include <algorithm>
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
}

void RailPointSampler::evaluate(double x, Trig& out) const {
  wavenumber_trig(x, out);
  // Per mode a lookup. cosine parity: c = cos, s = sin; sine parity: c = sin, s = -cos
  // (CyclicRail's header).
  const int M = mode_count();
  out.c.resize(M);
  out.s.resize(M);
  for (int r = 0; r < M; ++r) {
    const double cn = out.cos_n(n_(r)), sn = out.sin_n(n_(r));
    out.c(r) = cosine_(r) ? cn : sn;
    out.s(r) = cosine_(r) ? sn : -cn;
  }
}

void RailPointSampler::factors(double x, Trig& out) const {
  const double theta = two_pi_over_L_ * x;
  const int coarse_count = max_n_ / kBlock + 1;
  out.fine_cos.resize(kBlock);
  out.fine_sin.resize(kBlock);
  out.coarse_cos.resize(coarse_count);
  out.coarse_sin.resize(coarse_count);
  const std::complex<double> step(std::cos(theta), std::sin(theta));
  std::complex<double> e(1.0, 0.0);
  for (int b = 0; b < kBlock; ++b, e *= step) out.fine_cos(b) = e.real(), out.fine_sin(b) = e.imag();
  const std::complex<double> block_step = e;  // e^{i kBlock theta}
  for (int a = 0; a < coarse_count; ++a) {
    e = a % kBlock == 0 ? std::complex<double>(std::cos(a * kBlock * theta), std::sin(a * kBlock * theta)) : e * block_step;
    out.coarse_cos(a) = e.real();
    out.coarse_sin(a) = e.imag();
  }
}

template <class Real>
void RailPointSampler::products(const Trig& f, Real* cos_n, Real* sin_n) const {
  // e^{i n theta} for every n once (modes share n: cos / sin pairs, two bending branches), in
  // double and then rounded to Real.
  const int coarse_count = static_cast<int>(f.coarse_cos.size());
  for (int a = 0; a < coarse_count; ++a) {
    const double ca = f.coarse_cos(a), sa = f.coarse_sin(a);
    const int first = kBlock * a, count = std::min(kBlock, max_n_ + 1 - first);
    for (int b = 0; b < count; ++b) {
      const double cb = f.fine_cos(b), sb = f.fine_sin(b);
      cos_n[first + b] = Real(ca * cb - sa * sb);
      sin_n[first + b] = Real(sa * cb + ca * sb);
    }
  }
}

void RailPointSampler::wavenumber_trig(double x, Trig& out) const {
  factors(x, out);
  out.cos_n.resize(max_n_ + 1);
  out.sin_n.resize(max_n_ + 1);
  products(out, out.cos_n.data(), out.sin_n.data());
}

void RailPointSampler::wavenumber_trig(double x, Trig& scratch, float* cos_n, float* sin_n) const {
  factors(x, scratch);
  products(scratch, cos_n, sin_n);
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
