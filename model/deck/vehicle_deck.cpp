#include "model/deck/vehicle_deck.hpp"

namespace railvv::deck {

vehicle::VehicleOptions read_vehicle(DeckTable root, const wheelset::WheelsetOptions& wheelset,
                                     const simulation::PrimarySuspension& primary) {
  DeckTable t = root.table("vehicle");
  vehicle::VehicleOptions o;
  o.axle_load_N = wheelset.axle_load_N;
  o.axle_box_y_m = wheelset.axle_box_y_m;
  o.nominal_radius_m = wheelset.nominal_radius_m;
  o.primary = {primary.longitudinal_stiffness_N_per_m, primary.lateral_stiffness_N_per_m, primary.vertical_stiffness_N_per_m};

  o.wheelset = static_cast<int>(t.integer("wheelset", o.wheelset, 1, 4));
  o.wheelset_mass_kg = t.number("wheelset_mass_kg", o.wheelset_mass_kg, Range::positive("kg"));
  o.wheelset_spin_inertia_kg_m2 = t.number("wheelset_spin_inertia_kg_m2", o.wheelset_spin_inertia_kg_m2, Range::non_negative("kg m^2"));
  o.bogie_mass_kg = t.number("bogie_mass_kg", o.bogie_mass_kg, Range::positive("kg"));
  o.half_wheelbase_m = t.number("half_wheelbase_m", o.half_wheelbase_m, Range::positive("m"));
  o.half_bogie_distance_m = t.number("half_bogie_distance_m", o.half_bogie_distance_m, Range::positive("m"));
  if (o.half_bogie_distance_m <= o.half_wheelbase_m) {
    t.fail("half_bogie_distance_m", "must exceed half_wheelbase_m (" + std::to_string(o.half_wheelbase_m) +
                                        " m): the bogies' wheelsets would overlap");
  }
  o.secondary_y_m = t.number("secondary_y_m", o.secondary_y_m, Range::positive("m"));
  o.carbody_cg_height_m = t.number("carbody_cg_height_m", o.carbody_cg_height_m, Range::positive("m"));
  o.bogie_cg_height_m = t.number("bogie_cg_height_m", o.bogie_cg_height_m, Range::positive("m"));
  o.secondary_height_m = t.number("secondary_height_m", o.secondary_height_m, Range::positive("m"));
  o.secondary.longitudinal_N_per_m =
      t.number("secondary_longitudinal_stiffness_N_per_m", o.secondary.longitudinal_N_per_m, Range::positive("N/m"));
  o.secondary.lateral_N_per_m = t.number("secondary_lateral_stiffness_N_per_m", o.secondary.lateral_N_per_m, Range::positive("N/m"));
  o.secondary.vertical_N_per_m = t.number("secondary_vertical_stiffness_N_per_m", o.secondary.vertical_N_per_m, Range::positive("N/m"));
  o.secondary_yaw_stiffness_Nm_per_rad =
      t.number("secondary_yaw_stiffness_Nm_per_rad", o.secondary_yaw_stiffness_Nm_per_rad, Range::non_negative("N m/rad"));
  if (!(o.carbody_mass_kg(9.81) > 0.0)) {
    t.fail(t.has("bogie_mass_kg") ? "bogie_mass_kg" : "wheelset_mass_kg",
           "the masses leave no carbody under wheelset.axle_load_N (" + std::to_string(o.axle_load_N) + " N per axle)");
  }
  t.finish();
  return o;
}

}  // namespace railvv::deck
