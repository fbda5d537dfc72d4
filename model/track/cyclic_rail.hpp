// One free rail with cyclic boundary conditions over its length L: a Timoshenko beam in vertical
// bending (w_z, psi_y) and lateral bending (w_y, psi_z), and St Venant torsion (psi_x), with its
// modes in closed form (Baeza & Ouyang 2011; Section 3 of the paper).
//
// For wavenumber k_n = 2 pi n / L the bending modes are
//     cosine parity:  w = A cos(k x),  theta = B sin(k x)
//     sine parity:    w = A sin(k x),  theta = -B cos(k x)
// where theta is the bending rotation (theta = w' for Euler-Bernoulli) and (A, B) solves
//     [kGA k^2, kGA k; kGA k, EI k^2 + kGA] (A, B) = omega^2 diag(rho A, rho I) (A, B),
// two branches per n (the second one, mostly rotation, cuts on at sqrt(kGA / rho I)). Torsion:
// psi_x = A cos / sin(k x), omega = k sqrt(GJ / rho Ip). Every mode with omega below the cut-off is
// kept (n = 0 included: the rigid translations and rotation have omega = 0), mass-normalised:
// integral over L of (rho A w^2 + rho I theta^2) or rho Ip psi_x^2 = 1.
//
// Rotations are components of the right-handed rotation vector in X_T Y_T Z_T:
//     vertical bending: psi_y = -theta_z,  lateral bending: psi_z = +theta_y.
// Mode shapes at x are the rows (w_y, w_z, psi_x, psi_y, psi_z) of RailAxis:
//
//   track::CyclicRail rail(section, 42.0, 8000.0, 0.01);
//   track::ModeShapes phi(rail.mode_count());
//   rail.shapes(x, phi);                    // phi.value: 5 x modes, phi.slope: d/dx
//   Eigen::Matrix<double, 5, 1> a = phi.value * q;   // axis displacements and rotations
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "model/track/rail_section.hpp"

namespace railvv::track {

enum class Family { lateral, vertical, torsion };  // w_y/psi_z, w_z/psi_y, psi_x
inline constexpr Family kFamilies[] = {Family::lateral, Family::vertical, Family::torsion};
const char* to_string(Family f);
inline constexpr int index_of(Family f) { return static_cast<int>(f); }

enum class Parity { cosine, sine };

// Rows of the rail-axis vector of eq. (33): (w_y, w_z, psi_x, psi_y, psi_z).
namespace RailAxis {
inline constexpr int wy = 0, wz = 1, psix = 2, psiy = 3, psiz = 4, size = 5;
}
using AxisVector = Eigen::Matrix<double, 5, 1>;
using AxisMatrix = Eigen::Matrix<double, 5, Eigen::Dynamic>;

struct RailMode {
  Family family = Family::vertical;
  int n = 0;       // wavenumber index, k = 2 pi n / L
  int branch = 0;  // 0: lower branch of the dispersion relation, 1: upper (bending only)
  Parity parity = Parity::cosine;
  double wavenumber_per_m = 0.0;
  double omega_rad_s = 0.0;
  double displacement_amplitude = 0.0;  // A: of w (bending) or psi_x (torsion)
  double rotation_amplitude = 0.0;      // B: of theta (bending); 0 for torsion

  bool rigid() const { return omega_rad_s == 0.0; }
};

// The shapes of every mode at one x: value (5 x modes) and slope d/dx (5 x modes).
struct ModeShapes {
  explicit ModeShapes(int modes) : value(5, modes), slope(5, modes) {}
  AxisMatrix value;
  AxisMatrix slope;
};

// The constants of one family: the Timoshenko (or torsion) operator in wavenumber form.
struct FamilyConstants {
  double stiffness_bending = 0.0;  // EI (bending) or GJ (torsion)
  double stiffness_shear = 0.0;    // kappa G A (bending); 0 for torsion
  double inertia_translation = 0.0;  // rho A (bending) or rho Ip (torsion)
  double inertia_rotation = 0.0;     // rho I (bending); 0 for torsion
};

class CyclicRail {
 public:
  CyclicRail(const RailSection& section, double length_m, double max_frequency_Hz,
             double modal_damping);

  double length_m() const { return length_m_; }
  double modal_damping() const { return modal_damping_; }
  int mode_count() const { return static_cast<int>(modes_.size()); }
  const std::vector<RailMode>& modes() const { return modes_; }
  const RailMode& mode(int r) const { return modes_[r]; }
  const FamilyConstants& constants(Family f) const { return constants_[index_of(f)]; }
  // Highest n kept in a family (any branch).
  int max_wavenumber_index(Family f) const { return max_n_[index_of(f)]; }
  const RailSection& section() const { return section_; }

  // Shapes (and slopes) of all modes at x (any real x; periodic in L).
  void shapes(double x, ModeShapes& out) const;
  // Axis displacements/rotations and their x-derivatives from modal coordinates.
  AxisVector axis(double x, const Eigen::VectorXd& q) const;

  // Residual flexibility (mode-acceleration correction) of the modes above the cut-off, per n:
  // res[n] = sum over dropped branches of A^2 / omega^2, for n up to
  // kResidualWavenumberFactor * (max_wavenumber_index + 1), where the tail is below 1 % of the
  // residual (the terms fall as 1/n^2). res[0] = 0: no n = 0 mode is above the cut-off.
  static constexpr int kResidualWavenumberFactor = 100;
  // order 1: A^2/omega^2 (static); order 2: A^2/omega^4, the omega^2 term of the expansion
  // 1/(omega_r^2 - omega^2) = 1/omega_r^2 + omega^2/omega_r^4 + ...
  std::vector<double> residual_coefficients(Family f, int order = 1) const;
  // The quasi-static compliance of the dropped modes between two points dx apart on the rail's
  // coordinate of family f (w_y, w_z or psi_x), e.g. the point compliance (dx = 0) in series with
  // a contact or a pad (m/N, or rad/Nm): the free ring's static flexibility without its rigid modes,
  // in closed form, less the kept modes' static part; exact (no truncated tail).
  double residual_compliance(Family f, double dx) const;
  // The free ring's static flexibility without its rigid modes (every n >= 1, closed form), between
  // two points dx apart: residual_compliance() is this less the kept modes' static part.
  double static_flexibility(Family f, double dx) const;
  double max_frequency_rad_s() const { return omega_max_; }

  // omega^2 of (branch) at wavenumber k: the closed-form eigenvalues the modes are built from.
  static Eigen::Vector2d bending_eigenvalues(const FamilyConstants& c, double k);

  std::string summary() const;

 private:
  void add_bending(Family f, double omega_max);
  void add_torsion(double omega_max);

  RailSection section_;
  double length_m_;
  double modal_damping_;
  double omega_max_ = 0.0;
  FamilyConstants constants_[3];
  int max_n_[3] = {0, 0, 0};
  std::vector<RailMode> modes_;
};

}  // namespace railvv::track
