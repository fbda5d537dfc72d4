// Reads a whole run deck into a simulation::Scenario: [run], [curve], [wheelset],
// [primary_suspension], [boundary], [track] (+ [track.lateral]), [contact], [excitation], each
// through its part's reader, and rejects any other top-level key.
//
//   simulation::Scenario s = deck::read_scenario(deck::Deck::load("case.toml"));
//
// [run]: speed_kmh or speed_m_s (not both; default 150 km/h), duration_s, time_step_s,
// output_step_s, start_position_m. [primary_suspension] and [boundary]: docs/deck-reference.md#run-primary_suspension-boundary
// and docs/modelling.md#boundary-conditions-at-the-suspension-seats.
// [boundary] source = "table2" under overrides of an input of the boundary (contact.*, curve.*,
// run.speed_*, vehicle.*, primary_suspension.*, the wheelset's radius, axle load or journals: a
// band point or a sweep) becomes source = "vehicle" (BoundaryConditions::replaced_table2_because).
// The nominal rolling radius is wheelset.nominal_radius_m; contact.nominal_radius_m may repeat it
// but must not contradict it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "model/deck/deck.hpp"
#include "model/simulation/scenario.hpp"

namespace railvv::deck {

simulation::RunOptions read_run(DeckTable root);
simulation::PrimarySuspension read_primary_suspension(DeckTable root);
simulation::BoundaryConditions read_boundary(DeckTable root);
// [boundary.targets]: the steady-state contact-force quantities that `railvv calibrate boundary`
// fits, by name (outer_vertical_N, inner_vertical_N, lateral_sum_N, outer_longitudinal_N,
// inner_longitudinal_N; N, the wheel on the rail), each with its target. Empty when the deck has
// no such table (the calibration then fits the five of Table 2's rigid column).
std::vector<std::pair<std::string, double>> read_boundary_targets(DeckTable root);
simulation::Scenario read_scenario(const Deck& deck);

// The text of `input` (a deck file) with its [boundary] table replaced by `boundary`, every other
// table kept (toml++ does not keep comments: `header` lines, '#'-prefixed, say what was done).
std::string boundary_deck_text(const std::filesystem::path& input, const simulation::BoundaryConditions& boundary,
                               const std::string& header);

}  // namespace railvv::deck
