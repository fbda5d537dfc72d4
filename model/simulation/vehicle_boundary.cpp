#include "model/simulation/vehicle_boundary.hpp"

#include <sstream>

#include "model/io/computation_error.hpp"

namespace railvv::simulation {

using geometry::Side;

namespace {

std::string running_condition(const Scenario& s) {
  std::ostringstream o;
  o << (s.deck_name.empty() ? std::string("the scenario") : s.deck_name) << ": [curve] radius_m = "
    << (s.curve.tangent() ? std::string("absent (tangent)") : std::to_string(*s.curve.radius_m)) << ", cant_m = " << s.curve.cant_m
    << ", [run] speed " << s.run.speed_m_s * 3.6 << " km/h, [contact] friction " << s.contact.friction;
  return o.str();
}

}  // namespace

vehicle::CurvingConditions curving_conditions(const Scenario& s) {
  return {s.run.speed_m_s, s.curve.tangent() ? 0.0 : 1.0 / *s.curve.radius_m, s.cant_angle_rad()};
}

VehicleBoundary vehicle_boundary(const Scenario& s, const contact::ContactTable& table, const contact::ContactForceModel& forces) {
  const vehicle::VehicleModel model(s.vehicle, table, forces, s.contact);
  VehicleBoundary out;
  try {
    out.curving = vehicle::solve_steady_curving(model, curving_conditions(s));
  } catch (const vehicle::CurvingError& e) {
    const char* advice = e.kind() == vehicle::CurvingError::Kind::wheel_lift
                             ? "a cant excess or deficiency this large unloads a wheel: change [run] speed or [curve] cant_m"
                             : "the vehicle cannot negotiate this curve: a larger [curve] radius_m, less cant deficiency, or other profiles";
    throw vehicle::CurvingError(e.kind(),
                                running_condition(s) + ": [boundary] source = \"vehicle\": " + e.what() + "; " + advice);
  }
  for (int w = 0; w < vehicle::kWheelsets; ++w) {
    for (Side side : geometry::kSides) {
      const vehicle::WheelCurving& wheel = out.curving.state.wheelsets[w].wheels[geometry::index(side)];
      if (wheel.climbs_flange()) {
        std::ostringstream m;
        m << running_condition(s) << ": [boundary] source = \"vehicle\": the " << geometry::name(side) << " wheel of wheelset "
          << w + 1 << " climbs its flange (Y/Q " << wheel.y_over_q << " above Nadal's limit " << wheel.nadal_limit
          << " at the flange's steepest angle): the vehicle cannot negotiate this curve";
        throw ComputationError(m.str());
      }
    }
  }
  const vehicle::SeatLoads& seats = out.curving.state.wheelsets[s.vehicle.wheelset - 1].seats;
  out.boundary.source = BoundarySource::vehicle;
  out.boundary.outer_vertical_N = seats.vertical_N[geometry::index(Side::outer)];
  out.boundary.inner_vertical_N = seats.vertical_N[geometry::index(Side::inner)];
  out.boundary.lateral_N = seats.lateral_N;
  out.boundary.outer_longitudinal_offset_m = seats.bogie_longitudinal_m[geometry::index(Side::outer)];
  out.boundary.inner_longitudinal_offset_m = seats.bogie_longitudinal_m[geometry::index(Side::inner)];
  return out;
}

}  // namespace railvv::simulation
