// The reference of verification/wheelset/receptance-direct: the wheelset's receptance by a direct
// harmonic solve of its axisymmetric finite elements, without modes. A point force e F at the
// meridian point (y, r), angle theta, is expanded in the circumferential harmonics n = 0..N (both
// sets s = 0, 1 for n >= 1; harmonic_field.hpp): its generalised force on harmonic (n, s) is
// f = N(y, r)^T Q_{n,s}(theta)^T e on the element's nodes, and each harmonic is solved apart,
//     ((1 + i omega beta) K_n - omega^2 M_n) a = f   (Eigen::SparseLU, complex),
// beta the stiffness-proportional damping (modally 2 zeta_i omega_i = beta omega_i^2). The
// response along e' at (y', r', theta') is the sum over the harmonics of e'^T Q(theta') N(y', r') a.
//
//   DirectHarmonicSolve direct(basis.mesh, basis.material, basis.highest_harmonic, beta);
//   Eigen::MatrixXcd H = direct.receptance(f_Hz, loads, probes);     // probes x loads, m/N
//   Eigen::MatrixXd G = direct.elastic_static_flexibility(loads, probes);  // m/N, rigid motion removed
//
// elastic_static_flexibility is the static flexibility of the free body with inertia relief: the
// load minus its rigid-body inertial part, solved on the stiffness with the rigid motion held by a
// statically determinate support, then made mass-orthogonal to the rigid fields. It equals
// sum_i phi_i(p) phi_i(q) / omega_i^2 over every elastic mode of the FE model in those harmonics.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <complex>
#include <memory>
#include <vector>

#include "model/wheelset/fe_assembly.hpp"
#include "model/wheelset/section_mesh.hpp"

namespace railvv::verification {

struct MeridianForce {
  double y_m = 0.0, r_m = 0.0, theta_rad = 0.0;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // Cartesian trajectory-frame components
};

class DirectHarmonicSolve {
 public:
  DirectHarmonicSolve(const wheelset::SectionMesh& mesh, const wheelset::Material& material, int highest_harmonic,
                      double stiffness_damping_s);

  // Refactorises each harmonic's matrix in place (not const: one solver per thread).
  Eigen::MatrixXcd receptance(double f_Hz, const std::vector<MeridianForce>& loads,
                              const std::vector<MeridianForce>& probes);
  Eigen::MatrixXd elastic_static_flexibility(const std::vector<MeridianForce>& loads,
                                             const std::vector<MeridianForce>& probes) const;
  int highest_harmonic() const { return static_cast<int>(harmonics_.size()) - 1; }

 private:
  struct Harmonic {
    Eigen::SparseMatrix<double> K, M;  // reduced by the axis constraints
    Eigen::SparseMatrix<double> T;     // full dofs = T reduced
    // The factorisation, its symbolic analysis done once, refactorised at each frequency.
    using LU = Eigen::SparseLU<Eigen::SparseMatrix<std::complex<double>>, Eigen::COLAMDOrdering<int>>;
    std::unique_ptr<LU> lu;
  };
  // Columns T^T N^T Q_{n,s}(theta)^T e: the reduced generalised forces of unit forces (and the
  // probes' rows, transposed).
  Eigen::MatrixXd reduced_forces(int n, int s, const std::vector<MeridianForce>& forces) const;

  const wheelset::SectionMesh& mesh_;
  double beta_;
  std::vector<Harmonic> harmonics_;
};

}  // namespace railvv::verification
