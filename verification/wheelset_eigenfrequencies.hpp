// The damped natural frequencies of the wheelset's modal equation q'' + G q' + K q = 0 (eq. 26's
// homogeneous part in some frame motion), each with the meridian shape that dominates its
// eigenvector: the reference frequencies of the gyroscopic-splitting and receptance-splitting cases.
//
//   for (const Eigenfrequency& e : homogeneous_eigenfrequencies(ws.basis(), K, G)) ... e.f_Hz, e.shape
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/wheelset/modal_analysis.hpp"

namespace railvv::verification {

struct Eigenfrequency {
  double f_Hz;
  int shape;  // dominant meridian shape (index into ModalBasis::shapes) of the eigenvector
};

// The eigenvalues lambda of the first-order form with Im(lambda) > 2 pi rad/s (above 1 Hz), as
// f = Im(lambda) / 2 pi, in the eigensolver's order.
std::vector<Eigenfrequency> homogeneous_eigenfrequencies(const wheelset::ModalBasis& basis, const Eigen::MatrixXd& K,
                                                         const Eigen::MatrixXd& G);

}  // namespace railvv::verification
