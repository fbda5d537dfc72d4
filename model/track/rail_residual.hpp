// The rails' residual flexibility in the time domain: the quasi-static compliance of the free-rail
// modes above the cut-off between the points where forces act on a rail, its support stations and
// its contact point (the static correction of the modal-acceleration method). The kept modes cannot
// carry the short-wavelength deflection under a point force (the Timoshenko rail's shear kink under
// a pad or the wheel); with it, the rail's static flexibility at those points is exact
// (docs/modelling.md#the-rails-residual-flexibility).
//
// Each family (w_y, w_z, psi_x) has one kernel g(dx), CyclicRail::residual_compliance: the
// displacement at x of a unit load at x - dx. In the station harmonics the stations' kernel is
// diagonal (a circulant: G~(p) per Bloch index, harmonic_compliance()), so the supports' forces and
// the residual they cause at the stations are solved together, per harmonic (BlochSupports' static
// compliance; both integrators). The rest is the last step's loads (RailLoads, kept with the
// track's state): the contact's load at the stations (add_contact_at_stations) and the supports'
// forces and the contact's load at the contact point (at_contact), added before the forces they
// move. In the reference path that lag's loop gain per step is about k g(0) for the Hertz spring
// (0.07 at 8 kHz), far from the 1 at which a lagged loop goes unstable; the fast path takes g(0) and
// the loop through the supports (support_loop) into its implicit contact solve.
//
// A point at x = j d + xi (bay d) sees the stations through weights that are the bay's tables
// C_p(xi), S_p(xi) turned by the phase 2 pi p j / N: a few hundred flops per point and rail.
//
//   track::RailResidual residual(track, supports);
//   track::BlochSupports with_residual(track, residual.harmonic_compliance());
//   Eigen::Vector3d u = residual.at_contact(side, x, loads);   // adds to the axis's (w_y, w_z, psi_x)
//   residual.add_contact_at_stations(side, loads, U.middleRows(3 * j, 3));  // station harmonics' rows
#pragma once

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "model/track/bloch_supports.hpp"
#include "model/track/rail_loads.hpp"
#include "model/track/track.hpp"

namespace railvv::track {

class RailResidual {
 public:
  // Tabulates the kernels of both rails (a grid of about 1 mm over each cyclic rail).
  RailResidual(const Track& track, const BlochSupports& harmonics);

  int sleepers() const { return N_; }
  // Loads of zero on every rail.
  RailLoads no_loads() const;
  // The kernel g(dx) of family f on side's rail, from its table (m/N or rad/(N m)).
  double compliance(Side side, Family f, double dx_m) const;
  // The residual displacement (w_y, w_z, psi_x) at the contact, at x on side's rail, under `loads`
  // with their contact load at x itself: the load moves with the contact, so that a load of the
  // last step acts where the contact is now, not where it was (the kernel has the shear kink at
  // dx = 0, which a lag in position would turn into an error of order v h).
  Eigen::Vector3d at_contact(Side side, double x_m, const RailLoads& loads) const;
  // G~(p) = sum over stations m of g(m d) cos(2 pi p m / N), the stations' kernel in harmonics, of
  // every station harmonic (9 x N, BlochSupports' rows and columns: the rails' rows 0..5, the
  // sleepers' rows zero): the stations' displacement per unit harmonic support force.
  Eigen::MatrixXd harmonic_compliance() const;
  // Adds the residual displacement at side's stations under the contact's load to `rows` (3 x N
  // station harmonics); the supports' own part is BlochSupports' static compliance.
  void add_contact_at_stations(Side side, const RailLoads& loads, Eigen::Ref<Eigen::MatrixXd> rows) const;
  // The contact's compliance through its rail's supports: the displacement at x under a unit
  // contact load (column f: family f) that the load's residual at the stations causes through the
  // supports' implicit step (BlochSupports::add_displacement_response, -M K). The same bay after
  // bay, so tabulated over one bay (the kernel's grid); the fast path's implicit contact carries it,
  // so that the contact and the pads it presses through the residual are solved together.
  using SupportLoop = std::vector<Eigen::Matrix3d>;
  SupportLoop support_loop(Side side, const BlochSupports& supports) const;
  Eigen::Matrix3d support_loop_at(Side side, double x_m, const SupportLoop& loop) const;
  // Station values (3 x N) to their harmonics and back, into preallocated outputs.
  void to_harmonics(const Eigen::Ref<const Eigen::MatrixXd>& stations, Eigen::Ref<Eigen::MatrixXd> harmonics) const;
  void to_stations(const Eigen::Ref<const Eigen::MatrixXd>& harmonics, Eigen::Ref<Eigen::MatrixXd> stations) const;

 private:
  struct Kernel {  // one family of one rail
    std::vector<double> g;  // g(i h), i = 0 .. M - 1 over one period (h = d / n_xi, M = N n_xi)
    Eigen::MatrixXd C, S;   // (n_xi + 1) x (N/2 + 1): C_p(xi_i), S_p(xi_i)
  };
  // Calls visit(column, p, w) for each station harmonic column: w = sum over stations m of
  // g(m d - x) W(m, column), for family f of side's rail.
  template <class Visit>
  void for_each_weight(Side side, int f, double x_m, Visit&& visit) const;

  int N_, half_, n_xi_;
  Eigen::MatrixXd W_;   // N x N: harmonic column at station i
  Eigen::VectorXd D_;   // W^T W
  std::array<double, 2> bay_m_{}, length_m_{}, step_m_{};
  std::array<std::array<Kernel, 3>, 2> kernels_;
};

}  // namespace railvv::track
