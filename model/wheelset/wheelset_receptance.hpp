// The receptance sweep of the wheelset at its contact points, what `railvv receptance` writes for
// `[receptance] structure = "wheelset"` (model/deck/receptance_deck.hpp reads the options):
//
//   WheelsetReceptanceOptions o;                    // outer tread, vertical, point, at rest
//   o.direction = ReceptanceAxis::both;
//   o.cross_direction = true;                       // the vertical-lateral terms too
//   ModalDynamics d = ModalDynamics::of(ws, motion);   // FrameMotion{} at rest
//   for (const WheelsetReceptanceRow& r : wheelset_receptance_curve(ws, d, o)) ...
//
// Contact point: on the running surface r(y) of the section at the bottom of the wheel (theta = pi,
// where the rail touches), at y = +-(rolling_circle_y_m + contact_y_m) for the outer (+Y_T) or inner
// wheel; contact_y_m is measured from the taping line towards the field side (the contact table's
// y_wheel). Directions: vertical = +Z_T (up, the way the rail pushes the wheel), lateral = +Y_T
// (towards the outside of the curve) on both wheels. A receptance is the displacement along the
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

#include "model/wheelset/modal_receptance.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace railvv::wheelset {

enum class ReceptanceAxis { vertical, lateral, both };
enum class WheelReceptanceResponse { point, cross_wheel };

struct WheelsetReceptanceOptions {
  int side = +1;                 // position: +1 "outer_tread", -1 "inner_tread"
  double contact_y_m = 0.0;      // from the taping line towards the field side
  ReceptanceAxis direction = ReceptanceAxis::vertical;
  WheelReceptanceResponse response = WheelReceptanceResponse::point;
  bool cross_direction = false;  // also the response along the other axis (vertical force, lateral response, ...)
  double f_min_Hz = 10.0;        // > 0: the free wheelset has rigid modes
  double f_max_Hz = 3000.0;
  int points = 500;              // logarithmically spaced, both ends included
  // wheelset.contact_shape = "patch": the Hertz ellipse at the contact on the wheel of side +1 / -1
  // (empty: the shapes at the point).
  std::function<ContactPatch(int side)> patch;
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
  std::optional<ContactPatch> patch;  // set: the shapes there are the mean over this ellipse
};
// Throws WheelsetError naming receptance.contact_y_m where the point is off the wheel's running
// surface (outside the outline's part above 0.9 R0 around the taping line).
TreadPoint tread_point(const WheelsetModel& wheelset, int side, double contact_y_m);

// e^T Phi at a tread point (theta = pi) for the unit vector e: 1 x modes (contact_modes: at the
// point, or over its patch).
Eigen::RowVectorXd tread_projection(const WheelsetModel& wheelset, const TreadPoint& p, const Eigen::Vector3d& e);

// The unit vector of an axis (vertical or lateral, not both).
Eigen::Vector3d axis_vector(ReceptanceAxis axis);

std::vector<WheelsetReceptanceRow> wheelset_receptance_curve(const WheelsetModel& wheelset, const ModalDynamics& dynamics,
                                                             const WheelsetReceptanceOptions& options);

}  // namespace railvv::wheelset
