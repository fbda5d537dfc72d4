#include "model/deck/wheelset_deck.hpp"

namespace railvv::deck {

wheelset::WheelsetOptions read_wheelset_options(DeckTable root) {
  DeckTable t = root.table("wheelset");
  wheelset::WheelsetOptions o;
  o.rigid = t.choice("model", "flexible", {"flexible", "rigid"}) == "rigid";
  // The shipped sections by name, under the deck's data root like every built-in (model/deck/builtin_data.hpp);
  // anything else is a CSV path.
  const std::string section = t.file_or_builtin("section", kDefaultWheelsetSection, {"trailer_920", "trailer_920_light"});
  o.section = section == "trailer_920"         ? (t.data_root() / kDefaultWheelsetSection).string()
              : section == "trailer_920_light" ? (t.data_root() / kLightWheelsetSection).string()
                                               : section;
  o.max_frequency_Hz = t.number("max_frequency_Hz", 4300.0, Range::positive("Hz"));
  o.modal_damping = t.number("modal_damping", 1e-3, {0.0, 1.0, true, false, ""});
  o.nominal_radius_m = t.number("nominal_radius_m", 0.46, Range::positive("m"));
  o.axle_load_N = t.number("axle_load_N", 120e3, Range::positive("N"));
  o.axle_box_y_m = t.number("axle_box_y_m", 1.0, Range::positive("m"));
  o.rolling_circle_y_m = t.number("rolling_circle_y_m", 0.75, Range::positive("m"));
  o.contact_shape = t.choice("contact_shape", "point", {"point", "patch"}) == "patch" ? wheelset::ContactShape::patch
                                                                                       : wheelset::ContactShape::point;
  o.material.youngs_modulus_Pa = t.number("youngs_modulus_Pa", 210e9, Range::positive("Pa"));
  o.material.poisson_ratio = t.number("poisson_ratio", 0.3, {0.0, 0.5, true, false, ""});
  o.material.density_kg_per_m3 = t.number("density_kg_per_m3", 7850.0, Range::positive("kg/m3"));
  o.mesh.element_size_m = t.number("element_size_m", o.mesh.element_size_m, Range::positive("m"));
  o.mesh.elements_across_thickness =
      t.number("elements_across_thickness", o.mesh.elements_across_thickness, Range::between(0.5, 64.0, ""));
  o.mesh.grading = t.number("mesh_grading", o.mesh.grading, {0.0, 10.0, false, true, ""});
  o.mesh.corner_refinement = t.number("corner_refinement", o.mesh.corner_refinement, {0.0, 1.0, false, true, ""});
  t.finish();
  return o;
}

}  // namespace railvv::deck
