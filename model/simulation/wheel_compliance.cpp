#include "model/simulation/wheel_compliance.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace railvv::simulation {

namespace {

// sum_m r_m x_m y_m for the two ramps r = rq, rv, in kLanes partial sums over the modes;
// compiled for the machine's widest vectors (a plain loop: simd/packets.hpp says why).
constexpr int kLanes = 8;
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void weighted_dots(
    int n, const double* __restrict x, const double* __restrict y, const double* __restrict rq, const double* __restrict rv,
    double* __restrict q, double* __restrict v) {
  double sq[kLanes] = {}, sv[kLanes] = {};
  for (int m0 = 0; m0 < n; m0 += kLanes) {
    const int width = std::min(kLanes, n - m0);
    for (int l = 0; l < width; ++l) {
      const double xy = x[m0 + l] * y[m0 + l];
      sq[l] += rq[m0 + l] * xy;
      sv[l] += rv[m0 + l] * xy;
    }
  }
  double sum_q = 0.0, sum_v = 0.0;
  for (int l = 0; l < kLanes; ++l) sum_q += sq[l], sum_v += sv[l];
  *q = sum_q;
  *v = sum_v;
}

}  // namespace

WheelCompliance::WheelCompliance(std::array<const wheelset::SurfaceModeTable*, 2> tables, const Eigen::ArrayXd& position_ramp,
                                 const Eigen::ArrayXd& velocity_ramp)
    : tables_(tables), position_ramp_(position_ramp), velocity_ramp_(velocity_ramp) {
  const Eigen::Index modes = position_ramp.size();
  for (const wheelset::SurfaceModeTable* t : tables_) {
    if (velocity_ramp.size() != modes || t->row_shapes(0).rows() != modes) {
      throw std::invalid_argument("WheelCompliance: ramps of " + std::to_string(modes) + " and " +
                                  std::to_string(velocity_ramp.size()) + " modes for a surface table of " +
                                  std::to_string(t->row_shapes(0).rows()));
    }
  }
  R_.resize(modes, 12);
  for (Matrix12d& m : M_) m.setZero();
}

void WheelCompliance::update(const std::array<double, 2>& y_m) {
  std::array<wheelset::SurfaceModeTable::Stencil, 2> at;
  std::array<bool, 2> moved{};
  for (int w = 0; w < 2; ++w) {
    at[w] = tables_[w]->stencil(y_m[w]);
    moved[w] = at[w].row != rows_[w];
    if (!moved[w]) continue;
    rows_[w] = at[w].row;
    R_.middleCols<3>(6 * w) = tables_[w]->row_shapes(at[w].row);
    R_.middleCols<3>(6 * w + 3) = tables_[w]->row_shapes(at[w].row + 1);
  }
  // The products of a moved wheel's rows with all four rows (the others' are still valid).
  if (moved[0] || moved[1]) {
    const int n = static_cast<int>(R_.rows());
    for (int a = 0; a < 12; ++a) {
      for (int b = a; b < 12; ++b) {
        if (!moved[a / 6] && !moved[b / 6]) continue;
        double q = 0.0, v = 0.0;
        weighted_dots(n, R_.col(a).data(), R_.col(b).data(), position_ramp_.data(), velocity_ramp_.data(), &q, &v);
        M_[0](a, b) = M_[0](b, a) = q;
        M_[1](a, b) = M_[1](b, a) = v;
      }
    }
  }
  // G = S^T M S: block (w, u) = sum over the rows i of w and j of u of s_wi s_uj M_(wi, uj).
  for (int r = 0; r < 2; ++r) {
    for (int w = 0; w < 2; ++w) {
      const double sw[2] = {1.0 - at[w].weight, at[w].weight};
      for (int u = 0; u < 2; ++u) {
        const double su[2] = {1.0 - at[u].weight, at[u].weight};
        Eigen::Matrix3d block = Eigen::Matrix3d::Zero();
        for (int i = 0; i < 2; ++i) {
          for (int j = 0; j < 2; ++j) block += (sw[i] * su[j]) * M_[r].block<3, 3>(6 * w + 3 * i, 6 * u + 3 * j);
        }
        G_[r].block<3, 3>(3 * w, 3 * u) = block;
      }
    }
  }
}

}  // namespace railvv::simulation
