#include "model/wheelset/modal_analysis.hpp"

#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "model/io/computation_error.hpp"

namespace railvv::wheelset {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;


// (K - sigma M)^-1 x for Spectra, on a sparse LDL^T factorisation.
class ShiftInvert {
 public:
  using Scalar = double;
  ShiftInvert(const SpMat& K, const SpMat& M) : K_(K), M_(M) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    ldlt_.compute(K_ - sigma * M_);
    if (ldlt_.info() != Eigen::Success) {
      throw ComputationError("wheelset: the shift factorisation failed (a degenerate mesh: check the section file and "
                             "wheelset.element_size_m)");
    }
  }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, rows()) = ldlt_.solve(Eigen::Map<const Eigen::VectorXd>(x, rows()));
  }

 private:
  const SpMat& K_;
  const SpMat& M_;
  Eigen::SimplicialLDLT<SpMat> ldlt_;
};

// Number of eigenvalues of (K, M) below lambda (Sylvester's law of inertia on K - lambda M).
int sturm_count(const SpMat& K, const SpMat& M, double lambda) {
  Eigen::SimplicialLDLT<SpMat> ldlt(K - lambda * M);
  if (ldlt.info() != Eigen::Success) {
    throw ComputationError("wheelset: the Sturm count at " + std::to_string(std::sqrt(lambda) / kTwoPi) +
                           " Hz failed (a zero pivot: a mode at that frequency or a degenerate mesh); try another "
                           "wheelset.max_frequency_Hz or wheelset.element_size_m");
  }
  return static_cast<int>((ldlt.vectorD().array() < 0.0).count());
}

// A cut-off may keep at most half of a harmonic's finite-element modes: above that the eigenvalues
// are the mesh's rather than the wheelset's, and the eigensolver's basis grows to the size of the
// problem (Spectra refuses outright from n - 1 modes of n dofs, with a message about "nev").
int most_modes_of(int dofs) { return dofs / 2; }

// The error for a cut-off above that: the key, what this mesh allows in harmonic n (the frequency
// below which it has most_modes_of(dofs) modes, by bisection on the Sturm count) and the remedies.
WheelsetError cut_off_beyond_the_mesh(const geometry::WheelsetSection& section, const SectionMesh& mesh,
                                      const SpMat& K, const SpMat& M, int n, int count, double max_frequency_Hz) {
  const int dofs = static_cast<int>(K.rows()), allowed = most_modes_of(dofs);
  const auto count_below = [&](double f_Hz) { return sturm_count(K, M, std::pow(kTwoPi * f_Hz, 2)); };
  double hi = max_frequency_Hz, lo = 0.5 * max_frequency_Hz;
  while (count_below(lo) > allowed) {
    hi = lo;
    lo *= 0.5;
  }
  for (int i = 0; i < 30; ++i) {
    const double mid = std::sqrt(lo * hi);
    (count_below(mid) > allowed ? hi : lo) = mid;
  }
  std::ostringstream msg;
  msg.precision(3);
  msg << "wheelset.max_frequency_Hz = " << max_frequency_Hz << " Hz is beyond what the mesh of " << section.source
      << " resolves: its harmonic n = " << n << " has " << dofs << " degrees of freedom and " << count
      << " modes below the cut-off, more than the " << allowed << " (half) that a cut-off may keep, which this mesh "
      << "reaches at about " << lo << " Hz (" << mesh.summary() << "); lower wheelset.max_frequency_Hz (the paper "
      << "keeps modes to 4300 Hz) or refine the mesh (a smaller wheelset.element_size_m)";
  return WheelsetError(msg.str());
}

struct Eigenpairs {
  Eigen::VectorXd lambda;
  Eigen::MatrixXd vectors;  // reduced dofs, M-normalised
};

Eigenpairs lowest_eigenpairs(const SpMat& K, const SpMat& M, int count, double lambda_cut) {
  const int n = static_cast<int>(K.rows());
  const int ncv = std::min(n, std::max(2 * count + 1, count + 24));
  const double sigma = -1e-3 * lambda_cut;
  ShiftInvert op(K, M);
  Spectra::SparseSymMatProd<double> bop(M);
  Spectra::SymGEigsShiftSolver<ShiftInvert, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      solver(op, bop, count, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 2000, 1e-11);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw ComputationError("wheelset: the eigensolver did not converge (" + std::to_string(count) +
                           " modes); try another wheelset.element_size_m or a lower wheelset.max_frequency_Hz");
  Eigenpairs out;
  const Eigen::VectorXd lam = solver.eigenvalues();
  const Eigen::MatrixXd vec = solver.eigenvectors();
  std::vector<int> order(lam.size());
  for (int i = 0; i < lam.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lam(a) < lam(b); });
  out.lambda.resize(lam.size());
  out.vectors.resize(vec.rows(), lam.size());
  for (int i = 0; i < lam.size(); ++i) {
    out.lambda(i) = lam(order[i]);
    out.vectors.col(i) = vec.col(order[i]);
  }
  return out;
}

double signed_frequency_Hz(double lambda) {
  return (lambda < 0 ? -1.0 : 1.0) * std::sqrt(std::abs(lambda)) / kTwoPi;
}

// Where each element is: 0 axle (with the hubs), 1 wheel (web and rim), 2 disc or other collar.
std::vector<int> element_regions(const geometry::WheelsetSection& section, const SectionMesh& mesh) {
  const double r_max = section.max_radius_m();
  // A shaft-like section (no collar much larger than its middle) is all "axle".
  const double r_mid = section.outer_radius_at(0.5 * (section.min_y_m() + section.max_y_m()));
  const double r_axle = r_max < 1.5 * r_mid ? r_max : 0.35 * r_max;
  std::vector<double> ys;
  for (const auto& v : section.vertices)
    if (v.y() > 0.8 * r_max) ys.push_back(v.x());
  std::sort(ys.begin(), ys.end());
  std::vector<std::array<double, 2>> wheels;
  for (double y : ys) {
    if (wheels.empty() || y - wheels.back()[1] > 0.1 * r_max) wheels.push_back({y, y});
    wheels.back()[1] = y;
  }
  for (auto& w : wheels) {
    const double pad = 0.25 * (w[1] - w[0]);
    w[0] -= pad;
    w[1] += pad;
  }
  std::vector<int> region(mesh.triangles.size(), 0);
  for (std::size_t e = 0; e < mesh.triangles.size(); ++e) {
    const auto& t = mesh.triangles[e];
    const Eigen::Vector2d c = (mesh.nodes[t[0]] + mesh.nodes[t[1]] + mesh.nodes[t[2]]) / 3.0;
    if (c.y() <= r_axle) continue;
    region[e] = 2;
    for (const auto& w : wheels)
      if (c.x() >= w[0] && c.x() <= w[1]) region[e] = 1;
  }
  return region;
}

std::string classify(const SectionMesh& mesh, const std::vector<int>& region, const Material& material,
                     int n, const Eigen::VectorXd& a) {
  std::array<double, 3> strain{0, 0, 0};
  const auto se = element_energies(mesh, HarmonicStiffness(n, material), a);
  for (std::size_t e = 0; e < se.size(); ++e) strain[region[e]] += se[e];
  const int where = static_cast<int>(std::max_element(strain.begin(), strain.end()) - strain.begin());
  // Kinetic energy by component in that region.
  std::array<double, 3> kinetic{0, 0, 0};
  const MeridianMass mass(1.0);
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd ak(mesh.nodes.size());
    for (std::size_t p = 0; p < mesh.nodes.size(); ++p) ak(p) = a(3 * p + k);
    const auto ke = element_energies(mesh, mass, ak);
    for (std::size_t e = 0; e < ke.size(); ++e)
      if (region[e] == where) kinetic[k] += ke[e];
  }
  const double total = kinetic[0] + kinetic[1] + kinetic[2];
  const double fr = kinetic[0] / total, ft = kinetic[1] / total, fy = kinetic[2] / total;
  const std::string part = where == 1 ? "wheel" : "disc";
  if (n == 0 && ft > 0.5) return where == 0 ? "torsion" : part + " circumferential";
  if (where == 0) return n == 0 ? "axle axial" : (n == 1 ? "axle bending" : "axle");
  if (n == 0) return fy >= fr ? (where == 1 ? "umbrella" : "disc umbrella") : part + " radial";
  if (fy >= std::max(fr, ft)) return part + " axial";
  return fr >= ft ? part + " radial" : part + " circumferential";
}

// M-orthonormal columns (modified Gram-Schmidt).
void m_orthonormalise(Eigen::MatrixXd& X, const SpMat& M) {
  for (int j = 0; j < X.cols(); ++j) {
    for (int i = 0; i < j; ++i) X.col(j) -= X.col(i).dot(M * X.col(j)) * X.col(i);
    X.col(j) /= std::sqrt(X.col(j).dot(M * X.col(j)));
  }
}

}  // namespace

SpMat axis_constraints(const SectionMesh& mesh, int n) {
  std::vector<Eigen::Triplet<double>> trip;
  int col = 0;
  for (std::size_t p = 0; p < mesh.nodes.size(); ++p) {
    const int row = 3 * static_cast<int>(p);
    if (mesh.nodes[p].y() > 0.0) {
      for (int k = 0; k < 3; ++k) trip.emplace_back(row + k, col++, 1.0);
    } else if (n == 0) {
      trip.emplace_back(row + 2, col++, 1.0);
    } else if (n == 1) {
      trip.emplace_back(row, col, 1.0);
      trip.emplace_back(row + 1, col++, -1.0);
    }
  }
  SpMat T(3 * static_cast<int>(mesh.nodes.size()), col);
  T.setFromTriplets(trip.begin(), trip.end());
  return T;
}

Eigen::MatrixXd rigid_fields(const SectionMesh& mesh, int n) {
  const int N = static_cast<int>(mesh.nodes.size());
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(3 * N, n <= 1 ? 2 : 0);
  for (int p = 0; p < N && n <= 1; ++p) {
    const double y = mesh.nodes[p].x(), r = mesh.nodes[p].y();
    if (n == 0) {
      X(3 * p + 2, 0) = 1.0;  // translation along Y_T
      X(3 * p + 1, 1) = r;    // rotation about Y_T (spin)
    } else {
      X(3 * p, 0) = 1.0;  // s = 0: translation along Z_T (s = 1: along X_T)
      X(3 * p + 1, 0) = -1.0;
      X(3 * p, 1) = y;  // s = 0: rotation about X_T (s = 1: about Z_T, opposite sign)
      X(3 * p + 1, 1) = -y;
      X(3 * p + 2, 1) = -r;
    }
  }
  return X;
}

HarmonicMatrices harmonic_matrices(const SectionMesh& mesh, const Material& material, int n) {
  return {assemble(mesh, HarmonicStiffness(n, material)), assemble(mesh, HarmonicMass(n, material.density_kg_per_m3))};
}

int ModalBasis::rigid_count() const {
  return static_cast<int>(std::count_if(modes.begin(), modes.end(), [](const Mode& m) { return m.rigid; }));
}

double ModalBasis::first_elastic_Hz() const {
  for (const auto& m : modes)
    if (!m.rigid) return m.frequency_Hz;
  return 0.0;
}

std::string ModalBasis::summary() const {
  std::ostringstream s;
  s << modes.size() << " modes (" << rigid_count() << " rigid) from " << shapes.size()
    << " meridian shapes, harmonics 0.." << highest_harmonic << ", first elastic " << first_elastic_Hz()
    << " Hz; mesh " << mesh.summary();
  return s.str();
}

ModalBasis free_free_modes(const geometry::WheelsetSection& section, SectionMesh mesh, const Material& material,
                           const ModalAnalysisOptions& options) {
  ModalBasis basis;
  basis.mesh = std::move(mesh);
  basis.material = material;
  const SectionMesh& m = basis.mesh;
  const auto region = element_regions(section, m);
  const double lambda_cut = std::pow(kTwoPi * options.max_frequency_Hz, 2);
  int empty_in_a_row = 0;
  for (int n = 0; n < 200; ++n) {
    if (options.rigid_only && n >= 2) break;
    const HarmonicMatrices full = harmonic_matrices(m, material, n);
    const SpMat T = axis_constraints(m, n);
    const SpMat K = T.transpose() * full.K * T;
    const SpMat M = T.transpose() * full.M * T;
    const int rigid = n <= 1 ? 2 : 0;
    const int count = options.rigid_only ? 0 : sturm_count(K, M, lambda_cut);
    if (count > most_modes_of(static_cast<int>(K.rows()))) {
      throw cut_off_beyond_the_mesh(section, m, K, M, n, count, options.max_frequency_Hz);
    }
    if (!options.rigid_only && count <= rigid) {
      if (n >= 2 && ++empty_in_a_row == 2) break;
      if (count < rigid) throw std::logic_error("wheelset: fewer rigid modes than expected");
    } else {
      empty_in_a_row = 0;
    }
    Eigenpairs ep;
    if (count > 0) ep = lowest_eigenpairs(K, M, count, lambda_cut);
    Eigen::MatrixXd shapes = T * ep.vectors;  // full dofs
    if (rigid > 0) {
      Eigen::MatrixXd R = rigid_fields(m, n);
      m_orthonormalise(R, full.M);
      for (int j = 0; j < rigid; ++j) {
        HarmonicShape h;
        h.n = n;
        h.rigid = true;
        h.type = "rigid";
        h.solver_frequency_Hz = options.rigid_only ? 0.0 : signed_frequency_Hz(ep.lambda(j));
        h.amplitude = R.col(j);
        basis.shapes.push_back(std::move(h));
      }
      for (int j = rigid; j < count; ++j) {  // keep the elastic shapes exactly M-orthogonal to them
        Eigen::VectorXd a = shapes.col(j);
        for (int i = 0; i < rigid; ++i) a -= R.col(i).dot(full.M * a) * R.col(i);
        shapes.col(j) = a / std::sqrt(a.dot(full.M * a));
      }
    }
    for (int j = rigid; j < count; ++j) {
      HarmonicShape h;
      h.n = n;
      h.frequency_Hz = h.solver_frequency_Hz = signed_frequency_Hz(ep.lambda(j));
      h.amplitude = shapes.col(j);
      h.type = classify(m, region, material, n, h.amplitude);
      basis.shapes.push_back(std::move(h));
    }
    basis.highest_harmonic = n;
  }
  for (std::size_t i = 0; i < basis.shapes.size(); ++i) {
    const auto& h = basis.shapes[i];
    for (int s = 0; s < (h.n == 0 ? 1 : 2); ++s)
      basis.modes.push_back({static_cast<int>(i), h.n, s, h.frequency_Hz, h.type, h.rigid});
  }
  std::stable_sort(basis.modes.begin(), basis.modes.end(), [](const Mode& a, const Mode& b) {
    if (a.rigid != b.rigid) return a.rigid;
    return a.frequency_Hz < b.frequency_Hz;
  });
  if (!options.rigid_only && basis.rigid_count() == static_cast<int>(basis.modes.size()))
  {
    std::ostringstream msg;
    msg << "wheelset.max_frequency_Hz = " << options.max_frequency_Hz << " Hz is below the first elastic mode of "
        << section.source << ": no elastic mode kept (raise it, or use wheelset.model = \"rigid\")";
    throw WheelsetError(msg.str());
  }
  return basis;
}

}  // namespace railvv::wheelset
