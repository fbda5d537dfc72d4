// The volume integrals of eq. (26) (the element integrals of eqs. 13, 15-25 projected on the modes),
// all through ONE loop in which only the integrand varies:
//
//     int_vol rho X_i^T M (O Y_j) dv,   M a constant 3x3 matrix, O in {1, L, L^2, r d/dr}
//
// for two sets of harmonic fields X, Y (the modes; or the position field u and the unit vectors,
// for the vectors c, U, H, N, G). With w = Q(theta) a(r, y) (harmonic_field.hpp) the integral splits
// into an angular kernel, integral over theta of Q_i^T M Q_j^(k) (exact: a trigonometric polynomial
// summed by the trapezoidal rule on enough points), contracted with meridian Gram matrices
// int rho r a_i,alpha b_j,beta dA assembled from the mesh (fe_assembly.hpp). This is the paper's
// Phi_FE^T (sum_e X^e) Phi_FE with the element matrices integrated over theta exactly.
//
//   ModalIntegrator integ(basis.mesh, rho, modes, modes);
//   Eigen::MatrixXd V = integ.integrate({Eigen::Matrix3d::Identity(), Operator::L});   // eq. (14)
//
// L = sum_i u~_i d/du_i is d/dtheta; sum_ij u~_i u~_j d2/du_i du_j = L^2 + r d/dr and
// sum_{i=1,3} u_i d/du_i = r d/dr (docs/modelling.md#terms-of-eq-26), so A = L^2 + radial,
// C = radial.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "model/wheelset/section_mesh.hpp"

namespace railvv::wheelset {

enum class Operator { identity, L, L2, radial };

// Harmonic fields on the mesh: field j is Q_{n_j, s_j}(theta) a(r, y) with a = amplitude.col(column[j])
// (the two sets s = 0, 1 of a shape share one amplitude column).
struct FieldSet {
  std::vector<int> n;
  std::vector<int> s;
  std::vector<int> column;
  Eigen::MatrixXd amplitude;  // 3 * nodes x columns, (a_r, a_th, a_y) per node
  int size() const { return static_cast<int>(n.size()); }
};

// The trajectory-frame position u and the unit vectors e_1, e_2, e_3 as harmonic fields (exact in
// the quadratic basis): {u} and {e_1, e_2, e_3}.
FieldSet position_field(const SectionMesh& mesh);
FieldSet unit_vector_fields(const SectionMesh& mesh);

struct EulerianIntegrand {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  Operator op = Operator::identity;
};

class ModalIntegrator {
 public:
  ModalIntegrator(const SectionMesh& mesh, double density, FieldSet X, FieldSet Y);
  // (X.size() x Y.size()): int rho X_i^T M (O Y_j) dv.
  Eigen::MatrixXd integrate(const EulerianIntegrand& f) const;

 private:
  FieldSet X_, Y_;
  std::array<Eigen::MatrixXd, 9> gram_;         // rho r a_i,alpha a_j,beta
  std::array<Eigen::MatrixXd, 9> gram_radial_;  // rho r a_i,alpha (r d/dr a_j,beta)
};

// d^k/dth^k-weighted angular kernel int_0^2pi Q_i^T M Q_j^(k) dth (exposed for tests).
Eigen::Matrix3d angular_kernel(int ni, int si, const Eigen::Matrix3d& M, int nj, int sj, int k);

// The skew matrix a~ with a~ b = a x b.
Eigen::Matrix3d skew(const Eigen::Vector3d& a);

}  // namespace railvv::wheelset
