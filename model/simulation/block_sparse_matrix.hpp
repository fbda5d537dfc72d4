// A dense matrix kept as its non-zero blocks between groups of rows and of columns, for the
// product y -= A x when most blocks vanish: the fast path's explicit part of eq. (26)
// (FastIntegrator), whose off-diagonal stiffness and damping couple a wheelset mode only to modes
// of its own circumferential harmonic n on tangent track, and to n +- 1, n +- 2 in a curve.
//
// Why: the dense 126 x 252 product streamed 254 kB per step, a tenth of a flexible fast step
// (`railvv perf --only 'fast-path/*'`). Grouped by (harmonic, set) the blocks that carry anything
// are 8 % of the matrix on the tangent and about 30 % in the curve.
//
// A block is dropped when every entry is at most zero_tolerance times the largest |entry| of
// the matrix. The default 1e-12 drops round-off only: eq. (26)'s integrals of two different
// harmonics over a revolution vanish exactly (the orthogonality of cos n theta, sin n theta), and
// what the quadrature leaves of them is below 1e-12 of the largest coupling, while the smallest
// physical coupling (the curve's n +- 2 terms of the track frame's rotation) is 3e-8 of it.
//
//   BlockSparseMatrix A(dense, row_group, col_group);   // group ids per row and per column
//   A.subtract_product(x, y);                           // y -= dense x
//   A.summary();                                        // blocks kept, share of the entries
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace railvv::simulation {

struct BlockSparseOptions {
  double zero_tolerance = 1e-12;  // of the largest |entry| (above: round-off of vanishing integrals)
};

class BlockSparseMatrix {
 public:
  // Throws std::invalid_argument when a group vector's size is not the matrix's rows / columns.
  BlockSparseMatrix(const Eigen::MatrixXd& dense, const std::vector<int>& row_group, const std::vector<int>& col_group,
                    const BlockSparseOptions& options = {});

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  // y -= A x (x of cols(), y of rows() entries; not aliased).
  void subtract_product(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const;
  // The blocks kept and the share of the matrix's entries they hold.
  std::string summary() const;

 private:
  // A group of rows and the columns of its non-vanishing blocks, side by side: one dense
  // panel per row group, so that the product is a few long dense products rather than many
  // small ones (the blocks are 4 to 22 modes wide).
  struct Panel {
    std::vector<Eigen::Index> rows, cols;  // indices into A
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values;  // rows.size() x cols.size()
  };
  Eigen::Index rows_, cols_, kept_entries_ = 0;
  int kept_blocks_ = 0;
  std::vector<Panel> panels_;
  // Scratch of the product: a panel's x entries and its result.
  mutable Eigen::VectorXd x_panel_, y_panel_;
};

}  // namespace railvv::simulation
