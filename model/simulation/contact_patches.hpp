// The Hertz ellipses that `[wheelset] contact_shape = "patch"` averages the wheel's mode shapes over
// (model/wheelset/contact_patch.hpp): the contact table's semi-axes at a nominal wheel load, by
// position on the wheel.
//
//   NominalContactPatches patches(table, Side::outer, 0.5 * axle_load_N);
//   ContactPatch p = patches.at(y_wheel_m);        // the table's contact point nearest y_wheel
//   wheelset::PatchAt f = patches.by_surface_y(Side::outer, taping_half_distance_m);
//
// Why a nominal load and not the current one: the shapes enter every step through SurfaceModeTable
// rows, tabulated once. Averaging at the current load would need the 12 quadrature nodes' shapes
// at every contact in every step (12 table look-ups and 3 x modes sums each, or a table with the
// load as a second dimension). The semi-axes scale as N^(1/3): a +-20 % load swing moves them by
// 6-7 %, and for a shape varying as cos(k x) the Hertz mean departs from the point value by
// (k a)^2 / 10, so the current load would change an already small correction by about 13 % of it.
// The nominal load is the static wheel load, half of wheelset.axle_load_N; where two points share a
// wheel's load each still gets the whole (their semi-axes are at most 26 % too large).
#pragma once

#include <vector>

#include "model/contact/contact_table.hpp"
#include "model/wheelset/contact_patch.hpp"

namespace railvv::simulation {

class NominalContactPatches {
 public:
  NominalContactPatches(const contact::ContactTable& table, geometry::Side wheel, double wheel_load_N);
  // The ellipse of the table's contact point (any row, any slot) nearest y_wheel, the profile
  // coordinate from the taping line towards the field side.
  wheelset::ContactPatch at(double y_wheel_m) const;
  // The same by the section's lateral coordinate y = sigma (taping_half_distance + y_wheel).
  wheelset::PatchAt by_surface_y(geometry::Side wheel, double taping_half_distance_m) const;

 private:
  struct Sample {
    double y_wheel_m;
    wheelset::ContactPatch patch;
  };
  std::vector<Sample> samples_;  // sorted by y_wheel
};

}  // namespace railvv::simulation
