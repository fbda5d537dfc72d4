// The rigid vehicle of the paper's Section 2.2 for steady curving: one carbody on two bogies, each
// bogie frame on two rigid wheelsets (docs/modelling.md#the-vehicles-steady-curving). Filled from
// the deck's [vehicle] table by model/deck/vehicle_deck.hpp; the primary suspension, the axle load,
// the journals' lateral spacing and the wheel radius are the deck's [primary_suspension] and
// [wheelset] values, copied in by the reader, so that each fact has one key.
//
//   VehicleOptions v;                    // the paper's car: Table 1 where it gives a value
//   v.secondary.lateral_N_per_m = 2e5;   // the rest: documented assumptions (docs/deck-reference.md#vehicle)
//   std::cout << v.summary();
//
// Defaults not in Table 1 are assumptions of the order of published high-speed passenger cars
// (the Manchester benchmark passenger car, Iwnicki 1998, is the comparable data set), each with the
// range the uncertainty layer may vary it over in references/validation/input_ranges.csv.
// Heights are above the rail tops of the canted track, lengths along the track centre line.
#pragma once

#include <string>

namespace railvv::vehicle {

// One spring stage's stiffness per spring, along the body axes X_T, Y_T, Z_T (N/m). Dampers carry
// no force in steady curving (every relative velocity is zero), so none is kept.
struct SpringStiffness {
  double longitudinal_N_per_m = 0.0;
  double lateral_N_per_m = 0.0;
  double vertical_N_per_m = 0.0;
};

struct VehicleOptions {
  // Which wheelset's seat forces drive the flexible model ([boundary] source = "vehicle"):
  // 1 the leading wheelset of the front bogie (the paper's), 2 its trailing one, 3 and 4 the rear
  // bogie's leading and trailing wheelsets.
  int wheelset = 1;

  // Masses. The carbody's is what makes the static axle load axle_load_N (4 axles).
  double wheelset_mass_kg = 1375.0;             // Table 1
  double wheelset_spin_inertia_kg_m2 = 100.0;   // about the axle: assumption (gyroscopic moment only)
  double bogie_mass_kg = 2600.0;                // assumption
  double axle_load_N = 120e3;                   // [wheelset] axle_load_N (Table 1)

  // Geometry.
  double half_wheelbase_m = 1.25;               // bogie wheelbase 2.5 m: assumption
  double half_bogie_distance_m = 9.5;           // bogie pivots 19 m apart: assumption
  double axle_box_y_m = 1.0;                    // [wheelset] axle_box_y_m: primary springs at +-y
  double secondary_y_m = 1.0;                   // secondary springs at +-y: assumption
  double nominal_radius_m = 0.46;               // [wheelset] nominal_radius_m: the axle's height
  double carbody_cg_height_m = 1.75;            // assumption
  double bogie_cg_height_m = 0.60;              // assumption
  double secondary_height_m = 0.95;             // the secondary springs' mid-height: assumption

  // Suspensions, per spring: four primary springs per bogie (one per axle box, Table 1 through
  // [primary_suspension]), two secondary springs per bogie (assumption).
  SpringStiffness primary{7.5e6, 7.1e6, 0.81e6};
  SpringStiffness secondary{1.6e5, 1.6e5, 4.3e5};
  // Torsional yaw stiffness between each bogie and the carbody besides the secondary springs'
  // own (their longitudinal stiffness at +-secondary_y_m): 0, since an anti-yaw damper gives none
  // at zero frequency.
  double secondary_yaw_stiffness_Nm_per_rad = 0.0;

  double carbody_mass_kg(double gravity_m_s2) const;  // from axle_load_N, the others' masses
  std::string summary() const;
};

}  // namespace railvv::vehicle
