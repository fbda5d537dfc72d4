// Free-free modal analysis of the axisymmetric wheelset: one generalized eigenproblem per
// circumferential harmonic n = 0, 1, 2, ... (Spectra shift-invert on a sparse LDL^T factorisation,
// with a Sturm count so that every mode below the cut-off is found), the six rigid-body modes replaced
// by their exact fields, each mode labelled with n and a type.
//
//   ModalBasis basis = free_free_modes(section, mesh, material, {.max_frequency_Hz = 4300.0});
//   for (const Mode& m : basis.modes) ... m.frequency_Hz, m.n, m.type
//
// A mode is the 3D field Q_{n,s}(theta) a(r, y) (harmonic_field.hpp) of one meridian shape `a`;
// each shape with n >= 1 gives two modes (s = 0, 1), the same frequency, a quarter period apart.
// Modes are mass-normalised: int rho Phi^T Phi dv = 1.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/geometry/wheelset_section.hpp"
#include "model/io/input_error.hpp"
#include "model/wheelset/fe_assembly.hpp"
#include "model/wheelset/section_mesh.hpp"

namespace railvv::wheelset {

// A wheelset input that cannot give a modal model (names the deck key).
class WheelsetError : public InputError {
 public:
  using InputError::InputError;
};

struct ModalAnalysisOptions {
  double max_frequency_Hz = 4300.0;  // keep every mode below (wheelset.max_frequency_Hz)
  bool rigid_only = false;           // the rigid wheelset of Section 5 (wheelset.model = "rigid")
};

// One meridian mode shape of harmonic n.
struct HarmonicShape {
  int n = 0;
  bool rigid = false;
  double frequency_Hz = 0.0;         // 0 for the exact rigid fields
  double solver_frequency_Hz = 0.0;  // what the eigensolver gave (rigid: its near-zero value)
  std::string type;
  Eigen::VectorXd amplitude;         // (a_r, a_th, a_y) per mesh node
};

struct Mode {
  int shape = 0;  // index into ModalBasis::shapes
  int n = 0;
  int s = 0;      // 0: cosine set, 1: sine set (harmonic_field.hpp)
  double frequency_Hz = 0.0;
  std::string type;
  bool rigid = false;
};

struct ModalBasis {
  SectionMesh mesh;
  Material material;
  std::vector<HarmonicShape> shapes;
  std::vector<Mode> modes;  // ascending frequency; the rigid modes first
  int highest_harmonic = 0;

  int rigid_count() const;
  double first_elastic_Hz() const;  // 0 when rigid only
  std::string summary() const;
};

ModalBasis free_free_modes(const geometry::WheelsetSection& section, SectionMesh mesh,
                           const Material& material, const ModalAnalysisOptions& options);

// The exact rigid-body meridian fields of harmonic n (n = 0: axial translation, spin rotation;
// n = 1: vertical translation, rotation about X_T), not normalised, one per column.
Eigen::MatrixXd rigid_fields(const SectionMesh& mesh, int n);

// Regularity on the axis (r = 0) of harmonic n: n = 0: a_r = a_th = 0; n = 1: a_th = -a_r, a_y = 0 (a
// single-valued transverse displacement); n >= 2: all zero. Returns T with full dofs = T * reduced.
Eigen::SparseMatrix<double> axis_constraints(const SectionMesh& mesh, int n);

// The stiffness and mass of harmonic n on the full (unconstrained) node dofs.
struct HarmonicMatrices {
  Eigen::SparseMatrix<double> K, M;
};
HarmonicMatrices harmonic_matrices(const SectionMesh& mesh, const Material& material, int n);

}  // namespace railvv::wheelset
