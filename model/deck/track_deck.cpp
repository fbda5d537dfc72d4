#include "model/deck/track_deck.hpp"

#include "model/deck/builtin_data.hpp"
#include "model/deck/frequency_grid.hpp"
#include "model/deck/receptance_deck.hpp"

namespace railvv::deck {

track::TrackOptions read_track(DeckTable root) {
  track::TrackOptions o;
  DeckTable t = root.table("track");
  o.rail = t.file_or_builtin("rail", o.rail, {kBuiltinRail});
  o.rail_file = o.rail == kBuiltinRail ? builtin_rail_file(t.data_root(), o.rail) : std::filesystem::path(o.rail);
  o.sleeper_spacing_m = t.number("sleeper_spacing_m", o.sleeper_spacing_m, Range::positive("m"));
  o.sleepers = static_cast<int>(t.integer("sleepers", o.sleepers, 2, 100000));
  o.sleeper_mass_kg = t.number("sleeper_mass_kg", o.sleeper_mass_kg, Range::positive("kg"));
  o.sleeper_roll_inertia_kg_m2 =
      t.number("sleeper_roll_inertia_kg_m2", o.sleeper_roll_inertia_kg_m2, Range::positive("kg m2"));
  o.pad_stiffness_N_per_m =
      t.number("pad_stiffness_N_per_m", o.pad_stiffness_N_per_m, Range::positive("N/m"));
  o.pad_damping_Ns_per_m =
      t.number("pad_damping_Ns_per_m", o.pad_damping_Ns_per_m, Range::non_negative("Ns/m"));
  o.ballast_stiffness_N_per_m =
      t.number("ballast_stiffness_N_per_m", o.ballast_stiffness_N_per_m, Range::positive("N/m"));
  o.ballast_damping_Ns_per_m =
      t.number("ballast_damping_Ns_per_m", o.ballast_damping_Ns_per_m, Range::non_negative("Ns/m"));
  o.table1_values = t.choice("table1_values", o.table1_values, track::kTable1ValuesNames);
  o.max_frequency_Hz = t.number("max_frequency_Hz", o.max_frequency_Hz, Range::positive("Hz"));
  o.rail_modal_damping = t.number("rail_modal_damping", o.rail_modal_damping, Range::right_open(0.0, 1.0, ""));
  o.residual_flexibility = t.boolean("residual_flexibility", o.residual_flexibility);
  o.rail_half_distance_m =
      t.number("rail_half_distance_m", o.rail_half_distance_m, Range::positive("m"));
  DeckTable l = t.table("lateral");
  auto& lat = o.lateral;
  lat.pad_stiffness_N_per_m =
      l.number("pad_stiffness_N_per_m", lat.pad_stiffness_N_per_m, Range::positive("N/m"));
  lat.pad_damping_Ns_per_m =
      l.number("pad_damping_Ns_per_m", lat.pad_damping_Ns_per_m, Range::non_negative("Ns/m"));
  lat.ballast_stiffness_N_per_m =
      l.number("ballast_stiffness_N_per_m", lat.ballast_stiffness_N_per_m, Range::positive("N/m"));
  lat.ballast_damping_Ns_per_m = l.number("ballast_damping_Ns_per_m", lat.ballast_damping_Ns_per_m,
                                          Range::non_negative("Ns/m"));
  lat.pad_roll_stiffness_Nm_per_rad = l.number(
      "pad_roll_stiffness_Nm_per_rad", lat.pad_roll_stiffness_Nm_per_rad, Range::positive("Nm/rad"));
  lat.pad_roll_damping_Nms_per_rad = l.number(
      "pad_roll_damping_Nms_per_rad", lat.pad_roll_damping_Nms_per_rad, Range::non_negative("Nms/rad"));
  l.finish();
  t.finish();
  return o;
}

track::Curve read_curve(DeckTable root) {
  track::Curve c;
  DeckTable t = root.table("curve");
  c.radius_m = t.optional_number("radius_m", Range::positive("m"));
  c.cant_m = t.number("cant_m", c.cant_m, Range::between(0.0, 0.3, "m"));
  t.finish();
  return c;
}

track::ReceptanceOptions read_receptance(DeckTable root) {
  using namespace track;
  ReceptanceOptions o;
  DeckTable t = root.table("receptance");
  require_receptance_structure(t, ReceptanceStructure::track);
  o.position = t.choice("position", o.position, kReceptancePositionNames);
  o.direction = t.choice("direction", o.direction, geometry::kDirectionNames);
  o.loading = t.choice("loading", o.loading, kReceptanceLoadingNames);
  o.response = t.choice("response", o.response, kRailReceptanceResponseNames);
  o.rail = t.choice("rail", o.rail, geometry::kSideNames);
  o.transfer_distance_m =
      t.number("transfer_distance_m", o.transfer_distance_m, Range::non_negative("m"));
  const FrequencyGrid g = read_frequency_grid(t, {o.f_min_Hz, o.f_max_Hz, o.points}, LowestFrequency::zero_allowed);
  o.f_min_Hz = g.f_min_Hz;
  o.f_max_Hz = g.f_max_Hz;
  o.points = g.points;
  t.finish();
  return o;
}

}  // namespace railvv::deck
