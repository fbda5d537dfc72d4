#include "verification/wheelset_eigenfrequencies.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <complex>
#include <map>
#include <numbers>

namespace railvv::verification {

std::vector<Eigenfrequency> homogeneous_eigenfrequencies(const wheelset::ModalBasis& basis, const Eigen::MatrixXd& K,
                                                         const Eigen::MatrixXd& G) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const int n = static_cast<int>(K.rows());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -K;
  A.bottomRightCorner(n, n) = -G;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  std::vector<Eigenfrequency> out;
  for (int k = 0; k < 2 * n; ++k) {
    const std::complex<double> lambda = es.eigenvalues()(k);
    if (lambda.imag() <= kTwoPi * 1.0) continue;
    const Eigen::VectorXcd x = es.eigenvectors().col(k).head(n);
    std::map<int, double> p;
    for (int i = 0; i < n; ++i) p[basis.modes[i].shape] += std::norm(x(i));
    const auto best = std::max_element(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    out.push_back({lambda.imag() / kTwoPi, best->first});
  }
  return out;
}

}  // namespace railvv::verification
