#include "model/simulation/scenario.hpp"

#include <cmath>
#include <sstream>

namespace railvv::simulation {

double Scenario::cant_angle_rad() const {
  return std::asin(curve.cant_m / (2.0 * contact.layout.taping_half_distance_m()));
}

bool Scenario::paper_running_condition() const {
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); };
  return !curve.tangent() && near(*curve.radius_m, 1000.0) && near(curve.cant_m, 0.150) && near(run.speed_m_s, 150.0 / 3.6);
}

BoundaryConditions Scenario::resolved_boundary(double wheelset_mass_kg) const {
  constexpr double g = 9.81;
  BoundaryConditions b = boundary;
  const double per_seat = 0.5 * (wheelset.axle_load_N - wheelset_mass_kg * g);
  if (!b.outer_vertical_N) b.outer_vertical_N = per_seat;
  if (!b.inner_vertical_N) b.inner_vertical_N = per_seat;
  return b;
}

std::string Scenario::summary() const {
  std::ostringstream s;
  s << "run: " << run.summary() << "\n"
    << "curve: " << (curve.tangent() ? std::string("tangent") : "R " + std::to_string(*curve.radius_m) + " m")
    << ", cant " << curve.cant_m << " m\n"
    << "wheelset: " << wheelset.summary() << "\n"
    << suspension.summary() << "\n"
    << boundary.summary() << "\n"
    << vehicle.summary() << "\n"
    << "track: " << track.summary() << "\n"
    << "contact: " << contact.summary() << "\n"
    << "excitation: " << excitation.summary() << "\n";
  return s.str();
}

}  // namespace railvv::simulation
