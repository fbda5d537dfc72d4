#include "model/contact/conicity.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace railvv::contact {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double rolling_radius_difference(const ContactTable& table, int row) {
  const ContactTableRow& r = table.rows().at(row);
  const int o = geometry::index(geometry::Side::outer), i = geometry::index(geometry::Side::inner);
  return r.wheels[o].points[r.primary[o]].dR_m - r.wheels[i].points[r.primary[i]].dR_m;
}

double equivalent_conicity(const ContactTable& table, double amplitude) {
  std::vector<double> dr(table.rows().size());
  for (size_t k = 0; k < dr.size(); ++k) dr[k] = rolling_radius_difference(table, static_cast<int>(k));
  return equivalent_conicity(table.lateral_min_m(), table.options().lateral_step_m, dr,
                             table.options().layout.taping_half_distance_m(),
                             table.centred_rolling_radius_m(), amplitude);
}

double equivalent_conicity(double y0, double dy, const std::vector<double>& dr, double e,
                           double r0, double amplitude) {
  const int n = static_cast<int>(dr.size());
  if (n < 2 || !(amplitude > 0.0) || amplitude > y0 + dy * (n - 1) + 1e-12 || -amplitude < y0 - 1e-12) {
    throw std::domain_error("equivalent conicity: amplitude " + std::to_string(amplitude * 1e3) +
                            " mm outside the rolling-radius difference's range");
  }
  // Potential V(y) on the grid (trapezoid).
  std::vector<double> V(n, 0.0);
  for (int k = 1; k < n; ++k) V[k] = V[k - 1] + 0.5 * dy * (dr[k - 1] + dr[k]) / (2.0 * e * r0);
  auto potential = [&](double y) {
    const double u = (y - y0) / dy;
    const int k = std::min(std::max(static_cast<int>(u), 0), n - 2);
    const double t = u - k;
    return V[k] + t * (V[k + 1] - V[k]);
  };
  const double v0 = potential(0.0);
  const double vmax = potential(amplitude) - v0;
  // Quarter wavelength by the midpoint rule in theta.
  const int m = 4000;
  double quarter = 0.0;
  for (int j = 0; j < m; ++j) {
    const double th = (j + 0.5) * (0.5 * kPi / m);
    const double drop = vmax - (potential(amplitude * std::sin(th)) - v0);
    if (!(drop > 0.0)) {
      throw std::runtime_error("equivalent conicity: the rolling-radius difference does not "
                               "restore the wheelset at amplitude " +
                               std::to_string(amplitude * 1e3) + " mm");
    }
    quarter += amplitude * std::cos(th) / std::sqrt(2.0 * drop) * (0.5 * kPi / m);
  }
  const double wavelength = 4.0 * quarter;
  return e * r0 * std::pow(2.0 * kPi / wavelength, 2);
}

}  // namespace railvv::contact
