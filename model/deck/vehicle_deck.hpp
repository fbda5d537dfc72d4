// Reads the [vehicle] table of a deck into vehicle::VehicleOptions (keys, units, defaults and
// sources in docs/deck-reference.md#vehicle); unknown keys are errors with
// file:line. The vehicle's primary suspension, axle load, journal spacing and wheel radius are not
// keys of [vehicle]: they are [primary_suspension]'s and [wheelset]'s, passed in.
//
//   vehicle::VehicleOptions v = deck::read_vehicle(d.root(), scenario.wheelset, scenario.suspension);
#pragma once

#include "model/deck/deck.hpp"
#include "model/simulation/run_options.hpp"
#include "model/vehicle/vehicle_options.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace railvv::deck {

vehicle::VehicleOptions read_vehicle(DeckTable root, const wheelset::WheelsetOptions& wheelset,
                                     const simulation::PrimarySuspension& primary);

}  // namespace railvv::deck
