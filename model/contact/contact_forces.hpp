// The inner-loop contact evaluation of the coupled simulation (paper Section 4.2): for one wheel,
// from the table's interpolated potential points and the wheel-rail relative motion, the
// penetrations (eq. 38), Hertz normal forces (eq. 39), creepages (eqs. 40-41, spin included),
// creep forces (Shen-Hedrick-Elkins or FASTSIM), and their sum in the trajectory frame.
// Nothing allocates (it runs inside every time step; `railvv perf --only 'contact/*'` times it).
//
//   ContactTable table = ContactTable::build(options);
//   ContactForceModel model(options);
//   RunningConditions run{V, table.centred_rolling_radius_m(), 1.0 / R_curve,
//                         options.layout.taping_half_distance_m()};
//   PenetrationState pen;                                 // one per wheel, kept between steps
//   WheelContactGeometry g;  WheelInput in;  WheelForces f;
//   table.interpolate(Side::outer, y_rel, g);
//   pen.update(g, relative_displacement);                 // eq. (38), or reset(...) at start
//   for (int i = 0; i < kMaxContactPoints; ++i) in.points[i].penetration_m = pen.penetration(i);
//   model.evaluate(Side::outer, g, in, run, f);          // f.vertical_N, f.lateral_N, ...
//   WheelForceDerivatives d;
//   model.derivatives(Side::outer, g, in, run, f, d);    // d[i]: point i's force in its inputs
//
// Directions of point i on a wheel of side sign sigma (frame.hpp), trajectory frame:
//   normal into the rail  n = (0,  sigma sin(gamma), -cos(gamma))   (eq. 38's n_i)
//   lateral tangent       t = (0,  cos(gamma),  sigma sin(gamma))   (eq. 41's t_i)
//   longitudinal          l = (1, 0, 0)                              (eq. 40's l_i)
// Creepages of the wheel relative to the rail:
//   xi_x = l.dv/V - dR/R0 + sigma s kappa          (kappa = 1/R of the curve, s = half distance
//   xi_y = t.dv/V - psi cos(gamma)                  between running circles, psi the yaw angle
//   phi  = dw_n/V - sigma sin(gamma)/R0 - kappa cos(gamma)   of attack about +Z_T)
// dv: the vibration part of the wheel-minus-rail material velocity at the point (eqs. 35, 37),
// dw_n: the vibration part of their relative angular velocity about -n. The rolling and curving
// parts are the other terms.
#pragma once

#include <array>

#include <Eigen/Core>

#include "model/contact/contact_options.hpp"
#include "model/contact/contact_table.hpp"
#include "model/contact/creep_force.hpp"

namespace railvv::contact {

struct RunningConditions {
  double speed_m_s = 0.0;
  double rolling_radius_m = 0.46;        // R0: spin V/R0 and dR/R0
  double curvature_1_per_m = 0.0;        // 1/R, 0 on tangent track (curve turns right, frame.hpp)
  double half_running_distance_m = 0.75; // s of eq. (40)
};

struct PointInput {
  double penetration_m = 0.0;                               // p of eq. (38)
  Eigen::Vector3d relative_velocity_m_s = Eigen::Vector3d::Zero();  // dv, trajectory frame
  double relative_spin_rad_s = 0.0;                         // dw_n
};

struct WheelInput {
  double angle_of_attack_rad = 0.0;  // psi (sigma_j of eq. 41), positive about +Z_T
  std::array<PointInput, kMaxContactPoints> points{};
};

struct PointForce {
  bool in_contact = false;
  double normal_N = 0.0;
  double a_m = 0.0, b_m = 0.0;
  Creepage creepage;
  CreepForce creep;                                    // on the wheel, contact frame
  Eigen::Vector3d on_wheel_N = Eigen::Vector3d::Zero();  // trajectory frame
};

struct WheelForces {
  std::array<PointForce, kMaxContactPoints> points{};
  Eigen::Vector3d on_wheel_N = Eigen::Vector3d::Zero();  // sum, trajectory frame (for eq. 26's Q_c)
  // The force the wheel exerts on the rail (docs/conventions.md#reported-contact-forces).
  double vertical_N = 0.0;      // positive downwards
  double lateral_N = 0.0;       // positive along +Y_T, towards the outside of the curve
  double longitudinal_N = 0.0;  // positive along +X_T, the direction of travel
};

// The derivatives of a point's force on the wheel (PointForce::on_wheel_N, trajectory frame) in
// the three inputs its motion enters the force through: the penetration, and the relative
// velocity along l (x) and along the lateral tangent t.
struct PointForceDerivatives {
  Eigen::Vector3d penetration_N_per_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d longitudinal_velocity_N_s_per_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d lateral_velocity_N_s_per_m = Eigen::Vector3d::Zero();
};
using WheelForceDerivatives = std::array<PointForceDerivatives, kMaxContactPoints>;

// Unit vectors of a point (see the header comment): at a contact angle, or of point i of an
// interpolated geometry (from its sin_gamma, cos_gamma).
Eigen::Vector3d normal_into_rail(geometry::Side wheel, double gamma_rad);
Eigen::Vector3d lateral_tangent(geometry::Side wheel, double gamma_rad);
Eigen::Vector3d normal_into_rail(geometry::Side wheel, const WheelContactGeometry& g, int i);
Eigen::Vector3d lateral_tangent(geometry::Side wheel, const WheelContactGeometry& g, int i);

class ContactForceModel {
 public:
  explicit ContactForceModel(const ContactOptions& options);
  void evaluate(geometry::Side wheel, const WheelContactGeometry& geometry, const WheelInput& in,
                const RunningConditions& run, WheelForces& out) const;
  // evaluate()'s derivatives at `in`, `forces` being evaluate()'s result there; zero for the points
  // not in contact. Shen-Hedrick-Elkins in closed form (Hertz N ~ p^1.5, the ellipse's a, b ~
  // N^(1/3), ShenHedrickElkinsTangent); FASTSIM, whose traction march has no closed-form
  // derivative, by forward differences (steps 1e-8 m of penetration, 1e-5 m/s of velocity: small
  // against a 0.1 mm penetration and a 1e-3 creepage at 40 m/s, well above the force's round-off).
  void derivatives(geometry::Side wheel, const WheelContactGeometry& geometry, const WheelInput& in,
                   const RunningConditions& run, const WheelForces& forces, WheelForceDerivatives& out) const;

 private:
  double shear_modulus_Pa_, friction_, reference_load_N_;
  CreepLaw law_;
  Fastsim fastsim_;
};

// The lateral force on the wheel along +Y_T (the table's y) that makes the table's Hertz energy a
// potential in y: -d/dy of sum_i 2/5 C_i(y) p_i^(5/2), where each p_i moves by -d(delta_i) on fixed
// material (eq. 38), i.e. sum_i N_i d(delta_i)/dy - 2/5 dC_i/dy p_i^(5/2) over the points in contact
// (`forces` evaluated from `in` and `g`). Applied along y (the wheel at its taping line, the rail at
// its head), it does the work that the table's delta and C changes add to the Hertz energy; no
// other force does ([contact] penetration = "material_points": docs/modelling.md#incremental-penetration).
double table_slope_force_N(const WheelContactGeometry& g, const WheelInput& in, const WheelForces& forces);

// The incremental penetration of eq. (38) for the points of one wheel:
//   p(t) = p(t - dt) + n^T (d(r_w - r_r)) - d(delta),
// with n the normal at the mean contact angle of the step (the midpoint rule), so that the sum
// of the increments converges to the integral of n . d(r_w - r_r) at second order in dt.
// A point that becomes active starts at the wheel's current approach minus its delta (the
// approach of a point is p + delta, common to all points of a rigid wheel).
class PenetrationState {
 public:
  using Displacements = std::array<Eigen::Vector3d, kMaxContactPoints>;

  // Every active point at approach_m - delta; `relative_displacement` is r_w - r_r at each point.
  void reset(geometry::Side wheel, const WheelContactGeometry& g,
             const Displacements& relative_displacement, double approach_m);
  // Eq. (38). `previous_at_these_points` empty: the increment from the last update's own
  // relative displacements (PenetrationIncrement::paper); given: from those, the previous step's
  // deformation taken at this step's points (PenetrationIncrement::material_points).
  void update(geometry::Side wheel, const WheelContactGeometry& g,
              const Displacements& relative_displacement,
              const Displacements* previous_at_these_points = nullptr);
  double penetration(int i) const { return active_[i] ? p_[i] : 0.0; }

 private:
  std::array<bool, kMaxContactPoints> active_{};
  std::array<double, kMaxContactPoints> p_{}, delta_{}, gamma_{};
  Displacements r_{};
};

}  // namespace railvv::contact
