#include "model/simulation/contact_patches.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railvv::simulation {

NominalContactPatches::NominalContactPatches(const contact::ContactTable& table, geometry::Side wheel, double wheel_load_N) {
  const double scale = std::cbrt(wheel_load_N / table.options().reference_load_N);
  for (const contact::ContactTableRow& row : table.rows())
    for (const contact::ContactPoint& p : row.wheels[geometry::index(wheel)].points)
      if (p.active) samples_.push_back({p.y_wheel_m, {scale * p.a_ref_m, scale * p.b_ref_m}});
  if (samples_.empty()) throw std::invalid_argument("contact table: no active contact point for the contact patches");
  std::sort(samples_.begin(), samples_.end(), [](const Sample& l, const Sample& r) { return l.y_wheel_m < r.y_wheel_m; });
}

wheelset::ContactPatch NominalContactPatches::at(double y_wheel_m) const {
  const auto hi = std::lower_bound(samples_.begin(), samples_.end(), y_wheel_m,
                                   [](const Sample& s, double y) { return s.y_wheel_m < y; });
  if (hi == samples_.begin()) return hi->patch;
  if (hi == samples_.end()) return samples_.back().patch;
  const auto lo = hi - 1;
  return (y_wheel_m - lo->y_wheel_m <= hi->y_wheel_m - y_wheel_m) ? lo->patch : hi->patch;
}

wheelset::PatchAt NominalContactPatches::by_surface_y(geometry::Side wheel, double taping_half_distance_m) const {
  const double sigma = geometry::side_sign(wheel);
  return [self = *this, sigma, taping_half_distance_m](double y_m) { return self.at(sigma * y_m - taping_half_distance_m); };
}

}  // namespace railvv::simulation
