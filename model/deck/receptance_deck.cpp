#include "model/deck/receptance_deck.hpp"

#include "model/deck/frequency_grid.hpp"
#include "model/deck/track_deck.hpp"

namespace railvv::deck {

ReceptanceStructure read_receptance_structure(DeckTable root) {
  DeckTable t = root.table("receptance");
  return t.choice("structure", "track", {"track", "wheelset"}) == "wheelset" ? ReceptanceStructure::wheelset
                                                                              : ReceptanceStructure::track;
}

WheelsetReceptanceRequest read_wheelset_receptance(DeckTable root) {
  using namespace wheelset;
  WheelsetReceptanceRequest r;
  WheelsetReceptanceOptions& o = r.options;
  DeckTable t = root.table("receptance");
  t.choice("structure", "track", {"wheelset"});
  o.side = t.choice("position", "outer_tread", {"outer_tread", "inner_tread"}) == "outer_tread" ? +1 : -1;
  o.contact_y_m = t.number("contact_y_m", o.contact_y_m, Range::any("m"));
  const std::string dir = t.choice("direction", "vertical", {"vertical", "lateral", "both"});
  o.direction = dir == "vertical" ? ReceptanceAxis::vertical : dir == "lateral" ? ReceptanceAxis::lateral : ReceptanceAxis::both;
  o.response = t.choice("response", "point", {"point", "cross_wheel"}) == "point" ? WheelReceptanceResponse::point
                                                                                  : WheelReceptanceResponse::cross_wheel;
  o.cross_direction = t.boolean("cross_direction", o.cross_direction);
  r.at_speed = t.choice("speed", "rest", {"rest", "run"}) == "run";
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
