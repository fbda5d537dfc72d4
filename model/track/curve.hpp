// The curve the wheelset negotiates, and the one convention for the two sides of the track.
//
//   track::Curve curve;                 // tangent track, no cant
//   curve.radius_m = 1000.0;            // [curve] radius_m; absent = tangent
//   curve.cant_m = 0.150;
//   double f = curve.rail_length_factor(track::Side::outer, 0.753);   // (R + s) / R
//
// Frame (trajectory frame X_T Y_T Z_T of the paper, rotated by the cant): X_T forward, Z_T up and
// Y_T positive towards the OUTSIDE of the curve, so that the outer rail lies at y = +s and the inner
// rail at y = -s. On tangent track "outer" and "inner" are just names for the +Y and -Y rails.
// Every part names the rails/wheels by geometry::Side and uses side_sign() for +-1.
#pragma once

#include <optional>

#include "model/geometry/frame.hpp"

namespace railvv::track {

// The rails are named by the sides of model/geometry/frame.hpp (geometry::index, geometry::name).
using geometry::kSides;
using geometry::Side;
using geometry::side_sign;

struct Curve {
  std::optional<double> radius_m;  // radius of the track centre line; empty: tangent track
  double cant_m = 0.0;             // cant (superelevation) of the outer rail

  bool tangent() const { return !radius_m.has_value(); }
  // Length of the rail at lateral offset side_sign*s per unit length of the centre line:
  // (R + s)/R on the outer rail, (R - s)/R on the inner one, 1 on tangent track.
  double rail_length_factor(Side side, double half_distance_m) const {
    return tangent() ? 1.0 : (*radius_m + side_sign(side) * half_distance_m) / *radius_m;
  }
};

}  // namespace railvv::track
