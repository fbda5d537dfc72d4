#include "model/simulation/block_sparse_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "model/simd/packets.hpp"

namespace railvv::simulation {

namespace {

// Indices sorted by group (stable), and where each group starts and ends in that order.
struct Grouping {
  std::vector<Eigen::Index> order;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> ranges;  // [begin, end) per group, in order
};

Grouping group(const std::vector<int>& ids) {
  Grouping g;
  g.order.resize(ids.size());
  std::iota(g.order.begin(), g.order.end(), Eigen::Index{0});
  std::stable_sort(g.order.begin(), g.order.end(), [&](Eigen::Index a, Eigen::Index b) { return ids[a] < ids[b]; });
  for (std::size_t i = 0; i < g.order.size(); ++i) {
    if (i == 0 || ids[g.order[i]] != ids[g.order[i - 1]]) g.ranges.push_back({static_cast<Eigen::Index>(i), 0});
    g.ranges.back().second = static_cast<Eigen::Index>(i + 1);
  }
  return g;
}

// y -= A x, A rows x cols row-major: a panel is a few rows (one group, 4 to 22 modes) by many
// columns (every coupled group's), so its rows are long dot products, each in kLanes partial sums;
// compiled for the machine's widest vectors.
constexpr int kLanes = 8;
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void subtract_dense(int rows, int cols,
                                                                                                  const double* __restrict A,
                                                                                                  const double* __restrict x,
                                                                                                  double* __restrict y) {
  for (int i = 0; i < rows; ++i) {
    const double* __restrict a = A + static_cast<std::ptrdiff_t>(cols) * i;
    double sums[kLanes] = {};
    simd::for_each_in_packets<kLanes>(cols, [&](int j, int lane) RAILVV_ALWAYS_INLINE { sums[lane] += a[j] * x[j]; });
    double total = 0.0;
    for (double v : sums) total += v;
    y[i] -= total;
  }
}

}  // namespace

BlockSparseMatrix::BlockSparseMatrix(const Eigen::MatrixXd& dense, const std::vector<int>& row_group, const std::vector<int>& col_group,
                                     const BlockSparseOptions& options)
    : rows_(dense.rows()), cols_(dense.cols()) {
  if (static_cast<Eigen::Index>(row_group.size()) != rows_ || static_cast<Eigen::Index>(col_group.size()) != cols_) {
    throw std::invalid_argument("BlockSparseMatrix: " + std::to_string(row_group.size()) + " row and " + std::to_string(col_group.size()) +
                                " column groups for a " + std::to_string(rows_) + " x " + std::to_string(cols_) + " matrix");
  }
  const Grouping r = group(row_group), c = group(col_group);
  const double threshold = options.zero_tolerance * (dense.size() > 0 ? dense.cwiseAbs().maxCoeff() : 0.0);
  Eigen::Index widest = 0, tallest = 0;
  for (const auto& [r0, r1] : r.ranges) {
    Panel p;
    p.rows.assign(r.order.begin() + r0, r.order.begin() + r1);
    for (const auto& [c0, c1] : c.ranges) {
      bool carries = false;
      for (Eigen::Index j = c0; j < c1 && !carries; ++j) {
        for (Eigen::Index i : p.rows) carries = carries || std::abs(dense(i, c.order[j])) > threshold;
      }
      if (!carries) continue;
      ++kept_blocks_;
      p.cols.insert(p.cols.end(), c.order.begin() + c0, c.order.begin() + c1);
    }
    if (p.cols.empty()) continue;
    p.values.resize(static_cast<Eigen::Index>(p.rows.size()), static_cast<Eigen::Index>(p.cols.size()));
    for (std::size_t j = 0; j < p.cols.size(); ++j) {
      for (std::size_t i = 0; i < p.rows.size(); ++i) p.values(i, j) = dense(p.rows[i], p.cols[j]);
    }
    kept_entries_ += p.values.size();
    widest = std::max(widest, p.values.cols());
    tallest = std::max(tallest, p.values.rows());
    panels_.push_back(std::move(p));
  }
  x_panel_.resize(widest);
  y_panel_.resize(tallest);
}

void BlockSparseMatrix::subtract_product(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const {
  for (const Panel& p : panels_) {
    const Eigen::Index m = p.values.rows(), n = p.values.cols();
    for (Eigen::Index j = 0; j < n; ++j) x_panel_(j) = x(p.cols[j]);
    y_panel_.head(m).setZero();
    subtract_dense(static_cast<int>(m), static_cast<int>(n), p.values.data(), x_panel_.data(), y_panel_.data());
    for (Eigen::Index i = 0; i < m; ++i) y(p.rows[i]) += y_panel_(i);
  }
}

std::string BlockSparseMatrix::summary() const {
  std::ostringstream s;
  s << kept_blocks_ << " blocks kept in " << panels_.size() << " row panels, "
    << 100.0 * kept_entries_ / std::max<Eigen::Index>(1, rows_ * cols_) << " % of the " << rows_ << " x " << cols_ << " entries";
  return s.str();
}

}  // namespace railvv::simulation
