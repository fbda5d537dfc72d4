// The pre-tabulated multi-Hertzian contact table (Piotrowski & Chollet 2005; layout as in Braghin
// et al. 2006): for each wheelset lateral displacement y relative to the track (rigid kinematics
// give the roll and height), for each wheel, up to three potential contact points (local minima of
// the wheel-rail gap) with their contact angle, rolling-radius variation, curvatures, undeformed
// distance delta (0 at the geometric point, > 0 elsewhere), positions on wheel and rail, and the
// load-independent parts of Hertz (ellipse ratio, C of N = C p^1.5) and Kalker (C11, C22, C23).
//
// Potential points keep their slot from one y to the next (branches of local minima are tracked),
// so that interpolation in y never mixes two different points. A slot interpolates between two
// rows only where it is active in both.
//
//   ContactTable table = ContactTable::build(options);          // 481 positions by default
//   WheelContactGeometry g;
//   table.interpolate(Side::outer, y_m, g);                    // no allocation
//   for (int i = 0; i < g.count; ++i) if (g.points[i].active) ...
//
// Conventions (frame.hpp): y > 0 towards the outer rail; gamma > 0 when the contact normal on the
// rail leans towards the track centre (tread and flange contacts); dR relative to the rolling
// radius of the centred wheelset, so dR(0) = 0 for a symmetric pair.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "model/contact/contact_options.hpp"
#include "model/contact/kalker.hpp"
#include "model/geometry/frame.hpp"
#include "model/geometry/wheel_rail_pair.hpp"

namespace railvv::contact {

inline constexpr int kMaxContactPoints = 3;

enum class PointKind { tread, flange_root, flange };
const char* to_string(PointKind kind);
// The label of a point by its contact angle: tread below 0.1 rad, flange above 0.9 rad.
PointKind classify(double gamma_rad);

// One potential contact point. Interpolable fields are doubles (see kFields in the .cpp).
struct ContactPoint {
  bool active = false;
  PointKind kind = PointKind::tread;
  double gamma_rad = 0.0;        // contact angle
  double dR_m = 0.0;             // rolling radius minus the centred rolling radius
  double delta_m = 0.0;          // undeformed distance along the normal
  double y_wheel_m = 0.0;        // wheel profile coordinate (from the taping line, to the field)
  double y_rail_m = 0.0;         // rail profile coordinate from the rail's top (to the field)
  double eta_m = 0.0;            // distance of the point from the track centre line (side-local)
  double rolling_radius_m = 0.0; // wheel radius at the point
  double wheel_transverse_curvature = 0.0;    // 1/m, > 0 convex
  double rail_transverse_curvature = 0.0;     // 1/m, > 0 convex
  double wheel_longitudinal_curvature = 0.0;  // 1/m, cos(profile angle) / radius
  double hertz_C = 0.0;          // N = C p^1.5, N/m^1.5
  double a_ref_m = 0.0;          // semi-axes at the reference load (scale with (N/N_ref)^(1/3))
  double b_ref_m = 0.0;
  double approach_ref_m = 0.0;   // penetration at the reference load
  double c11 = 0.0, c22 = 0.0, c23 = 0.0;  // Kalker at a/b and nu
};

// The slopes along the table's lateral coordinate y of the two fields the Hertz energy
// 2/5 C p^(5/2) of a point depends on besides its penetration (piecewise constant in y: the table
// interpolates linearly). They give the lateral force that makes the table's contact conservative
// (contact::table_slope_force_N).
struct PointSlopes {
  double delta = 0.0;    // d(delta)/dy, m/m
  double hertz_C = 0.0;  // dC/dy, N/m^1.5 per m
};

struct WheelContactGeometry {
  std::array<ContactPoint, kMaxContactPoints> points{};
  std::array<PointSlopes, kMaxContactPoints> slopes{};  // zero where a point is not active
  // sin and cos of each active point's gamma_rad, taken once (a step uses each point's directions
  // a dozen times: contact_forces.hpp's normal_into_rail and lateral_tangent).
  std::array<double, kMaxContactPoints> sin_gamma{}, cos_gamma{};
  int count = kMaxContactPoints;
};

// The primary (geometric) point: the active point with the least undeformed distance delta;
// -1 when no point is active.
int primary_point(const WheelContactGeometry& g);

struct ContactTableRow {
  double y_m = 0.0;
  double roll_rad = 0.0;   // wheelset roll (about X_T) that keeps both wheels in contact
  double centre_height_m = 0.0;  // wheelset axle height above the rail tops
  std::array<WheelContactGeometry, 2> wheels{};  // by index(Side)
  std::array<int, 2> primary{};  // slot of the geometric contact point (delta = 0)
};

class ContactTable {
 public:
  static ContactTable build(const ContactOptions& options);
  // With profiles given (tests, cases).
  static ContactTable build(const ContactOptions& options, geometry::Profile wheel,
                            geometry::Profile rail);

  void interpolate(geometry::Side wheel, double y_m, WheelContactGeometry& out) const;
  // As interpolate(), and besides its points those active in only one of the two rows around y,
  // each with that row's geometry and a weight that fades it linearly over the interval (1 at its
  // row, 0 at the other); weight 1 for interpolate()'s points, 0 for inactive slots. A caller
  // that scales each point's force by its weight sees a contact force continuous in y where a
  // potential point appears or vanishes (interpolate() drops such a point over the whole interval,
  // and the force steps at the row). Its slopes are blended between the midpoints of neighbouring
  // intervals, so that table_slope_force_N is continuous too. The steady curving of the vehicle
  // uses it (model/vehicle/vehicle_model.hpp).
  void interpolate_fading(geometry::Side wheel, double y_m, WheelContactGeometry& out,
                          std::array<double, kMaxContactPoints>& weight) const;
  // Interpolated wheelset roll and axle height above the rail tops at which both wheels touch:
  // the rigid kinematics of the contact at lateral displacement y.
  double roll(double y_m) const;
  double centre_height(double y_m) const;

  const std::vector<ContactTableRow>& rows() const { return rows_; }
  const geometry::WheelRailPair& pair() const { return *pair_; }
  const ContactOptions& options() const { return options_; }
  double centred_rolling_radius_m() const { return centred_radius_; }
  double lateral_min_m() const { return y0_; }
  double lateral_max_m() const { return y0_ + dy_ * (static_cast<int>(rows_.size()) - 1); }
  // Minima found beyond the three slots and left out (0 for S1002/UIC60).
  int dropped_points() const { return dropped_; }
  std::string summary() const;

 private:
  ContactOptions options_;
  std::shared_ptr<const geometry::WheelRailPair> pair_;
  std::vector<ContactTableRow> rows_;
  double y0_ = 0.0, dy_ = 0.0, inv_dy_ = 0.0, centred_radius_ = 0.0;
  int dropped_ = 0;
};

// The wheel and rail profiles that options name (built-in or file).
geometry::Profile load_wheel_profile(const ContactOptions& options);
geometry::Profile load_rail_profile(const ContactOptions& options);

}  // namespace railvv::contact
