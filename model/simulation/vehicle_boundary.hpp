// [boundary] source = "vehicle": the boundary conditions of Section 2.2 from the steady curving of
// the whole rigid vehicle on the scenario's own curve, cant, speed, friction and profiles, through
// the coupled model's own contact table and creep force model
// (docs/modelling.md#the-vehicles-steady-curving). CoupledModel::build calls it; the seat forces and the bogie's longitudinal
// displacements at the seats are those of the wheelset [vehicle] wheelset names.
//
//   VehicleBoundary v = vehicle_boundary(scenario, table, forces);   // throws with the deck's keys
//   v.boundary.lateral_N;  v.curving.summary();
#pragma once

#include "model/contact/contact_forces.hpp"
#include "model/contact/contact_table.hpp"
#include "model/simulation/scenario.hpp"
#include "model/vehicle/steady_curving.hpp"

namespace railvv::simulation {

struct VehicleBoundary {
  BoundaryConditions boundary;
  vehicle::SteadyCurving curving;
};

// The running condition of a scenario, as the vehicle model takes it.
vehicle::CurvingConditions curving_conditions(const Scenario& s);

// A vehicle that finds no equilibrium, lifts a wheel or climbs a flange (Y/Q above Nadal's limit)
// is an error that names the deck and its running condition's keys.
VehicleBoundary vehicle_boundary(const Scenario& s, const contact::ContactTable& table,
                                 const contact::ContactForceModel& forces);

}  // namespace railvv::simulation
