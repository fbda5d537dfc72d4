#include "model/simulation/fast_rail.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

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

// The rotation row's signed amplitude, as RailPointSampler's: psi_y = -theta, psi_z = +theta.
double signed_rotation(const track::RailMode& m) {
  return m.family == track::Family::vertical ? -m.rotation_amplitude : m.rotation_amplitude;
}

// The per-pair arrays, by pointer (distinct arrays: the packets below need no alias checks).
struct Pairs {
  const double *qq, *qv, *vq, *vv, *fq, *fv, *rq, *rv, *ac, *as, *bc, *bs, *k;
  double *qc, *qs, *vc, *vs, *fc, *fs;
};

template <int W>
using Lanes = Eigen::Array<double, W, 1>;
template <int W>
Eigen::Map<const Lanes<W>> in(const double* p) {
  return Eigen::Map<const Lanes<W>>(p);
}
template <int W>
Eigen::Map<Lanes<W>> out(double* p) {
  return Eigen::Map<Lanes<W>>(p);
}

template <int W>
struct Sums {  // displacement row: axis, rate, slope; rotation row: the same
  Lanes<W> dq = Lanes<W>::Zero(), dv = Lanes<W>::Zero(), ds = Lanes<W>::Zero();
  Lanes<W> rq = Lanes<W>::Zero(), rv = Lanes<W>::Zero(), rs = Lanes<W>::Zero();
};

// Pass 1 on W pairs from i, with cos, sin(n theta) at c, s and the fold's Bloch-index sums at
// fold[0..3] (columns N apart). A pair (q_c, q_s) moves the displacement row by
// A_c cos q_c + A_s sin q_s and the rotation row by B_c sin q_c - B_s cos q_s (RailPointSampler's
// c_r, s_r of a cosine and a sine mode); the slopes follow with k.
template <int W, bool kRotation, bool kAdvance>
void sample_lanes(const Pairs& a, int i, const double* cn, const double* sn, double* fold, int N, Sums<W>& sum) {
  Lanes<W> qc = in<W>(a.qc + i), qs = in<W>(a.qs + i), vc = in<W>(a.vc + i), vs = in<W>(a.vs + i);
  if constexpr (kAdvance) {
    const auto qq = in<W>(a.qq + i), qv = in<W>(a.qv + i), vq = in<W>(a.vq + i), vv = in<W>(a.vv + i);
    const auto fq = in<W>(a.fq + i), fv = in<W>(a.fv + i), fc = in<W>(a.fc + i), fs = in<W>(a.fs + i);
    const Lanes<W> nqc = qq * qc + qv * vc + fq * fc, nqs = qq * qs + qv * vs + fq * fs;
    vc = vq * qc + vv * vc + fv * fc;
    vs = vq * qs + vv * vs + fv * fs;
    qc = nqc;
    qs = nqs;
    out<W>(a.qc + i) = qc;
    out<W>(a.qs + i) = qs;
    out<W>(a.vc + i) = vc;
    out<W>(a.vs + i) = vs;
  }
  const auto c = in<W>(cn), s = in<W>(sn), k = in<W>(a.k + i);
  const auto ac = in<W>(a.ac + i), as = in<W>(a.as + i);
  const Lanes<W> aqc = ac * qc, aqs = as * qs, avc = ac * vc, avs = as * vs;
  sum.dq += c * aqc + s * aqs;
  sum.dv += c * avc + s * avs;
  sum.ds += k * (c * aqs - s * aqc);
  if constexpr (kRotation) {
    const auto bc = in<W>(a.bc + i), bs = in<W>(a.bs + i);
    const Lanes<W> bqc = bc * qc, bqs = bs * qs;
    sum.rq += s * bqc - c * bqs;
    sum.rv += s * (bc * vc) - c * (bs * vs);
    sum.rs += k * (c * bqc + s * bqs);
  }
  out<W>(fold) += aqc;
  out<W>(fold + N) += aqs;
  out<W>(fold + 2 * N) += avc;
  out<W>(fold + 3 * N) += avs;
}

// Pass 2 on W pairs from i: a cos member's generalised force A_c (l_d cos + G_c) + B_c l_r sin, a
// sine member's A_s (l_d sin + G_s) - B_s l_r cos, G the unfolded support force factors at
// unfold[0] (cos) and unfold[N] (sin); with kCorrect the ramp (f_{n+1} - f_n) on q and v.
template <int W, bool kRotation, bool kCorrect>
void load_lanes(const Pairs& a, int i, const double* cn, const double* sn, const double* unfold, int N, double ld, double lr) {
  const auto c = in<W>(cn), s = in<W>(sn);
  Lanes<W> fc = in<W>(a.ac + i) * (ld * c + in<W>(unfold)), fs = in<W>(a.as + i) * (ld * s + in<W>(unfold + N));
  if constexpr (kRotation) {
    fc += lr * in<W>(a.bc + i) * s;
    fs -= lr * in<W>(a.bs + i) * c;
  }
  if constexpr (kCorrect) {
    const Lanes<W> dfc = fc - in<W>(a.fc + i), dfs = fs - in<W>(a.fs + i);
    const auto rq = in<W>(a.rq + i), rv = in<W>(a.rv + i);
    out<W>(a.qc + i) += rq * dfc;
    out<W>(a.qs + i) += rq * dfs;
    out<W>(a.vc + i) += rv * dfc;
    out<W>(a.vs + i) += rv * dfs;
  }
  out<W>(a.fc + i) = fc;
  out<W>(a.fs + i) = fs;
}

// The pairs [first, first + count) of a run starting at wavenumber n0, in segments along which
// p = n mod N does not wrap, each in packets of four and a scalar tail: lanes(W, i, n, p).
template <class Lanes4, class Lanes1>
void for_segments(int first, int count, int n0, int N, Lanes4 lanes4, Lanes1 lanes1) {
  for (int i = first; i < first + count;) {
    const int n = n0 + (i - first), p = n % N, len = std::min(first + count - i, N - p);
    int j = 0;
    for (; j + 4 <= len; j += 4) lanes4(i + j, n + j, p + j);
    for (; j < len; ++j) lanes1(i + j, n + j, p + j);
    i += len;
  }
}

}  // namespace

FastRail::FastRail(const track::CyclicRail& rail, track::Side side, const track::BlochSupports& supports, double h)
    : modes_(rail.mode_count()),
      sleepers_(supports.sleepers()),
      supports_(&supports),
      oscillators_(rail_oscillators(rail, h)),
      sampler_(rail) {
  sampler_.evaluate(0.0, trig_);
  compliance_ = {sampler_.axis_compliance(trig_, oscillators_.position_ramp()),
                 sampler_.axis_compliance(trig_, oscillators_.velocity_ramp())};
  for (track::Family f : track::kFamilies) {
    Block& b = blocks_[track::index_of(f)];
    b.displacement_row = f == track::Family::lateral ? track::RailAxis::wy : f == track::Family::vertical ? track::RailAxis::wz : track::RailAxis::psix;
    b.rotation_row = f == track::Family::lateral ? track::RailAxis::psiz : f == track::Family::vertical ? track::RailAxis::psiy : -1;
    b.fold_row = 3 * track::index_of(side) + track::index_of(f);  // BlochSupports' rows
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
  const int P = static_cast<int>(pairs.size());
  for (Eigen::ArrayXd* x : {&qq_, &qv_, &vq_, &vv_, &fq_, &fv_, &rq_, &rv_, &ac_, &as_, &bc_, &bs_, &k_}) x->setZero(P);
  for (int i = 0; i < P; ++i) {
    const track::RailMode& m = mode_of(pairs[i]);
    std::vector<Run>& family_runs = runs_[track::index_of(m.family)];
    if (family_runs.empty() || mode_of(pairs[i - 1]).branch != m.branch) family_runs.push_back({i, 0, m.n});
    Run& run = family_runs.back();
    if (m.n != run.n0 + run.count) throw std::logic_error("FastRail: a family branch of the rail skips a wavenumber");
    ++run.count;
    const ExactOscillators::Coefficients e = oscillators_.coefficients(pairs[i].cosine >= 0 ? pairs[i].cosine : pairs[i].sine);
    qq_(i) = e.qq, qv_(i) = e.qv, vq_(i) = e.vq, vv_(i) = e.vv, fq_(i) = e.fq, fv_(i) = e.fv, rq_(i) = e.rq, rv_(i) = e.rv;
    if (pairs[i].cosine >= 0) ac_(i) = rail.mode(pairs[i].cosine).displacement_amplitude, bc_(i) = signed_rotation(rail.mode(pairs[i].cosine));
    if (pairs[i].sine >= 0) as_(i) = rail.mode(pairs[i].sine).displacement_amplitude, bs_(i) = signed_rotation(rail.mode(pairs[i].sine));
    k_(i) = m.wavenumber_per_m;
  }
  members_ = std::move(pairs);
  for (Eigen::ArrayXd* x : {&qc_, &qs_, &vc_, &vs_, &fc_, &fs_}) x->setZero(P);
  fold_.resize(sleepers_, 4);
  unfold_.resize(sleepers_, 2);
}

void FastRail::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  if (q.size() != modes_ || qdot.size() != modes_) {
    throw std::invalid_argument("FastRail::set_state: " + std::to_string(q.size()) + " coordinates for " + std::to_string(modes_) +
                                " modes");
  }
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Members& m = members_[i];
    qc_(i) = m.cosine >= 0 ? q(m.cosine) : 0.0;
    vc_(i) = m.cosine >= 0 ? qdot(m.cosine) : 0.0;
    qs_(i) = m.sine >= 0 ? q(m.sine) : 0.0;
    vs_(i) = m.sine >= 0 ? qdot(m.sine) : 0.0;
  }
}

void FastRail::state(Eigen::VectorXd& q, Eigen::VectorXd& qdot) const {
  q.resize(modes_);
  qdot.resize(modes_);
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Members& m = members_[i];
    if (m.cosine >= 0) q(m.cosine) = qc_(i), qdot(m.cosine) = vc_(i);
    if (m.sine >= 0) q(m.sine) = qs_(i), qdot(m.sine) = vs_(i);
  }
}

namespace {

template <bool kRotation, bool kAdvance, class Runs>
std::array<double, 6> sample_family(const Pairs& a, const Runs& runs, const double* cos_n,
                                    const double* sin_n, double* fold, int N) {
  Sums<4> s4;
  Sums<1> s1;
  for (const auto& r : runs) {
    for_segments(
        r.first, r.count, r.n0, N,
        [&](int i, int n, int p) { sample_lanes<4, kRotation, kAdvance>(a, i, cos_n + n, sin_n + n, fold + p, N, s4); },
        [&](int i, int n, int p) { sample_lanes<1, kRotation, kAdvance>(a, i, cos_n + n, sin_n + n, fold + p, N, s1); });
  }
  return {s4.dq.sum() + s1.dq(0), s4.dv.sum() + s1.dv(0), s4.ds.sum() + s1.ds(0),
          s4.rq.sum() + s1.rq(0), s4.rv.sum() + s1.rv(0), s4.rs.sum() + s1.rs(0)};
}

template <bool kRotation, bool kCorrect, class Runs>
void load_family(const Pairs& a, const Runs& runs, const double* cos_n, const double* sin_n,
                 const double* unfold, int N, double ld, double lr) {
  for (const auto& r : runs) {
    for_segments(
        r.first, r.count, r.n0, N,
        [&](int i, int n, int p) { load_lanes<4, kRotation, kCorrect>(a, i, cos_n + n, sin_n + n, unfold + p, N, ld, lr); },
        [&](int i, int n, int p) { load_lanes<1, kRotation, kCorrect>(a, i, cos_n + n, sin_n + n, unfold + p, N, ld, lr); });
  }
}

}  // namespace

track::RailMotion FastRail::sample(double x_m, bool advance, Eigen::MatrixXd& U, Eigen::MatrixXd& V) {
  sampler_.wavenumber_trig(x_m, trig_);
  const Pairs a{qq_.data(), qv_.data(), vq_.data(), vv_.data(), fq_.data(), fv_.data(), rq_.data(),
                rv_.data(), ac_.data(), as_.data(), bc_.data(), bs_.data(), k_.data(), qc_.data(),
                qs_.data(), vc_.data(), vs_.data(), fc_.data(), fs_.data()};
  track::RailMotion m;
  for (int f = 0; f < 3; ++f) {
    const Block& b = blocks_[f];
    const std::vector<Run>& runs = runs_[f];
    fold_.setZero();
    const bool rotation = b.rotation_row >= 0;
    using Kernel = std::array<double, 6> (*)(const Pairs&, const std::vector<Run>&, const double*, const double*, double*, int);
    const Kernel kernel = rotation ? (advance ? sample_family<true, true, std::vector<Run>> : sample_family<true, false, std::vector<Run>>)
                                   : (advance ? sample_family<false, true, std::vector<Run>> : sample_family<false, false, std::vector<Run>>);
    const std::array<double, 6> sums = kernel(a, runs, trig_.cos_n.data(), trig_.sin_n.data(), fold_.data(), sleepers_);
    supports_->fold_row(fold_.col(0).data(), fold_.col(1).data(), b.fold_row, U);
    supports_->fold_row(fold_.col(2).data(), fold_.col(3).data(), b.fold_row, V);
    m.axis(b.displacement_row) = sums[0];
    m.rate(b.displacement_row) = sums[1];
    m.slope(b.displacement_row) = sums[2];
    if (rotation) {
      m.axis(b.rotation_row) = sums[3];
      m.rate(b.rotation_row) = sums[4];
      m.slope(b.rotation_row) = sums[5];
    }
  }
  return m;
}

void FastRail::load(const track::AxisVector& rail_load, const Eigen::MatrixXd& F, bool correct) {
  const Pairs a{qq_.data(), qv_.data(), vq_.data(), vv_.data(), fq_.data(), fv_.data(), rq_.data(),
                rv_.data(), ac_.data(), as_.data(), bc_.data(), bs_.data(), k_.data(), qc_.data(),
                qs_.data(), vc_.data(), vs_.data(), fc_.data(), fs_.data()};
  for (int f = 0; f < 3; ++f) {
    const Block& b = blocks_[f];
    const std::vector<Run>& runs = runs_[f];
    supports_->unfold_row(F, b.fold_row, unfold_.col(0).data(), unfold_.col(1).data());
    const bool rotation = b.rotation_row >= 0;
    const double lr = rotation ? rail_load(b.rotation_row) : 0.0;
    using Kernel = void (*)(const Pairs&, const std::vector<Run>&, const double*, const double*, const double*, int, double, double);
    const Kernel kernel = rotation ? (correct ? load_family<true, true, std::vector<Run>> : load_family<true, false, std::vector<Run>>)
                                   : (correct ? load_family<false, true, std::vector<Run>> : load_family<false, false, std::vector<Run>>);
    kernel(a, runs, trig_.cos_n.data(), trig_.sin_n.data(), unfold_.data(), sleepers_, rail_load(b.displacement_row), lr);
  }
}

}  // namespace railvv::simulation
