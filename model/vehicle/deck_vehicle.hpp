// A deck's rigid vehicle on the deck's own contact table and creep force model, built as the
// coupled model builds its own (model/simulation/coupled_model.cpp), so that whoever solves its
// steady curving sees the contact of the deck's run. The table is the costly part: build one
// DeckVehicle per deck and take as many vehicle models from it as needed.
//
//   const simulation::Scenario s = deck::read_scenario(d);
//   const vehicle::DeckVehicle v(s.vehicle, s.contact);   // throws what the table and vehicle throw
//   vehicle::SteadyCurving c = vehicle::solve_steady_curving(v.model, conditions);
//
//   const vehicle::CreepForces unsaturated(other_contact);  // e.g. another friction
//   v.model_with(free_options, unsaturated);               // the same table, other models
//
// A vehicle model points to the table and the creep force model it is built on: the DeckVehicle
// and any CreepForces it is given must outlive the models, and neither copies nor moves. Every
// model shares the table of the deck's contact options: another CreepForces may change what the
// table does not depend on (the friction, the creep law), not the profiles.
#pragma once

#include "model/contact/contact_forces.hpp"
#include "model/contact/contact_options.hpp"
#include "model/contact/contact_table.hpp"
#include "model/vehicle/vehicle_model.hpp"
#include "model/vehicle/vehicle_options.hpp"

namespace railvv::vehicle {

// A creep force model and the contact options it is built from, kept together because a vehicle
// model takes both.
struct CreepForces {
  explicit CreepForces(const contact::ContactOptions& o) : options(o), model(options) {}
  CreepForces(const CreepForces&) = delete;
  CreepForces& operator=(const CreepForces&) = delete;

  const contact::ContactOptions options;
  const contact::ContactForceModel model;
};

class DeckVehicle {
 public:
  // Builds the table of `contact` and the deck's vehicle model on it. What they throw names no
  // deck, so the caller adds its name.
  DeckVehicle(const VehicleOptions& vehicle, const contact::ContactOptions& contact)
      : options(vehicle), table(contact::ContactTable::build(contact)), creep(contact),
        model(options, table, creep.model, creep.options) {}
  DeckVehicle(const DeckVehicle&) = delete;
  DeckVehicle& operator=(const DeckVehicle&) = delete;

  // Other vehicle options or another creep force model on the same table.
  VehicleModel model_with(const VehicleOptions& vehicle, const CreepForces& c) const {
    return VehicleModel(vehicle, table, c.model, c.options);
  }

  const VehicleOptions options;
  const contact::ContactTable table;
  const CreepForces creep;
  const VehicleModel model;  // `options` with the deck's own creep force model
};

}  // namespace railvv::vehicle
