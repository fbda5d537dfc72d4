// The receptance sweep of the wheelset at its contact points, what `railvv receptance` writes for
// `[receptance] structure = "wheelset"` (model/deck/receptance_deck.hpp reads the options):
//
//   WheelsetReceptanceOptions o;                    // outer tread, vertical, point, at rest
//   o.direction = geometry::Direction::both;
//   o.cross_direction = true;                       // the vertical-lateral terms too
//   ModalDynamics d = ModalDynamics::of(ws, motion);   // FrameMotion{} at rest
//   for (const WheelsetReceptanceRow& r : wheelset_receptance_curve(ws, d, o)) ...
//
// Contact point: on the running surface r(y) of the section at the bottom of the wheel (theta = pi,
// where the rail touches), at y = side_sign(side) * (rolling_circle_y_m + contact_y_m) on the outer
// (+Y_T) or inner wheel; contact_y_m is measured from the taping line towards the field side (the
// contact table's y_wheel). Directions (geometry::Direction, the track's receptance's too):
// vertical = +Z_T (up, the way the rail pushes the wheel), lateral = +Y_T (towards the outside of
// the curve) on both wheels. A receptance is the displacement along the
// response direction per unit force along the force direction: a positive real part is motion along
// the force. The mode shapes are sampled exactly at the point (the coupled model's SurfaceModeTable
// interpolates them linearly over 0.5 mm of tread), or averaged over the contact's Hertz ellipse
// when `patch` is set (contact_modes, the coupled model's code path for contact_shape = "patch").
#pragma once

#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/geometry/direction.hpp"
#include "model/geometry/frame.hpp"
#include "model/parsing/name_table.hpp"
#include "model/wheelset/modal_receptance.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace railvv::wheelset {

// The loaded wheel's names ([receptance] position, the rows' `position`).
inline constexpr parsing::NameTable<geometry::Side, 2> kTreadPositionNames{
    {{geometry::Side::outer, "outer_tread"}, {geometry::Side::inner, "inner_tread"}}};

// Where the wheel's response is taken: at the load, or on the other wheel across the axle. Not the
// track's RailReceptanceResponse (model/track/receptance_curve.hpp), whose transfer (along the
// rail) a wheel has no counterpart of, and whose cross_rail is across the sleepers.
enum class WheelReceptanceResponse { point, cross_wheel };
inline constexpr parsing::NameTable<WheelReceptanceResponse, 2> kWheelReceptanceResponseNames{
    {{WheelReceptanceResponse::point, "point"}, {WheelReceptanceResponse::cross_wheel, "cross_wheel"}}};

struct WheelsetReceptanceOptions {
  geometry::Side side = geometry::Side::outer;  // the loaded wheel (position: kTreadPositionNames)
  double contact_y_m = 0.0;      // from the taping line towards the field side
  geometry::Direction direction = geometry::Direction::vertical;
  WheelReceptanceResponse response = WheelReceptanceResponse::point;
  bool cross_direction = false;  // also the response along the other axis (vertical force, lateral response, ...)
  double f_min_Hz = 10.0;        // > 0: the free wheelset has rigid modes
  double f_max_Hz = 3000.0;
  int points = 500;              // logarithmically spaced, both ends included
  // wheelset.contact_shape = "patch": the Hertz ellipse at the contact on that side's wheel (empty:
  // the shapes at the point).
  std::function<ContactPatch(geometry::Side side)> patch;
};

struct WheelsetReceptanceRow {
  double f_Hz = 0.0;
  std::string position;            // "outer_tread" | "inner_tread" (the loaded wheel)
  std::string direction;           // of the force: "vertical" | "lateral"
  std::string response;            // "point" | "cross_wheel"
  std::string response_direction;  // of the displacement: "vertical" | "lateral"
  std::complex<double> receptance_m_per_N;
};

// A point on a wheel's running surface at the bottom of the wheel, in meridian coordinates.
struct TreadPoint {
  double y_m = 0.0, r_m = 0.0;
  std::optional<ContactPatch> patch = std::nullopt;  // set: the shapes there are the mean over this ellipse
};
// Throws WheelsetError naming receptance.contact_y_m where the point is off the wheel's running
// surface (outside the outline's part above 0.9 R0 around the taping line).
TreadPoint tread_point(const WheelsetModel& wheelset, geometry::Side side, double contact_y_m);

// e^T Phi at a tread point (theta = pi) for the unit vector e: 1 x modes (contact_modes: at the
// point, or over its patch).
Eigen::RowVectorXd tread_projection(const WheelsetModel& wheelset, const TreadPoint& p, const Eigen::Vector3d& e);

std::vector<WheelsetReceptanceRow> wheelset_receptance_curve(const WheelsetModel& wheelset, const ModalDynamics& dynamics,
                                                             const WheelsetReceptanceOptions& options);

}  // namespace railvv::wheelset
