#include "model/simulation/fast_rail.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "model/simd/packets.hpp"

namespace railvv::simulation {

namespace {

ExactOscillators rail_oscillators(const track::CyclicRail& rail, double h) {
  Eigen::VectorXd k(rail.mode_count()), c(rail.mode_count());
  for (int r = 0; r < rail.mode_count(); ++r) {
    const double w = rail.mode(r).omega_rad_s;
    k(r) = w * w;
    c(r) = 2.0 * rail.modal_damping() * w;
  }
  return ExactOscillators(k, c, h);
}

bool pairs_with(const track::RailMode& cosine, const track::RailMode& sine) {
  return cosine.parity == track::Parity::cosine && sine.parity == track::Parity::sine && cosine.family == sine.family &&
         cosine.n == sine.n && cosine.branch == sine.branch;
}

// The rotation row's signed amplitude, as RailPointSampler's: psi_y = -theta,
// psi_z = +theta.
double signed_rotation(const track::RailMode& m) {
  return m.family == track::Family::vertical ? -m.rotation_amplitude : m.rotation_amplitude;
}

// One segment of a family's pairs (e^{i n theta} and the Bloch index contiguous with the pairs:
// every pointer is at the segment's first pair, its wavenumber n and its p; k_n = k_first +
// k_step j): the last load and its correction, the step with f_n held, the motion's sums at the
// sampled x and the fold, pair by pair. Plain loops on restricted pointers over whole packets of
// kLanes (the segments are padded; the sums in kLanes partial sums), so that the compiler
// vectorises them for each target clone without a scalar tail.
// In FastRail::Real (single precision; the header says why), the sums' partial sums too.
// A pair (q_c, q_s) moves the displacement row by A (cos q_c + sin q_s) and the rotation row by
// B (sin q_c - cos q_s) (RailPointSampler's c_r, s_r of a cosine and a sine mode), the slopes
// follow with k; its members' generalised forces are A (l_d cos + G_c) + B l_r sin and
// A (l_d sin + G_s) - B l_r cos, G the unfolded support force factors.
using Real = FastRail::Real;
constexpr int kLanes = FastRail::kPacket;

template <bool kRotation, bool kLoad, bool kCorrect, bool kAdvance, bool kSample>
RAILVV_TEMPLATE_TARGET_CLONES void segment(
    int packets, const Real* __restrict qq, const Real* __restrict qv, const Real* __restrict vq, const Real* __restrict vv,
    const Real* __restrict fq, const Real* __restrict fv, const Real* __restrict rq, const Real* __restrict rv,
    const Real* __restrict a_amp, const Real* __restrict b_amp, Real k_first, Real k_step, Real* __restrict qc, Real* __restrict qs,
    Real* __restrict vc, Real* __restrict vs, Real* __restrict fc, Real* __restrict fs, const Real* __restrict cos_now,
    const Real* __restrict sin_now, const Real* __restrict cos_load, const Real* __restrict sin_load, const Real* __restrict gc,
    const Real* __restrict gs, Real* __restrict fold_qc, Real* __restrict fold_qs, Real* __restrict fold_vc, Real* __restrict fold_vs,
    Real* __restrict tq_c, Real* __restrict tq_s, Real* __restrict tv_c, Real* __restrict tv_s, Real* __restrict uq_s,
    Real* __restrict uq_c, Real* __restrict uv_s, Real* __restrict uv_c, Real ld, Real lr, Real* __restrict sums) {
  simd::for_each_in_packets<kLanes>(packets * kLanes, [&](int j, int l) RAILVV_ALWAYS_INLINE {
    Real q_c = qc[j], q_s = qs[j], v_c = vc[j], v_s = vs[j], f_c = fc[j], f_s = fs[j];
    if constexpr (kLoad) {
      const Real c = cos_load[j], s = sin_load[j];
      Real nf_c = a_amp[j] * (ld * c + gc[j]), nf_s = a_amp[j] * (ld * s + gs[j]);
      if constexpr (kRotation) {
        nf_c += lr * b_amp[j] * s;
        nf_s -= lr * b_amp[j] * c;
      }
      if constexpr (kCorrect) {
        const Real df_c = nf_c - f_c, df_s = nf_s - f_s;
        q_c += rq[j] * df_c;
        q_s += rq[j] * df_s;
        v_c += rv[j] * df_c;
        v_s += rv[j] * df_s;
      }
      f_c = nf_c;
      f_s = nf_s;
      fc[j] = f_c;
      fs[j] = f_s;
    }
    if constexpr (kAdvance) {
      const Real nq_c = qq[j] * q_c + qv[j] * v_c + fq[j] * f_c, nq_s = qq[j] * q_s + qv[j] * v_s + fq[j] * f_s;
      v_c = vq[j] * q_c + vv[j] * v_c + fv[j] * f_c;
      v_s = vq[j] * q_s + vv[j] * v_s + fv[j] * f_s;
      q_c = nq_c;
      q_s = nq_s;
    }
    if constexpr (kLoad || kAdvance) {
      qc[j] = q_c;
      qs[j] = q_s;
      vc[j] = v_c;
      vs[j] = v_s;
    }
    if constexpr (kSample) {
      const Real k_j = k_first + k_step * j;
      const Real c = cos_now[j], s = sin_now[j];
      const Real aq_c = a_amp[j] * q_c, aq_s = a_amp[j] * q_s, av_c = a_amp[j] * v_c, av_s = a_amp[j] * v_s;
      sums[0 * kLanes + l] += c * aq_c + s * aq_s;
      sums[1 * kLanes + l] += c * av_c + s * av_s;
      sums[2 * kLanes + l] += k_j * (c * aq_s - s * aq_c);
      if constexpr (kRotation) {
        const Real bq_c = b_amp[j] * q_c, bq_s = b_amp[j] * q_s;
        sums[3 * kLanes + l] += s * bq_c - c * bq_s;
        sums[4 * kLanes + l] += s * (b_amp[j] * v_c) - c * (b_amp[j] * v_s);
        sums[5 * kLanes + l] += k_j * (c * bq_c + s * bq_s);
      }
      fold_qc[j] += aq_c;
      fold_qs[j] += aq_s;
      fold_vc[j] += av_c;
      fold_vs[j] += av_s;
      // The transfer: this p's support force factors' ramp response at x (support_response()).
      const Real aaq = rq[j] * a_amp[j] * a_amp[j], aav = rv[j] * a_amp[j] * a_amp[j];
      tq_c[j] += aaq * c;
      tq_s[j] += aaq * s;
      tv_c[j] += aav * c;
      tv_s[j] += aav * s;
      if constexpr (kRotation) {
        const Real abq = rq[j] * a_amp[j] * b_amp[j], abv = rv[j] * a_amp[j] * b_amp[j];
        uq_s[j] += abq * s;
        uq_c[j] -= abq * c;
        uv_s[j] += abv * s;
        uv_c[j] -= abv * c;
      }
    }
  });
}

// support_response()'s sums for one family, in one pass over the Bloch indices: the transfer sums
// t (stride x 8, FastRail::transfer_'s layout) against the change of the support force factors
// (cos, sin: the forces' unfolded factors less the last load's, rounded to Real), out: the
// displacement row's displacement and rate, then the rotation row's. In kLanes partial sums, over
// whole packets of Bloch indices (the rows past N are zero in t and the factors); t's columns
// and the factors' are `stride` apart.
template <bool kRotation>
RAILVV_TEMPLATE_TARGET_CLONES void response_sums(int packets, int stride, const Real* __restrict t, const double* __restrict new_c,
                                                 const double* __restrict new_s, const double* __restrict old_c,
                                                 const double* __restrict old_s, double* __restrict out) {
  Real s[4][kLanes] = {};
  simd::for_each_in_packets<kLanes>(packets * kLanes, [&](int p, int l) RAILVV_ALWAYS_INLINE {
    const Real gc = Real(new_c[p] - old_c[p]), gs = Real(new_s[p] - old_s[p]);
    s[0][l] += t[p] * gc + t[stride + p] * gs;
    s[1][l] += t[2 * stride + p] * gc + t[3 * stride + p] * gs;
    if constexpr (kRotation) {
      s[2][l] += t[4 * stride + p] * gc + t[5 * stride + p] * gs;
      s[3][l] += t[6 * stride + p] * gc + t[7 * stride + p] * gs;
    }
  });
  for (int a = 0; a < 4; ++a) {
    out[a] = 0.0;
    for (int l = 0; l < kLanes; ++l) out[a] += double(s[a][l]);
  }
}

using Kernel = decltype(&segment<true, true, true, true, true>);
using Grid = std::array<std::array<Kernel, 2>, 2>;  // [advance][sample]
template <bool kRotation, bool kLoad, bool kCorrect>
constexpr Grid grid() {
  return {std::array<Kernel, 2>{segment<kRotation, kLoad, kCorrect, false, false>, segment<kRotation, kLoad, kCorrect, false, true>},
          std::array<Kernel, 2>{segment<kRotation, kLoad, kCorrect, true, false>, segment<kRotation, kLoad, kCorrect, true, true>}};
}

}  // namespace

FastRail::FastRail(const track::CyclicRail& rail, track::Side side, const track::BlochSupports& supports, double h)
    : modes_(rail.mode_count()),
      k1_(2.0 * std::numbers::pi / rail.length_m()),
      sleepers_(supports.sleepers()),
      stride_(sleepers_ + kLanes - 1),
      supports_(&supports),
      oscillators_(rail_oscillators(rail, h)),
      sampler_(rail) {
  track::RailPointSampler::Trig at_zero;
  sampler_.evaluate(0.0, at_zero);
  compliance_ = {sampler_.axis_compliance(at_zero, oscillators_.position_ramp()),
                 sampler_.axis_compliance(at_zero, oscillators_.velocity_ramp())};
  for (track::Family f : track::kFamilies) {
    Block& b = blocks_[track::index_of(f)];
    b.displacement_row = f == track::Family::lateral    ? track::RailAxis::wy
                         : f == track::Family::vertical ? track::RailAxis::wz
                                                        : track::RailAxis::psix;
    b.rotation_row = f == track::Family::lateral ? track::RailAxis::psiz : f == track::Family::vertical ? track::RailAxis::psiy : -1;
    b.fold_row = 3 * geometry::index(side) + track::index_of(f);  // BlochSupports' rows
  }
  // The pairs, then ordered by family, branch and n.
  std::vector<Members> pairs;
  for (int r = 0; r < modes_;) {
    const track::RailMode& m = rail.mode(r);
    if (r + 1 < modes_ && pairs_with(m, rail.mode(r + 1))) {
      if (rail.mode(r + 1).omega_rad_s != m.omega_rad_s) throw std::logic_error("FastRail: a cos / sin pair differs in frequency");
      pairs.push_back({r, r + 1});
      r += 2;
    } else {
      pairs.push_back(m.parity == track::Parity::cosine ? Members{r, -1} : Members{-1, r});
      r += 1;
    }
  }
  auto mode_of = [&](const Members& p) -> const track::RailMode& { return rail.mode(p.cosine >= 0 ? p.cosine : p.sine); };
  std::stable_sort(pairs.begin(), pairs.end(), [&](const Members& x, const Members& y) {
    const track::RailMode &a = mode_of(x), &b = mode_of(y);
    return std::tie(a.family, a.branch, a.n) < std::tie(b.family, b.branch, b.n);
  });
  // The sorted pairs into segments (a family branch's pairs split where p = n mod N wraps), each
  // padded to whole packets: layout[i] is the pair at position i, -1 for padding.
  const int N = sleepers_;
  std::vector<int> layout;
  for (int i = 0; i < static_cast<int>(pairs.size());) {
    const track::RailMode& first = mode_of(pairs[i]);
    // A segment that goes on its branch after a wrap of p starts at the next wavenumber.
    if (i > 0 && mode_of(pairs[i - 1]).family == first.family && mode_of(pairs[i - 1]).branch == first.branch &&
        mode_of(pairs[i - 1]).n + 1 != first.n) {
      throw std::logic_error("FastRail: a family branch of the rail skips a wavenumber");
    }
    Segment seg{static_cast<int>(layout.size()), 0, 0, first.n, first.n % N};
    for (; i < static_cast<int>(pairs.size()) && seg.p0 + seg.real < N; ++i, ++seg.real) {
      const track::RailMode& m = mode_of(pairs[i]);
      if (m.family != first.family || m.branch != first.branch) break;
      if (m.n != seg.n0 + seg.real) throw std::logic_error("FastRail: a family branch of the rail skips a wavenumber");
      layout.push_back(i);
    }
    seg.count = (seg.real + kLanes - 1) / kLanes * kLanes;
    layout.resize(seg.first + seg.count, -1);
    segments_[track::index_of(first.family)].push_back(seg);
  }
  const int P = static_cast<int>(layout.size());
  for (Eigen::ArrayX<Real>* x : {&qq_, &qv_, &vq_, &vv_, &fq_, &fv_, &rq_, &rv_, &a_, &b_}) x->setZero(P);
  members_.assign(P, Members{});
  for (int i = 0; i < P; ++i) {
    if (layout[i] < 0) continue;
    const Members& pair = pairs[layout[i]];
    const track::RailMode& m = mode_of(pair);
    const ExactOscillators::Coefficients e = oscillators_.coefficients(pair.cosine >= 0 ? pair.cosine : pair.sine);
    qq_(i) = Real(e.qq), qv_(i) = Real(e.qv), vq_(i) = Real(e.vq), vv_(i) = Real(e.vv);
    fq_(i) = Real(e.fq), fv_(i) = Real(e.fv), rq_(i) = Real(e.rq), rv_(i) = Real(e.rv);
    // A pair's members share A and B. An absent member (n = 0 has one) must then move nothing and
    // take no load: the translation (cosine) has B = 0, the rotation (sine) A = 0, and sin(0) = 0.
    a_(i) = Real(m.displacement_amplitude);
    b_(i) = Real(signed_rotation(m));
    if (pair.cosine < 0 || pair.sine < 0) {
      if (m.n != 0 || (pair.sine < 0 ? b_(i) : a_(i)) != 0.0f) {
        throw std::logic_error("FastRail: a mode without its cos / sin partner would move the partner's coordinate");
      }
    } else if (rail.mode(pair.sine).displacement_amplitude != m.displacement_amplitude ||
               signed_rotation(rail.mode(pair.sine)) != signed_rotation(m)) {
      throw std::logic_error("FastRail: a cos / sin pair differs in amplitude");
    }
    members_[i] = pair;
  }
  for (Eigen::ArrayX<Real>* x : {&qc_, &qs_, &vc_, &vs_, &fc_, &fs_}) x->setZero(P);
  // The padding reads e^{i n theta} up to kLanes - 1 past the largest n, and the Bloch index
  // arrays up to row N + kLanes - 2.
  for (Eigen::ArrayX<Real>* x : {&cos_n_[0], &cos_n_[1], &sin_n_[0], &sin_n_[1]}) x->setZero(sampler_.max_wavenumber() + kLanes);
  fold_.resize(stride_, 4);
  fold_out_.resize(stride_, 4);
  for (Eigen::ArrayXX<Real>& u : unfold_) u.setZero(stride_, 2);
  for (Eigen::ArrayXX<Real>& t : transfer_) t.setZero(stride_, 8);
  for (Eigen::ArrayXXd& f : support_factors_) f.setZero(stride_, 2);
  for (Eigen::ArrayXXd& f : loaded_factors_) f.setZero(stride_, 2);
}

void FastRail::support_forces(const Eigen::MatrixXd& F) {
  for (int f = 0; f < 3; ++f) {
    supports_->unfold_row(F, blocks_[f].fold_row, support_factors_[f].col(0).data(), support_factors_[f].col(1).data());
  }
  support_given_ = true;
}

void FastRail::support_response(track::AxisVector& displacement, track::AxisVector& rate) {
  if (sampled_ < 0) throw std::logic_error("FastRail::support_response: no sample() gave the point");
  if (loaded_ < 0 || !support_given_) {
    throw std::logic_error("FastRail::support_response: no load() and support_forces() to change between");
  }
  displacement.setZero();
  rate.setZero();
  const int packets = (sleepers_ + kLanes - 1) / kLanes;  // the zero rows past N complete the last
  for (int f = 0; f < 3; ++f) {
    const Block& b = blocks_[f];
    const Eigen::ArrayXXd &now = support_factors_[f], &loaded = loaded_factors_[f];
    double sums[4];
    (b.rotation_row >= 0 ? response_sums<true> : response_sums<false>)(packets, stride_, transfer_[f].data(), now.col(0).data(),
                                                                         now.col(1).data(), loaded.col(0).data(),
                                                                         loaded.col(1).data(), sums);
    displacement(b.displacement_row) = sums[0];
    rate(b.displacement_row) = sums[1];
    if (b.rotation_row >= 0) {
      displacement(b.rotation_row) = sums[2];
      rate(b.rotation_row) = sums[3];
    }
  }
}

void FastRail::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  if (q.size() != modes_ || qdot.size() != modes_) {
    throw std::invalid_argument("FastRail::set_state: " + std::to_string(q.size()) + " coordinates for " + std::to_string(modes_) +
                                " modes");
  }
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Members& m = members_[i];
    qc_(i) = m.cosine >= 0 ? Real(q(m.cosine)) : Real(0);
    vc_(i) = m.cosine >= 0 ? Real(qdot(m.cosine)) : Real(0);
    qs_(i) = m.sine >= 0 ? Real(q(m.sine)) : Real(0);
    vs_(i) = m.sine >= 0 ? Real(qdot(m.sine)) : Real(0);
  }
  pending_ = Pending::none;  // a load pending for the old state is not this one's
}

track::RailMotion FastRail::pass(bool advance, bool sample, Eigen::MatrixXd* U, Eigen::MatrixXd* V) {
  // The pass's kernel for a family: [rotation][pending: none, load, load and
  // correct][advance][sample].
  static constexpr std::array<std::array<Grid, 3>, 2> kSegments = {
      std::array<Grid, 3>{grid<false, false, false>(), grid<false, true, false>(), grid<false, true, true>()},
      std::array<Grid, 3>{grid<true, false, false>(), grid<true, true, false>(), grid<true, true, true>()}};
  const int pending = pending_ == Pending::none ? 0 : pending_ == Pending::load ? 1 : 2;
  const int S = stride_;
  track::RailMotion m;
  for (int f = 0; f < 3; ++f) {
    const Block& b = blocks_[f];
    const bool rotation = b.rotation_row >= 0;
    const Kernel kernel = kSegments[rotation][pending][advance][sample];
    // Arrays a kernel does not read point at valid ones (an empty table has no
    // data; free_step() may run before any sample).
    const int now = sample ? sampled_ : std::max(loaded_, 0), at_load = pending > 0 ? loaded_ : std::max(sampled_, 0);
    const Real *cos_now = cos_n_[now].data(), *sin_now = sin_n_[now].data();
    const Real *cos_load = cos_n_[at_load].data(), *sin_load = sin_n_[at_load].data();
    const Real ld = Real(load_(b.displacement_row)), lr = rotation ? Real(load_(b.rotation_row)) : Real(0);
    if (sample) fold_.setZero(), transfer_[f].setZero();
    Real sums[6 * kLanes] = {};
    Real* t = transfer_[f].data();
    for (const Segment& g : segments_[f]) {
      const int i = g.first, n = g.n0, p = g.p0;
      kernel(g.count / kLanes, qq_.data() + i, qv_.data() + i, vq_.data() + i, vv_.data() + i, fq_.data() + i, fv_.data() + i, rq_.data() + i,
             rv_.data() + i, a_.data() + i, b_.data() + i, Real(k1_ * n), Real(k1_), qc_.data() + i, qs_.data() + i, vc_.data() + i,
             vs_.data() + i, fc_.data() + i, fs_.data() + i, cos_now + n, sin_now + n, cos_load + n, sin_load + n, unfold_[f].data() + p,
             unfold_[f].data() + S + p, fold_.data() + p, fold_.data() + S + p, fold_.data() + 2 * S + p, fold_.data() + 3 * S + p, t + p,
             t + S + p, t + 2 * S + p, t + 3 * S + p, t + 4 * S + p, t + 5 * S + p, t + 6 * S + p, t + 7 * S + p, ld, lr, sums);
    }
    if (!sample) continue;
    fold_out_ = fold_.cast<double>();
    supports_->fold_row(fold_out_.col(0).data(), fold_out_.col(1).data(), b.fold_row, *U);
    supports_->fold_row(fold_out_.col(2).data(), fold_out_.col(3).data(), b.fold_row, *V);
    std::array<double, 6> total{};
    for (int a = 0; a < 6; ++a) {
      for (int l = 0; l < kLanes; ++l) total[a] += double(sums[a * kLanes + l]);
    }
    m.axis(b.displacement_row) = total[0];
    m.rate(b.displacement_row) = total[1];
    m.slope(b.displacement_row) = total[2];
    if (rotation) {
      m.axis(b.rotation_row) = total[3];
      m.rate(b.rotation_row) = total[4];
      m.slope(b.rotation_row) = total[5];
    }
  }
  pending_ = Pending::none;
  return m;
}

track::RailMotion FastRail::sample(double x_m, bool advance, Eigen::MatrixXd& U, Eigen::MatrixXd& V) {
  if (!advance && pending_ != Pending::none) throw std::logic_error("FastRail::sample: a load is pending and the step is not advanced");
  // Into the buffer the pending load does not use.
  sampled_ = pending_ != Pending::none ? 1 - loaded_ : 0;
  sampler_.wavenumber_trig(x_m, trig_, cos_n_[sampled_].data(), sin_n_[sampled_].data());
  return pass(advance, true, &U, &V);
}

void FastRail::load(const track::AxisVector& rail_load, bool correct) {
  if (pending_ != Pending::none) throw std::logic_error("FastRail::load: the previous load was not applied");
  if (sampled_ < 0) throw std::logic_error("FastRail::load: no sample() gave the load's point");
  if (!support_given_) throw std::logic_error("FastRail::load: no support_forces() since the last load");
  load_ = rail_load;
  for (int f = 0; f < 3; ++f) {
    unfold_[f] = support_factors_[f].cast<Real>();
    loaded_factors_[f].swap(support_factors_[f]);  // support_forces() overwrites the other
  }
  support_given_ = false;
  pending_ = correct ? Pending::load_and_correct : Pending::load;
  loaded_ = sampled_;  // the load is at the last sample's x
}

void FastRail::free_step() {
  if (pending_ != Pending::none) pass(false, false, nullptr, nullptr);
  pass(true, false, nullptr, nullptr);
}

void FastRail::state(Eigen::VectorXd& q, Eigen::VectorXd& qdot) {
  if (pending_ != Pending::none) pass(false, false, nullptr, nullptr);
  q.resize(modes_);
  qdot.resize(modes_);
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Members& m = members_[i];
    if (m.cosine >= 0) q(m.cosine) = double(qc_(i)), qdot(m.cosine) = double(vc_(i));
    if (m.sine >= 0) q(m.sine) = double(qs_(i)), qdot(m.sine) = double(vs_(i));
  }
}

}  // namespace railvv::simulation
