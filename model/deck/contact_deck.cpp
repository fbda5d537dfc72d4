#include "model/deck/contact_deck.hpp"

#include <cmath>

#include "model/deck/builtin_data.hpp"

namespace railvv::deck {

contact::ContactOptions read_contact_options(DeckTable root) {
  DeckTable t = root.table("contact");
  contact::ContactOptions o;
  o.kalker_table_file = kalker_table_file(t.data_root());
  o.wheel_profile = t.file_or_builtin("wheel_profile", o.wheel_profile, {"S1002"});
  o.rail_profile = t.file_or_builtin("rail_profile", o.rail_profile, {"UIC60"});
  o.wheel_profile_smoothing_m =
      t.number("wheel_profile_smoothing_m", o.wheel_profile_smoothing_m, Range::between(1e-4, 1e-2, "m"));
  o.rail_inclination = t.number("rail_inclination", o.rail_inclination, Range::between(0.0, 0.1, ""));
  o.layout.gauge_m = t.number("gauge_m", o.layout.gauge_m, Range::between(1.0, 1.7, "m"));
  o.layout.flange_back_m =
      t.number("flange_back_m", o.layout.flange_back_m, Range::between(0.9, 1.7, "m"));
  o.layout.taping_radius_m =
      t.number("nominal_radius_m", o.layout.taping_radius_m, Range::between(0.2, 0.7, "m"));
  o.friction = t.number("friction", o.friction, Range::left_open(0.0, 1.0, ""));
  o.creep_law = t.choice("creep_law", o.creep_law, contact::kCreepLawNames);
  o.fastsim_cells = static_cast<int>(t.integer("fastsim_cells", o.fastsim_cells, 4, 400));
  o.penetration = t.choice("penetration", o.penetration, contact::kPenetrationIncrementNames);
  o.youngs_modulus_Pa = t.number("youngs_modulus_Pa", o.youngs_modulus_Pa, Range::positive("Pa"));
  o.poisson_ratio = t.number("poisson_ratio", o.poisson_ratio, Range::right_open(0.0, 0.5, ""));
  o.reference_load_N = t.number("reference_load_N", o.reference_load_N, Range::positive("N"));
  o.lateral_min_m = t.number("lateral_min_m", o.lateral_min_m, Range::between(-0.03, 0.0, "m"));
  o.lateral_max_m = t.number("lateral_max_m", o.lateral_max_m, Range::between(0.0, 0.03, "m"));
  // From 1 um: a finer step resolves nothing the profiles hold, and the table (one row per step,
  // up to 0.06 m wide) would outgrow the memory before the row count could be checked.
  o.lateral_step_m = t.number("lateral_step_m", o.lateral_step_m, Range::between(1e-6, 1e-3, "m"));
  o.min_prominence_m = t.number("min_prominence_m", o.min_prominence_m, Range::between(0.0, 1e-4, "m"));
  t.finish();
  if (!(o.layout.gauge_m > o.layout.flange_back_m)) {
    t.fail("gauge_m", "must exceed flange_back_m (" + std::to_string(o.layout.flange_back_m) +
                          " m), got " + std::to_string(o.layout.gauge_m) + " m");
  }
  if (!(o.lateral_max_m > o.lateral_min_m)) {
    t.fail("lateral_max_m", "must exceed lateral_min_m");
  }
  const double steps = (o.lateral_max_m - o.lateral_min_m) / o.lateral_step_m;
  if (std::abs(steps - std::round(steps)) > 1e-6) {
    t.fail("lateral_step_m", "must divide lateral_max_m - lateral_min_m into whole steps, got " +
                                 std::to_string(steps) + " steps");
  }
  return o;
}

}  // namespace railvv::deck
