#include "model/wheelset/mode_sampler.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "model/simd/packets.hpp"
#include "model/wheelset/fe_assembly.hpp"
#include "model/wheelset/harmonic_field.hpp"

namespace railvv::wheelset {

ModeSampler::ModeSampler(const ModalBasis& basis) : basis_(basis) {}

MeshLocation locate(const SectionMesh& m, double y, double r) {
  const Eigen::Vector2d p(y, r);
  int best = -1;
  double best_min = -std::numeric_limits<double>::infinity(), bl1 = 0.0, bl2 = 0.0, best_dist = 0.0;
  for (std::size_t e = 0; e < m.triangles.size(); ++e) {
    const auto& t = m.triangles[e];
    const Eigen::Vector2d a = m.nodes[t[0]], b = m.nodes[t[1]], c = m.nodes[t[2]];
    Eigen::Matrix2d T;
    T.col(0) = a - c;
    T.col(1) = b - c;
    const Eigen::Vector2d l = T.inverse() * (p - c);
    const double lmin = std::min({l.x(), l.y(), 1.0 - l.x() - l.y()});
    if (lmin > best_min) {
      best_min = lmin;
      best = static_cast<int>(e);
      bl1 = l.x();
      bl2 = l.y();
      best_dist = -lmin * std::sqrt(std::abs(T.determinant()));
    }
    if (lmin >= 0.0) break;
  }
  if (best < 0 || (best_min < 0.0 && best_dist > 1e-6))
    throw std::out_of_range("wheelset: point (y = " + std::to_string(y) + " m, r = " + std::to_string(r) +
                            " m) is outside the wheelset section");
  return {best, t6_shape(bl1, bl2)};
}

Eigen::Matrix3Xd ModeSampler::shape_amplitudes(double y, double r) const {
  const MeshLocation at = locate(basis_.mesh, y, r);
  const auto& t = basis_.mesh.triangles[at.element];
  Eigen::Matrix3Xd out = Eigen::Matrix3Xd::Zero(3, basis_.shapes.size());
  for (std::size_t s = 0; s < basis_.shapes.size(); ++s)
    for (int a = 0; a < 6; ++a) out.col(s) += at.N(a) * basis_.shapes[s].amplitude.segment<3>(3 * t[a]);
  return out;
}

PointModes ModeSampler::at_meridian(double y, double r, double theta) const {
  const Eigen::Matrix3Xd a = shape_amplitudes(y, r);
  PointModes out;
  out.phi.resize(3, basis_.modes.size());
  out.L_phi.resize(3, basis_.modes.size());
  for (std::size_t i = 0; i < basis_.modes.size(); ++i) {
    const Mode& m = basis_.modes[i];
    out.phi.col(i) = angular_factor(m.n, m.s, theta, 0) * a.col(m.shape);
    out.L_phi.col(i) = angular_factor(m.n, m.s, theta, 1) * a.col(m.shape);
  }
  return out;
}

PointModes ModeSampler::at(const Eigen::Vector3d& u) const {
  const double r = std::hypot(u.x(), u.z());
  return at_meridian(u.y(), r, r > 0.0 ? std::atan2(u.x(), u.z()) : 0.0);
}

SurfaceModeTable::SurfaceModeTable(const ModalBasis& basis, const geometry::WheelsetSection& section,
                                   double y_from, double y_to, double step, double theta, const PatchAt& patch_at)
    : y0_(y_from), theta_(theta) {
  if (!(y_to > y_from) || !(step > 0.0)) throw std::invalid_argument("SurfaceModeTable: empty y range");
  const int n = static_cast<int>(std::ceil((y_to - y_from) / step - 1e-9)) + 1;
  step_ = (y_to - y_from) / (n - 1);
  const ModeSampler sampler(basis);
  for (int k = 0; k < n; ++k) {
    const double y = y_from + k * step_;
    ContactPatch patch;
    if (patch_at) patch = patch_at(y);
    const PointModes p = contact_modes(sampler, section, y, theta, patch_at ? &patch : nullptr);
    phi_.push_back(p.phi.transpose());
    L_phi_.push_back(p.L_phi.transpose());
  }
}

SurfaceModeTable::Stencil SurfaceModeTable::stencil(double y) const {
  const double x = (y - y0_) / step_;
  const int last = static_cast<int>(phi_.size()) - 1;
  if (!(x >= -1e-9 && x <= last + 1e-9))
    throw std::out_of_range("SurfaceModeTable: y = " + std::to_string(y) + " m outside [" + std::to_string(y_from()) +
                            ", " + std::to_string(y_to()) + "] m");
  const int k = std::clamp(static_cast<int>(std::floor(x)), 0, last - 1);
  return {k, x - k};
}

void SurfaceModeTable::shapes(double y, Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, 3>> phi) const {
  const auto [k, t] = stencil(y);
  phi = (1.0 - t) * phi_[k] + t * phi_[k + 1];
}

void SurfaceModeTable::evaluate(double y, Eigen::Ref<Eigen::Matrix3Xd> phi, Eigen::Ref<Eigen::Matrix3Xd> L_phi) const {
  const auto [k, t] = stencil(y);
  phi = ((1.0 - t) * phi_[k] + t * phi_[k + 1]).transpose();
  L_phi = ((1.0 - t) * L_phi_[k] + t * L_phi_[k + 1]).transpose();
}

namespace {

// The 18 sums of motion(): for each component c and both table rows a, b either side of y,
// sum_m Phi(m, c) q_m, sum_m Phi(m, c) qdot_m and sum_m L Phi(m, c) q_m (out[6 c + 0..5]: a q,
// b q, a qdot, b qdot, L a q, L b q), each in kLanes partial sums over the modes; compiled for the
// machine's widest vectors.
constexpr int kLanes = 8;
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void surface_sums(
    int n, const double* __restrict a, const double* __restrict b, const double* __restrict la, const double* __restrict lb,
    const double* __restrict q, const double* __restrict v, double* __restrict out) {
  for (int c = 0; c < 3; ++c) {
    const double *__restrict ac = a + n * c, *__restrict bc = b + n * c, *__restrict lac = la + n * c, *__restrict lbc = lb + n * c;
    double s[6][kLanes] = {};
    simd::for_each_in_packets<kLanes>(n, [&](int m, int l) RAILVV_ALWAYS_INLINE {
      s[0][l] += ac[m] * q[m];
      s[1][l] += bc[m] * q[m];
      s[2][l] += ac[m] * v[m];
      s[3][l] += bc[m] * v[m];
      s[4][l] += lac[m] * q[m];
      s[5][l] += lbc[m] * q[m];
    });
    for (int j = 0; j < 6; ++j) {
      double sum = 0.0;
      for (int l = 0; l < kLanes; ++l) sum += s[j][l];
      out[6 * c + j] = sum;
    }
  }
}

}  // namespace

SurfaceModeTable::Motion SurfaceModeTable::motion(double y, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const {
  const auto [k, t] = stencil(y);
  double s[18];
  surface_sums(static_cast<int>(q.size()), phi_[k].data(), phi_[k + 1].data(), L_phi_[k].data(), L_phi_[k + 1].data(), q.data(),
               qdot.data(), s);
  Motion m;
  for (int c = 0; c < 3; ++c) {
    const double* x = s + 6 * c;
    m.displacement(c) = (1.0 - t) * x[0] + t * x[1];
    m.rate(c) = (1.0 - t) * x[2] + t * x[3];
    m.convective(c) = (1.0 - t) * x[4] + t * x[5];
  }
  return m;
}

void SurfaceModeTable::add_generalised_force(double y, const Eigen::Vector3d& f, Eigen::VectorXd& Q) const {
  const auto [k, t] = stencil(y);
  const Eigen::Vector3d fa = (1.0 - t) * f, fb = t * f;
  Q.noalias() += phi_[k] * fa + phi_[k + 1] * fb;
}

}  // namespace railvv::wheelset
