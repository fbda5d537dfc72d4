#include "model/deck/excitation_deck.hpp"

#include "model/deck/builtin_data.hpp"

namespace railvv::deck {

namespace {
// A spectrum key's value as a file: the built-in name's file under the deck's data root.
std::filesystem::path spectrum_path(const DeckTable& t, const std::string& value) {
  return value == kIso3095 ? iso3095_spectrum_file(t.data_root()) : std::filesystem::path(value);
}
}  // namespace

excitation::ExcitationOptions read_excitation(DeckTable root) {
  DeckTable t = root.table("excitation");
  excitation::ExcitationOptions o;
  o.kind = t.choice("kind", o.kind, excitation::kExcitationKindNames);
  o.wavelength_m = t.number("wavelength_m", o.wavelength_m, Range::positive("m"));
  o.amplitude_m = t.number("amplitude_m", o.amplitude_m, Range::non_negative("m"));
  o.outer_phase_rad = t.number("outer_phase_rad", o.outer_phase_rad, Range::any("rad"));
  o.inner_phase_rad = t.number("inner_phase_rad", o.inner_phase_rad, Range::any("rad"));
  const bool has_profile = t.has("profile");
  if (has_profile && t.has("spectrum")) t.fail("profile", "give either 'spectrum' or 'profile', not both");
  if (has_profile) {
    o.profile_file = t.required_file("profile");
  } else {
    o.spectrum_file = spectrum_path(t, t.file_or_builtin("spectrum", kIso3095, {kIso3095}));
  }
  o.shortest_wavelength_m = t.number("shortest_wavelength_m", o.shortest_wavelength_m, Range::positive("m"));
  o.longest_wavelength_m = t.number("longest_wavelength_m", o.longest_wavelength_m, Range::positive("m"));
  if (o.longest_wavelength_m <= o.shortest_wavelength_m) {
    t.fail("longest_wavelength_m", "must exceed shortest_wavelength_m");
  }
  o.random.seed = static_cast<std::uint64_t>(
      t.integer("seed", static_cast<long>(o.random.seed), 0, std::numeric_limits<long>::max()));
  o.random.components_per_band =
      static_cast<int>(t.integer("components_per_band", o.random.components_per_band, 1, 64));
  if (t.has("wheel_spectrum")) {
    o.wheel_spectrum_file = spectrum_path(t, t.file_or_builtin("wheel_spectrum", kIso3095, {kIso3095}));
  }
  o.flat_length_m = t.number("flat_length_m", o.flat_length_m, Range::positive("m"));
  o.flat_angle_rad = t.number("flat_angle_rad", o.flat_angle_rad, Range::any("rad"));
  o.flat_depth_m = t.optional_number("flat_depth_m", Range::positive("m"));
  o.flat_form = t.choice("flat_form", o.flat_form, excitation::kFlatFormNames);
  t.finish();
  return o;
}

}  // namespace railvv::deck
