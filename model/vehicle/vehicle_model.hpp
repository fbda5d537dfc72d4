// The equilibrium equations of the rigid vehicle in steady curving
// (docs/modelling.md#the-vehicles-steady-curving): seven rigid bodies (carbody, two bogie frames, four wheelsets), linear springs
// between them, and every wheel on its rail through the flexible model's own contact table and
// creep force model, so that the two models cannot differ in how a wheel touches its rail.
//
//   VehicleModel model(options, table, force_model, contact_options);
//   CurvingConditions c{speed_m_s, 1.0 / 1000.0, cant_rad};
//   VehicleModel::Unknowns x = model.tangent_start();
//   VehicleModel::Unknowns r;
//   model.residual(x.data(), c, r.data());
//   VehicleState s = model.state(x.data(), c);              // forces, creepages, seats
//
// Each body's displacements are taken in its own trajectory frame, the frame that follows the
// track centre line at the body's place along the curve (X_T forward, Y_T towards the outside,
// Z_T up in the canted track plane: model/geometry/frame.hpp). Two bodies d apart along the curve
// see each other's frames turned by d/R about Z_T and shifted by the arc (the versine d^2 / 2R): a
// spring between them is deflected by the curve itself, which is what steers the bogie.
//
// Unknowns, 41, scaled to order one (mm and mrad): per body x, y, z, roll, pitch, yaw, except that
// the carbody's x is held (a trailed car: the train hauls it; the force it takes is the curving
// resistance) and a wheelset's
//   z and roll are its approach beyond the contact table's rigid kinematics at its lateral y,
//   pitch is its spin creepage: it rolls at Omega = (V / R0)(1 + e), e in 1e-3, free on its journals.
// Residuals, 41: every body's force (kN) and moment about its centre of mass (kN m); the carbody's
// longitudinal force is left out with its x.
// Loads: gravity and the centrifugal force of the curve at each body's centre of mass (the
// trajectory frame's acceleration, wheelset::FrameMotion::steady_curve), the wheelsets' gyroscopic
// moment I Omega V/R about X_T; the springs carry the static weight at level tangent track with
// every body at its nominal height (their free lengths are taken so), and lever arms follow the
// bodies' rotations, so that gravity acting through a rolled body has its overturning moment.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "model/contact/contact_forces.hpp"
#include "model/contact/contact_options.hpp"
#include "model/contact/contact_table.hpp"
#include "model/vehicle/vehicle_options.hpp"

namespace railvv::vehicle {

inline constexpr int kBodies = 7;     // carbody, front bogie, rear bogie, wheelsets 1-4
inline constexpr int kWheelsets = 4;  // 1, 2 in the front bogie (1 leading), 3, 4 in the rear one
inline constexpr int kUnknowns = 41;  // VehicleModel's unknowns and residuals
int wheelset_body(int wheelset);      // the body index of wheelset 1..4

// The running condition the equilibrium is solved at (a continuation scales curvature and cant).
struct CurvingConditions {
  double speed_m_s = 0.0;
  double curvature_1_per_m = 0.0;  // 1/R, > 0 a curve to the right (frame.hpp); 0 tangent track
  double cant_angle_rad = 0.0;     // the track plane's roll, outer rail raised
};

// One wheel's steady contact.
struct WheelCurving {
  contact::WheelContactGeometry geometry;
  contact::WheelForces forces;           // vertical_N, lateral_N, longitudinal_N: the wheel on the rail
  int points_in_contact = 0;
  double largest_contact_angle_rad = 0.0;  // of the points in contact
  bool flange_contact = false;           // a point in contact above 0.9 rad (contact::classify)
  double y_over_q = 0.0;                 // the lateral force pushing the rail outwards over the vertical
  // Nadal's limit (tan g - mu) / (1 + mu tan g) at the flange's steepest angle on the table (the
  // criterion's reading in the standards: a point's own angle would put every unsaturated
  // single-point flange contact above its own limit).
  double nadal_limit = 0.0;
  double t_gamma_N = 0.0;                // sum over points of |Fx xi_x + Fy xi_y| (wear number)
  // Y/Q above Nadal's limit: the wheel would climb its rail. Not conditioned on flange_contact:
  // the table interpolates one slot across the flange root's jump to the flange (0.62 to 1.22 rad
  // between y = 6.25 and 6.30 mm on S1002 / UIC60), where a wheel is on its flange with an
  // interpolated angle below 0.9 rad; a tread contact never reaches the limit (about 1.2).
  bool climbs_flange() const { return y_over_q > nadal_limit; }
};

// What the primary suspension does to one wheelset, in the form the flexible model's boundary
// takes (docs/modelling.md#boundary-conditions-at-the-suspension-seats).
struct SeatLoads {
  std::array<double, 2> vertical_N{};        // on the wheelset, positive downwards, by geometry::index(Side)
  double lateral_N = 0.0;                    // on the wheelset, both seats, along +Y_T
  std::array<double, 2> bogie_longitudinal_m{};  // the bogie's seat points along X_T in the wheelset's frame
};

struct WheelsetCurving {
  double lateral_m = 0.0;          // the axle centre's lateral displacement (the table's y)
  double angle_of_attack_rad = 0.0;  // yaw, > 0 heading towards the outer rail
  double roll_rad = 0.0;
  double spin_creepage = 0.0;      // e of Omega = (V / R0)(1 + e)
  std::array<WheelCurving, 2> wheels{};  // by geometry::index(Side)
  SeatLoads seats;
};

struct BodyDisplacement {
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();  // x, y, z in the body's frame
  Eigen::Vector3d rotation_rad = Eigen::Vector3d::Zero();   // roll, pitch, yaw
};

struct VehicleState {
  std::array<BodyDisplacement, kBodies> bodies{};
  std::array<WheelsetCurving, kWheelsets> wheelsets{};
  double curving_resistance_N = 0.0;  // the longitudinal force the train exerts on the carbody
  std::array<double, kUnknowns> residual{};  // kN, kN m (VehicleModel's layout)
};

class VehicleModel {
 public:
  using Unknowns = std::array<double, kUnknowns>;
  // Where wheelset 1..4's lateral displacement (in mm) is in the unknowns.
  static int lateral_unknown(int wheelset) { return 6 * wheelset_body(wheelset); }

  VehicleModel(const VehicleOptions& options, const contact::ContactTable& table,
               const contact::ContactForceModel& forces, const contact::ContactOptions& contact);

  // The residual at unknowns x; false only where x is not finite. Beyond the contact table's
  // lateral range a wheel touches at the range's edge and a wall pushes it back.
  bool residual(const double* x, const CurvingConditions& c, double* r) const;
  // Everything the equilibrium computes at x (residual included).
  VehicleState state(const double* x, const CurvingConditions& c) const;
  // Level tangent track's equilibrium but for the contact approach: the wheels lowered by the
  // Hertz approach of their static load, every other unknown zero.
  Unknowns tangent_start() const;

  const contact::ContactTable& table() const { return *table_; }
  double gravity_m_s2() const { return 9.81; }

 private:
  struct Spring {
    int parent = 0, child = 0;
    double distance_m = 0.0;  // child's place along the track minus the parent's
    Eigen::Vector3d at_parent_m, at_child_m;  // the spring's point in each body's coordinates
    Eigen::Vector3d stiffness_N_per_m;
    Eigen::Vector3d preload_on_child_N;
  };
  struct Body {
    double mass_kg = 0.0;
    double cg_height_m = 0.0;
    double place_m = 0.0;  // along the track centre line from the carbody's centre
  };
  bool evaluate(const double* x, const CurvingConditions& c, VehicleState* out, double* r) const;

  VehicleOptions options_;
  const contact::ContactTable* table_;
  const contact::ContactForceModel* forces_;
  contact::ContactOptions contact_;
  std::array<Body, kBodies> bodies_{};
  std::vector<Spring> springs_;
  double axle_height_m_ = 0.0;  // the centred wheelset's axle above the rail tops (the table's)
  double nadal_limit_ = 0.0;    // at the steepest contact angle of the table's points
};

}  // namespace railvv::vehicle
