// Everything that defines the wheel-rail contact model: profiles and their placement, materials,
// friction, the creep law and the contact table's range. Filled from the deck's [contact] table by
// model/deck/contact_deck.hpp; the defaults are the paper's case (S1002 on UIC60 1:40, standard
// gauge) with the choices the paper leaves open (friction 0.3: docs/modelling.md#friction).
#pragma once

#include <filesystem>
#include <string>

#include "model/contact/creep_force.hpp"
#include "model/geometry/track_layout.hpp"
#include "model/parsing/name_table.hpp"

namespace railvv::contact {

// How eq. (38) advances the penetration from one step to the next (PenetrationState::update).
//   paper            n . ((r_w - r_r)(t) - (r_w - r_r)(t - dt)), each term at its own step's contact
//                    points: as the paper writes it. When a point moves across the deformed tread or
//                    rail head, the increment holds n . dr/ds ds, on which the normal force does no
//                    work (docs/modelling.md#incremental-penetration: verification/simulation/energy).
//   material_points  both terms at this step's points on the tread and the rail head: the previous
//                    step's deformation taken there, so that the increment is the material's
//                    displacement under the point, the work-conjugate of the force applied there;
//                    and the table's slope force (table_slope_force_N) along its lateral
//                    coordinate, the work of the table's delta and C changing with it, so that the
//                    contact conserves energy (verification/simulation/energy).
//                    The rolling direction stays the paper's: the rail's previous motion is that at
//                    the previous step's x, and the irregularities are geometry the contact runs
//                    over (taking them, or the rail at this step's x, on fixed material would let a
//                    steady rolling contact drift by V dt dw/dx per step and keep every
//                    irregularity out of the penetration).
enum class PenetrationIncrement { paper, material_points };
inline constexpr parsing::NameTable<PenetrationIncrement, 2> kPenetrationIncrementNames{
    {{PenetrationIncrement::paper, "paper"}, {PenetrationIncrement::material_points, "material_points"}}};

struct ContactOptions {
  std::string wheel_profile = "S1002";  // built-in name or a profile file (profile_io.hpp)
  std::string rail_profile = "UIC60";   // built-in name or a profile file (as laid: inclined)
  double rail_inclination = 0.025;      // of the built-in UIC60 (1:40); files are taken as laid
  double wheel_profile_smoothing_m = 1e-3;  // half-width of the local fit of a wheel read from a file
  geometry::TrackLayout layout;         // gauge, flange back, taping radius (nominal_radius_m)

  double youngs_modulus_Pa = 210e9;     // wheel and rail steel
  double poisson_ratio = 0.3;
  double friction = 0.3;                // not given by the paper: docs/modelling.md#friction
  CreepLaw creep_law = CreepLaw::shen_hedrick_elkins;
  int fastsim_cells = 30;               // FASTSIM cells along x and strips along y
  PenetrationIncrement penetration = PenetrationIncrement::paper;

  double reference_load_N = 60e3;       // for the table's a, b, approach columns
  double lateral_min_m = -0.012;        // contact table range and step
  double lateral_max_m = 0.012;
  double lateral_step_m = 5e-5;
  double search_step_m = 1e-4;          // wheel sampling in the gap search (then refined)
  double min_prominence_m = 0.0;        // shallower gap minima merge with their neighbour

  // Kalker's table (kalker.hpp): the deck gives the built-in one (model/deck/builtin_data.hpp); code
  // without a deck must.
  std::filesystem::path kalker_table_file;

  double shear_modulus_Pa() const { return youngs_modulus_Pa / (2.0 * (1.0 + poisson_ratio)); }
  std::string summary() const;
};

}  // namespace railvv::contact
