#include "model/deck/wheelset_deck.hpp"

namespace railvv::deck {

wheelset::WheelsetOptions read_wheelset_options(DeckTable root) {
  DeckTable t = root.table("wheelset");
  wheelset::WheelsetOptions o;
  o.rigid = t.choice("model", o.rigid, kWheelsetModelNames);
  // The shipped sections by name, under the deck's data root like every built-in (model/deck/builtin_data.hpp);
  // anything else is a CSV path.
  std::vector<std::string> builtins;
  for (const auto& s : kBuiltinWheelsetSections) builtins.emplace_back(s.name);
  const std::string section = t.file_or_builtin("section", builtins.front(), builtins);
  o.section = section;
  for (const auto& s : kBuiltinWheelsetSections)
    if (section == s.name) o.section = t.data_root() / s.file;
  o.max_frequency_Hz = t.number("max_frequency_Hz", o.max_frequency_Hz, Range::positive("Hz"));
  o.modal_damping = t.number("modal_damping", o.modal_damping, Range::right_open(0.0, 1.0, ""));
  o.nominal_radius_m = t.number("nominal_radius_m", o.nominal_radius_m, Range::positive("m"));
  o.axle_load_N = t.number("axle_load_N", o.axle_load_N, Range::positive("N"));
  o.axle_box_y_m = t.number("axle_box_y_m", o.axle_box_y_m, Range::positive("m"));
  o.rolling_circle_y_m = t.number("rolling_circle_y_m", o.rolling_circle_y_m, Range::positive("m"));
  o.contact_shape = t.choice("contact_shape", o.contact_shape, wheelset::kContactShapeNames);
  o.material.youngs_modulus_Pa = t.number("youngs_modulus_Pa", o.material.youngs_modulus_Pa, Range::positive("Pa"));
  o.material.poisson_ratio = t.number("poisson_ratio", o.material.poisson_ratio, Range::right_open(0.0, 0.5, ""));
  o.material.density_kg_per_m3 =
      t.number("density_kg_per_m3", o.material.density_kg_per_m3, Range::positive("kg/m3"));
  o.mesh.element_size_m = t.number("element_size_m", o.mesh.element_size_m, Range::positive("m"));
  o.mesh.elements_across_thickness =
      t.number("elements_across_thickness", o.mesh.elements_across_thickness, Range::between(0.5, 64.0, ""));
  o.mesh.grading = t.number("mesh_grading", o.mesh.grading, Range::left_open(0.0, 10.0, ""));
  o.mesh.corner_refinement = t.number("corner_refinement", o.mesh.corner_refinement, Range::left_open(0.0, 1.0, ""));
  t.finish();
  return o;
}

}  // namespace railvv::deck
