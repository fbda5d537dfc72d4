#include "model/deck/receptance_deck.hpp"

#include "model/deck/frequency_grid.hpp"
#include "model/deck/track_deck.hpp"

namespace railvv::deck {

ReceptanceStructure read_receptance_structure(DeckTable root) {
  return root.table("receptance").choice("structure", kDefaultReceptanceStructure, kReceptanceStructureNames);
}

void require_receptance_structure(DeckTable& receptance, ReceptanceStructure structure) {
  const ReceptanceStructure given = receptance.choice("structure", kDefaultReceptanceStructure, kReceptanceStructureNames);
  if (given == structure) return;
  receptance.fail("structure", std::string("this command reads the keys of structure = \"") +
                                   parsing::name_of(kReceptanceStructureNames, structure) + "\" only, got \"" +
                                   parsing::name_of(kReceptanceStructureNames, given) + "\"");
}

WheelsetReceptanceRequest read_wheelset_receptance(DeckTable root) {
  using namespace wheelset;
  WheelsetReceptanceRequest r;
  WheelsetReceptanceOptions& o = r.options;
  DeckTable t = root.table("receptance");
  require_receptance_structure(t, ReceptanceStructure::wheelset);
  o.side = t.choice("position", o.side, kTreadPositionNames);
  o.contact_y_m = t.number("contact_y_m", o.contact_y_m, Range::any("m"));
  o.direction = t.choice("direction", o.direction, geometry::kDirectionNames);
  o.response = t.choice("response", o.response, kWheelReceptanceResponseNames);
  o.cross_direction = t.boolean("cross_direction", o.cross_direction);
  r.at_speed = t.choice("speed", r.at_speed, kReceptanceSpeedNames);
  const FrequencyGrid g = read_frequency_grid(t, {o.f_min_Hz, o.f_max_Hz, o.points}, LowestFrequency::positive);
  o.f_min_Hz = g.f_min_Hz;
  o.f_max_Hz = g.f_max_Hz;
  o.points = g.points;
  t.finish();
  return r;
}

void check_receptance(DeckTable root) {
  if (read_receptance_structure(root) == ReceptanceStructure::wheelset) {
    read_wheelset_receptance(root);
  } else {
    read_receptance(root);
  }
}

}  // namespace railvv::deck
