#include "verification/wheelset_direct_solve.hpp"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <numbers>
#include <stdexcept>

#include "model/wheelset/harmonic_field.hpp"
#include "model/wheelset/modal_analysis.hpp"
#include "model/wheelset/mode_sampler.hpp"

namespace railvv::verification {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
using cd = std::complex<double>;

int sets_of(int n) { return n == 0 ? 1 : 2; }

// The splitting's sweeps (at most kMaxSweeps) run until an update is below kConverged of the
// solution, or while each is below kContractionLimit of the one before. When one is not, the
// update is either at rounding, below kRounding of the solution (the sweeps stall at 1e-15 to
// 3e-13 at the receptance case's frequencies), or it is not contracting (a factor of 0.5 or more
// leaves an update of that order of the solution): then the complex matrix is factorised. The
// result is taken only if the residual of the damped equations is within kResidual of the size of
// their terms: both this solve and the complex factorisation leave up to 8e-10 at 20 Hz (the
// rigid modes make K - w^2 M nearly singular there and the residual's own sum cancels), 3e-14
// away from it; an unpivoted LDL^T that broke down leaves orders more.
constexpr int kMaxSweeps = 60;
constexpr double kConverged = 1e-15;
constexpr double kRounding = 1e-9;
constexpr double kResidual = 1e-7;
constexpr double kContractionLimit = 0.5;

// The reduced column of each full dof that T maps one to one (T(row, col) = 1), -1 for the others.
std::vector<int> reduced_column_of(const SpMat& T) {
  std::vector<int> col(T.rows(), -1);
  for (int c = 0; c < T.outerSize(); ++c)
    for (SpMat::InnerIterator it(T, c); it; ++it)
      if (it.value() == 1.0) col[it.row()] = c;
  return col;
}

// Two reduced dofs that hold the two rigid motions of harmonic 0 (axial translation, spin) or 1
// (transverse translation, rotation about the transverse axis) and nothing more: a statically
// determinate support, so a self-equilibrated load meets no reaction.
std::array<int, 2> determinate_support(const wheelset::SectionMesh& mesh, const SpMat& T, int n) {
  const std::vector<int> col = reduced_column_of(T);
  int axis_lo = -1, axis_hi = -1, outermost = -1;
  for (int p = 0; p < static_cast<int>(mesh.nodes.size()); ++p) {
    const double y = mesh.nodes[p].x(), r = mesh.nodes[p].y();
    if (r <= 0.0) {
      if (axis_lo < 0 || y < mesh.nodes[axis_lo].x()) axis_lo = p;
      if (axis_hi < 0 || y > mesh.nodes[axis_hi].x()) axis_hi = p;
    }
    if (outermost < 0 || r > mesh.nodes[outermost].y()) outermost = p;
  }
  if (axis_lo < 0 || axis_lo == axis_hi)
    throw std::invalid_argument("direct harmonic solve: the section needs a solid axle (two nodes on the axis)");
  const std::array<int, 2> dofs = n == 0 ? std::array<int, 2>{col[3 * axis_lo + 2], col[3 * outermost + 1]}
                                         : std::array<int, 2>{col[3 * axis_lo], col[3 * axis_hi]};
  if (dofs[0] < 0 || dofs[1] < 0) throw std::logic_error("direct harmonic solve: support dof not in the reduced space");
  return dofs;
}

// The matrix that removes the reduced dofs `drop`: reduced = S kept.
SpMat selection_without(int size, const std::array<int, 2>& drop) {
  std::vector<Eigen::Triplet<double>> trip;
  int kept = 0;
  for (int i = 0; i < size; ++i)
    if (i != drop[0] && i != drop[1]) trip.emplace_back(i, kept++, 1.0);
  SpMat S(size, kept);
  S.setFromTriplets(trip.begin(), trip.end());
  return S;
}

}  // namespace

DirectHarmonicSolve::DirectHarmonicSolve(const wheelset::SectionMesh& mesh, const wheelset::Material& material,
                                         int highest_harmonic, double stiffness_damping_s, Route route)
    : mesh_(mesh), beta_(stiffness_damping_s), route_(route) {
  for (int n = 0; n <= highest_harmonic; ++n) {
    const wheelset::HarmonicMatrices full = wheelset::harmonic_matrices(mesh, material, n);
    Harmonic h;
    h.T = wheelset::axis_constraints(mesh, n);
    h.K = h.T.transpose() * full.K * h.T;
    h.M = h.T.transpose() * full.M * h.T;
    // K and M share one pattern (the element connectivity), so every frequency's matrix has it too.
    h.real_ldlt = std::make_unique<Harmonic::RealLDLT>();
    h.real_ldlt->analyzePattern(SpMat(h.K + h.M));
    harmonics_.push_back(std::move(h));
  }
}

Eigen::MatrixXd DirectHarmonicSolve::reduced_forces(int n, int s, const std::vector<MeridianForce>& forces) const {
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(3 * static_cast<Eigen::Index>(mesh_.nodes.size()),
                                               static_cast<Eigen::Index>(forces.size()));
  for (std::size_t k = 0; k < forces.size(); ++k) {
    const MeridianForce& f = forces[k];
    const wheelset::MeshLocation at = wheelset::locate(mesh_, f.y_m, f.r_m);
    const Eigen::Vector3d v = wheelset::angular_factor(n, s, f.theta_rad, 0).transpose() * f.direction;
    const auto& t = mesh_.triangles[at.element];
    for (int a = 0; a < 6; ++a) full.block<3, 1>(3 * t[a], k) += at.N(a) * v;
  }
  return harmonics_[n].T.transpose() * full;
}

std::optional<Eigen::MatrixXcd> DirectHarmonicSolve::split_solve(Harmonic& h, double w, const Eigen::MatrixXd& forces) const {
  const double wb = w * beta_;
  Harmonic::RealLDLT& ldlt = *h.real_ldlt;
  ldlt.factorize(SpMat(h.K - (w * w) * h.M));
  if (ldlt.info() != Eigen::Success) return std::nullopt;
  // a = x + i y: A x = f + wb K y, A y = -wb K x, each sweep using the other's latest.
  Eigen::MatrixXd x = ldlt.solve(forces), y = Eigen::MatrixXd::Zero(x.rows(), x.cols());
  double previous = std::numeric_limits<double>::infinity();
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    Eigen::MatrixXd y_next = ldlt.solve(-wb * (h.K * x));
    Eigen::MatrixXd x_next = ldlt.solve(forces + wb * (h.K * y_next));
    const double change = std::sqrt((x_next - x).squaredNorm() + (y_next - y).squaredNorm());
    const double size = std::sqrt(x_next.squaredNorm() + y_next.squaredNorm());
    x.swap(x_next);
    y.swap(y_next);
    if (change > kConverged * size && change <= kContractionLimit * previous) {
      previous = change;
      continue;
    }
    // Converged, or the update stopped shrinking: at rounding, or far from it (no contraction).
    if (!(change <= kRounding * size)) return std::nullopt;
    const Eigen::MatrixXd Kx = h.K * x, Ky = h.K * y, Mx = (w * w) * (h.M * x), My = (w * w) * (h.M * y);
    const Eigen::MatrixXd real_part = Kx - Mx - wb * Ky - forces, imaginary_part = Ky - My + wb * Kx;
    const double terms = Kx.norm() + Ky.norm() + Mx.norm() + My.norm() + forces.norm();
    if (!(std::sqrt(real_part.squaredNorm() + imaginary_part.squaredNorm()) <= kResidual * terms)) return std::nullopt;
    Eigen::MatrixXcd a(x.rows(), x.cols());
    a.real() = x;
    a.imag() = y;
    return a;
  }
  return std::nullopt;
}

Eigen::MatrixXcd DirectHarmonicSolve::solve(Harmonic& h, int n, double f_Hz, const Eigen::MatrixXd& forces) {
  const double w = 2.0 * std::numbers::pi * f_Hz;
  if (route_ == Route::split_damping) {
    if (std::optional<Eigen::MatrixXcd> a = split_solve(h, w, forces)) return *a;
  }
  ++complex_factorisations_;
  if (!h.complex_lu) {
    h.complex_lu = std::make_unique<Harmonic::ComplexLU>();
    h.complex_lu->analyzePattern(Eigen::SparseMatrix<cd>(h.K.cast<cd>() + h.M.cast<cd>()));
  }
  Harmonic::ComplexLU& lu = *h.complex_lu;
  lu.factorize(Eigen::SparseMatrix<cd>(cd(1.0, w * beta_) * h.K.cast<cd>() - cd(w * w) * h.M.cast<cd>()));
  if (lu.info() != Eigen::Success)
    throw std::runtime_error("direct harmonic solve: the factorisation of harmonic " + std::to_string(n) + " at " + std::to_string(f_Hz) +
                             " Hz failed (" + lu.lastErrorMessage() + ")");
  return lu.solve(forces.cast<cd>());
}

Eigen::MatrixXcd DirectHarmonicSolve::receptance(double f_Hz, const std::vector<MeridianForce>& loads,
                                                 const std::vector<MeridianForce>& probes) {
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(probes.size()), static_cast<Eigen::Index>(loads.size()));
  const Eigen::Index l = static_cast<Eigen::Index>(loads.size());
  for (int n = 0; n <= highest_harmonic(); ++n) {
    // Both sets' loads in one solve: they share the harmonic's matrices.
    Eigen::MatrixXd f(harmonics_[n].K.rows(), sets_of(n) * l);
    for (int s = 0; s < sets_of(n); ++s) f.middleCols(s * l, l) = reduced_forces(n, s, loads);
    const Eigen::MatrixXcd x = solve(harmonics_[n], n, f_Hz, f);
    for (int s = 0; s < sets_of(n); ++s) h += reduced_forces(n, s, probes).transpose().cast<cd>() * x.middleCols(s * l, l);
  }
  return h;
}

Eigen::MatrixXd DirectHarmonicSolve::elastic_static_flexibility(const std::vector<MeridianForce>& loads,
                                                                const std::vector<MeridianForce>& probes) const {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(probes.size()), static_cast<Eigen::Index>(loads.size()));
  for (int n = 0; n <= highest_harmonic(); ++n) {
    const Harmonic& H = harmonics_[n];
    for (int s = 0; s < sets_of(n); ++s) {
      Eigen::MatrixXd f = reduced_forces(n, s, loads);
      const Eigen::MatrixXd p = reduced_forces(n, s, probes);
      if (n >= 2) {
        const Eigen::SimplicialLDLT<SpMat> ldlt(H.K);
        if (ldlt.info() != Eigen::Success) throw std::runtime_error("direct harmonic solve: static factorisation failed");
        g += p.transpose() * ldlt.solve(f);
        continue;
      }
      // The rigid fields of this harmonic, mass-orthonormal, in reduced dofs (they satisfy the axis
      // constraints, and T maps reduced to full one to one on them).
      const Eigen::MatrixXd R_full = wheelset::rigid_fields(mesh_, n);
      Eigen::MatrixXd R(H.K.rows(), R_full.cols());
      const std::vector<int> col = reduced_column_of(H.T);
      for (int i = 0; i < static_cast<int>(col.size()); ++i)
        if (col[i] >= 0) R.row(col[i]) = R_full.row(i);
      for (int j = 0; j < R.cols(); ++j) {
        for (int i = 0; i < j; ++i) R.col(j) -= R.col(i).dot(H.M * R.col(j)) * R.col(i);
        R.col(j) /= std::sqrt(R.col(j).dot(H.M * R.col(j)));
      }
      f -= H.M * R * (R.transpose() * f);  // inertia relief: the load the rigid acceleration leaves
      const SpMat S = selection_without(static_cast<int>(H.K.rows()), determinate_support(mesh_, H.T, n));
      const Eigen::SimplicialLDLT<SpMat> ldlt(SpMat(S.transpose() * H.K * S));
      if (ldlt.info() != Eigen::Success) throw std::runtime_error("direct harmonic solve: supported factorisation failed");
      Eigen::MatrixXd u = S * ldlt.solve(S.transpose() * f);
      u -= R * (R.transpose() * (H.M * u));  // mass-orthogonal to the rigid motion
      g += p.transpose() * u;
    }
  }
  return g;
}

}  // namespace railvv::verification
