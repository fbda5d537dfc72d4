// Everything one coupled run needs, as plain option structs of the parts: the deck of a run
// (model/deck/scenario_deck.hpp) read into one value.
//
//   Scenario s = deck::read_scenario(deck::Deck::load("validation/cases/curve-wheel-flat.toml"));
//   std::cout << s.summary();
//
// Derived quantities (the cant angle, the resolved seat forces) are computed here, once, so that
// every part sees the same values.
#pragma once

#include <string>

#include "model/contact/contact_options.hpp"
#include "model/excitation/excitation.hpp"
#include "model/simulation/run_options.hpp"
#include "model/track/curve.hpp"
#include "model/track/track_options.hpp"
#include "model/vehicle/vehicle_options.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace railvv::simulation {

struct Scenario {
  RunOptions run;
  track::Curve curve;
  wheelset::WheelsetOptions wheelset;
  PrimarySuspension suspension;
  BoundaryConditions boundary;
  track::TrackOptions track;
  contact::ContactOptions contact;
  excitation::ExcitationOptions excitation;
  vehicle::VehicleOptions vehicle;  // [vehicle]: its steady curving gives the boundary (source = vehicle)
  std::string deck_name;            // the deck it was read from, for messages ("" when built in code)

  // Cant angle: the cant over the distance between the running circles (2 x 0.75 m).
  double cant_angle_rad() const;
  // The paper's running condition (Section 5: R = 1000 m, cant 150 mm, 150 km/h), the only one
  // Table 2's boundary (source = "table2") belongs to.
  bool paper_running_condition() const;
  // Seat forces with the defaults of BoundaryConditions filled in from the wheelset's mass.
  BoundaryConditions resolved_boundary(double wheelset_mass_kg) const;
  std::string summary() const;
};

}  // namespace railvv::simulation
