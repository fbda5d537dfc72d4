// Mode shapes and their convective derivative at points of the wheelset (eqs. 34-35, and the
// axle-box seats for Q_s):
//
//   ModeSampler sampler(basis);
//   PointModes p = sampler.at(u);             // Phi(u) and L Phi(u), 3 x modes, u in the trajectory frame
//   Eigen::Vector3d r_w = p.phi * q;          // eq. (34) without the out-of-round term
//   Eigen::Vector3d v_w = p.phi * qd + Omega * p.L_phi * q;   // eq. (35)
//
// `at` locates the point in the meridian mesh (a scan: set-up use). The coupled simulation's inner
// loop uses SurfaceModeTable: Phi and L Phi on a wheel's running surface, tabulated against the
// lateral position y at a fixed angle theta (the contact at the bottom, theta = pi), interpolated
// linearly: a few hundred multiply-adds per call. Its motion() and add_generalised_force() give
// the products of eqs. (34)-(35) and the contact's generalised force without forming Phi at y
// (one pass over the modes through the two table rows either side, vectorised over the modes).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/geometry/wheelset_section.hpp"
#include "model/wheelset/contact_patch.hpp"
#include "model/wheelset/modal_analysis.hpp"

namespace railvv::wheelset {

struct PointModes {
  Eigen::Matrix3Xd phi;    // 3 x modes: Phi(u)
  Eigen::Matrix3Xd L_phi;  // 3 x modes: L Phi(u) = dPhi/dtheta (Cartesian components)
};

// Where a meridian point (y, r) lies in the mesh: its element and the element's six shape functions
// there (a scan; throws std::out_of_range beyond 1e-6 m outside the section).
struct MeshLocation {
  int element = -1;
  Eigen::Matrix<double, 6, 1> N;
};
MeshLocation locate(const SectionMesh& mesh, double y_m, double r_m);

class ModeSampler {
 public:
  explicit ModeSampler(const ModalBasis& basis);  // keeps a reference to basis

  // Meridian amplitudes (a_r, a_th, a_y) of every shape at (y, r): 3 x shapes. Throws
  // std::out_of_range for a point outside the section (beyond a 1e-6 m tolerance).
  Eigen::Matrix3Xd shape_amplitudes(double y_m, double r_m) const;
  PointModes at_meridian(double y_m, double r_m, double theta_rad) const;
  PointModes at(const Eigen::Vector3d& u) const;
  // The primary suspension seat on the axle's centre line at axial position y (independent of theta).
  PointModes axle_box(double y_m) const { return at_meridian(y_m, 0.0, 0.0); }

 private:
  const ModalBasis& basis_;
};

// Phi and L Phi tabulated on the outer surface r(y) of the section (a wheel's tread and flange) for
// y in [y_from, y_to], at angle theta: at each row the shapes at a contact there (contact_modes),
// the point itself when patch_at is empty, else their mean over the ellipse patch_at(y).
class SurfaceModeTable {
 public:
  SurfaceModeTable(const ModalBasis& basis, const geometry::WheelsetSection& section, double y_from_m,
                   double y_to_m, double step_m, double theta_rad, const PatchAt& patch_at = {});
  // Linear interpolation in y; throws std::out_of_range outside [y_from, y_to].
  void evaluate(double y_m, Eigen::Ref<Eigen::Matrix3Xd> phi, Eigen::Ref<Eigen::Matrix3Xd> L_phi) const;
  // Phi(y) alone, modes x 3 (the table's own layout: no transpose), for a step's implicit contact.
  void shapes(double y_m, Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, 3>> phi) const;
  // Phi(y) q, Phi(y) qdot and L Phi(y) q, as evaluate() and the products give.
  struct Motion {
    Eigen::Vector3d displacement, rate, convective;
  };
  Motion motion(double y_m, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const;
  // Q += Phi(y)^T f.
  void add_generalised_force(double y_m, const Eigen::Vector3d& f, Eigen::VectorXd& Q) const;
  double y_from() const { return y0_; }
  double y_to() const { return y0_ + step_ * (static_cast<double>(phi_.size()) - 1); }
  double theta() const { return theta_; }

  // Where y falls in the table: Phi(y) = (1 - weight) Phi(row) + weight Phi(row + 1), the rows'
  // shapes row_shapes(), for products precomputed per pair of rows (the fast integrator's
  // WheelCompliance). Throws std::out_of_range outside [y_from, y_to].
  struct Stencil {
    int row = 0;
    double weight = 0.0;
  };
  Stencil stencil(double y_m) const;
  const Eigen::Matrix<double, Eigen::Dynamic, 3>& row_shapes(int row) const { return phi_[row]; }

 private:
  double y0_, step_, theta_;
  // Per table row, modes x 3 (a component's shapes contiguous, for the sums over the modes).
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>> phi_, L_phi_;
};

}  // namespace railvv::wheelset
