// The reference of verification/wheelset/receptance-direct: the wheelset's receptance by a direct
// harmonic solve of its axisymmetric finite elements, without modes. A point force e F at the
// meridian point (y, r), angle theta, is expanded in the circumferential harmonics n = 0..N (both
// sets s = 0, 1 for n >= 1; harmonic_field.hpp): its generalised force on harmonic (n, s) is
// f = N(y, r)^T Q_{n,s}(theta)^T e on the element's nodes, and each harmonic is solved apart,
//     ((1 + i omega beta) K_n - omega^2 M_n) a = f,
// beta the stiffness-proportional damping (modally 2 zeta_i omega_i = beta omega_i^2). The
// response along e' at (y', r', theta') is the sum over the harmonics of e'^T Q(theta') N(y', r') a.
//
// The solve (Route::split_damping, the default) factorises the real part A = K_n - omega^2 M_n
// alone (Eigen::SimplicialLDLT: real and symmetric, a fraction of the complex LU's work) and takes the damping by the splitting a = A^-1 (f - i omega beta K_n a),
// iterated to rounding. It contracts by max_i omega beta omega_i^2 / |omega_i^2 - omega^2| per
// sweep, about 1e-2 at the case's test frequencies (omega beta ~ 1e-3, midway between
// resonances), so 1-5 sweeps. Where it does not contract (within about omega beta of a
// resonance), or its residual is not at rounding, the complex matrix is factorised instead
// (Eigen::SparseLU; Route::complex_factorisation takes it always), so the result is the direct
// solution either way; complex_factorisations() counts those.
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
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <complex>
#include <memory>
#include <optional>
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
  enum class Route { split_damping, complex_factorisation };
  DirectHarmonicSolve(const wheelset::SectionMesh& mesh, const wheelset::Material& material, int highest_harmonic,
                      double stiffness_damping_s, Route route = Route::split_damping);

  // Refactorises each harmonic's matrix in place (not const: one solver per thread).
  Eigen::MatrixXcd receptance(double f_Hz, const std::vector<MeridianForce>& loads,
                              const std::vector<MeridianForce>& probes);
  Eigen::MatrixXd elastic_static_flexibility(const std::vector<MeridianForce>& loads,
                                             const std::vector<MeridianForce>& probes) const;
  int highest_harmonic() const { return static_cast<int>(harmonics_.size()) - 1; }
  // The (harmonic, frequency) solves that took the complex factorisation so far.
  int complex_factorisations() const { return complex_factorisations_; }

 private:
  struct Harmonic {
    Eigen::SparseMatrix<double> K, M;  // reduced by the axis constraints
    Eigen::SparseMatrix<double> T;     // full dofs = T reduced
    // The factorisations, each's symbolic analysis done once, refactorised at each frequency: the
    // real part's on the split route, the complex matrix's where that does not hold (made then).
    using RealLDLT = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>>;
    using ComplexLU = Eigen::SparseLU<Eigen::SparseMatrix<std::complex<double>>, Eigen::COLAMDOrdering<int>>;
    std::unique_ptr<RealLDLT> real_ldlt;
    std::unique_ptr<ComplexLU> complex_lu;
  };
  // The solution of ((1 + i omega beta) K - omega^2 M) a = f for harmonic n (the splitting, or the
  // complex factorisation where it does not contract).
  Eigen::MatrixXcd solve(Harmonic& h, int n, double f_Hz, const Eigen::MatrixXd& forces);
  // The split route's solution at omega w, none where it does not contract or hold.
  std::optional<Eigen::MatrixXcd> split_solve(Harmonic& h, double w, const Eigen::MatrixXd& forces) const;
  // Columns T^T N^T Q_{n,s}(theta)^T e: the reduced generalised forces of unit forces (and the
  // probes' rows, transposed).
  Eigen::MatrixXd reduced_forces(int n, int s, const std::vector<MeridianForce>& forces) const;

  const wheelset::SectionMesh& mesh_;
  double beta_;
  Route route_;
  int complex_factorisations_ = 0;
  std::vector<Harmonic> harmonics_;
};

}  // namespace railvv::verification
