#include "model/deck/track_deck_writer.hpp"

#include <charconv>
#include <sstream>
#include <stdexcept>

namespace railvv::deck {

namespace {

// Shortest text that reads back as the same double (TOML accepts "1e+09").
std::string exact(double v) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, v);
  if (error != std::errc()) throw std::logic_error("track_deck_text: cannot write a number");
  return std::string(buffer, end);
}

}  // namespace

std::string track_deck_text(const track::TrackOptions& o, const std::string& rail) {
  std::ostringstream s;
  const auto& l = o.lateral;
  s << "[track]\n"
    << "rail = \"" << rail << "\"\n"
    << "sleeper_spacing_m = " << exact(o.sleeper_spacing_m) << "\n"
    << "sleepers = " << o.sleepers << "\n"
    << "sleeper_mass_kg = " << exact(o.sleeper_mass_kg) << "\n"
    << "sleeper_roll_inertia_kg_m2 = " << exact(o.sleeper_roll_inertia_kg_m2) << "\n"
    << "pad_stiffness_N_per_m = " << exact(o.pad_stiffness_N_per_m) << "\n"
    << "pad_damping_Ns_per_m = " << exact(o.pad_damping_Ns_per_m) << "\n"
    << "ballast_stiffness_N_per_m = " << exact(o.ballast_stiffness_N_per_m) << "\n"
    << "ballast_damping_Ns_per_m = " << exact(o.ballast_damping_Ns_per_m) << "\n"
    << "table1_values = \"" << parsing::name_of(track::kTable1ValuesNames, o.table1_values) << "\"\n"
    << "max_frequency_Hz = " << exact(o.max_frequency_Hz) << "\n"
    << "rail_modal_damping = " << exact(o.rail_modal_damping) << "\n"
    << "residual_flexibility = " << (o.residual_flexibility ? "true" : "false") << "\n"
    << "rail_half_distance_m = " << exact(o.rail_half_distance_m) << "\n"
    << "\n[track.lateral]\n"
    << "pad_stiffness_N_per_m = " << exact(l.pad_stiffness_N_per_m) << "\n"
    << "pad_damping_Ns_per_m = " << exact(l.pad_damping_Ns_per_m) << "\n"
    << "ballast_stiffness_N_per_m = " << exact(l.ballast_stiffness_N_per_m) << "\n"
    << "ballast_damping_Ns_per_m = " << exact(l.ballast_damping_Ns_per_m) << "\n"
    << "pad_roll_stiffness_Nm_per_rad = " << exact(l.pad_roll_stiffness_Nm_per_rad) << "\n"
    << "pad_roll_damping_Nms_per_rad = " << exact(l.pad_roll_damping_Nms_per_rad) << "\n";
  return s.str();
}

}  // namespace railvv::deck
