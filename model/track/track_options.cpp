#include "model/track/track_options.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace railvv::track {

namespace {
void require_positive(double v, const char* key) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    std::ostringstream o;
    o << key << " must be > 0 (finite), got " << v;
    throw std::invalid_argument(o.str());
  }
}
void require_non_negative(double v, const char* key) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    std::ostringstream o;
    o << key << " must be >= 0 (finite), got " << v;
    throw std::invalid_argument(o.str());
  }
}
}  // namespace

void TrackOptions::validate() const {
  require_positive(sleeper_spacing_m, "track.sleeper_spacing_m");
  if (sleepers < 2)
    throw std::invalid_argument("track.sleepers must be >= 2, got " + std::to_string(sleepers));
  require_positive(sleeper_mass_kg, "track.sleeper_mass_kg");
  require_positive(sleeper_roll_inertia_kg_m2, "track.sleeper_roll_inertia_kg_m2");
  require_positive(pad_stiffness_N_per_m, "track.pad_stiffness_N_per_m");
  require_non_negative(pad_damping_Ns_per_m, "track.pad_damping_Ns_per_m");
  require_positive(ballast_stiffness_N_per_m, "track.ballast_stiffness_N_per_m");
  require_non_negative(ballast_damping_Ns_per_m, "track.ballast_damping_Ns_per_m");
  require_positive(max_frequency_Hz, "track.max_frequency_Hz");
  require_non_negative(rail_modal_damping, "track.rail_modal_damping");
  if (rail_modal_damping >= 1.0)
    throw std::invalid_argument("track.rail_modal_damping must be < 1 (a damping ratio)");
  require_positive(rail_half_distance_m, "track.rail_half_distance_m");
  require_positive(lateral.pad_stiffness_N_per_m, "track.lateral.pad_stiffness_N_per_m");
  require_non_negative(lateral.pad_damping_Ns_per_m, "track.lateral.pad_damping_Ns_per_m");
  require_positive(lateral.ballast_stiffness_N_per_m, "track.lateral.ballast_stiffness_N_per_m");
  require_non_negative(lateral.ballast_damping_Ns_per_m, "track.lateral.ballast_damping_Ns_per_m");
  require_positive(lateral.pad_roll_stiffness_Nm_per_rad,
                   "track.lateral.pad_roll_stiffness_Nm_per_rad");
  require_non_negative(lateral.pad_roll_damping_Nms_per_rad,
                       "track.lateral.pad_roll_damping_Nms_per_rad");
}

RailSection TrackOptions::load_rail_section() const {
  if (rail_file.empty()) {
    throw std::invalid_argument("track.rail: no section file for rail \"" + rail +
                                "\" (TrackOptions::rail_file, set by the deck)");
  }
  RailSection s = RailSection::load(rail_file);
  if (rail != rail_file.string()) s.name = rail;
  return s;
}

std::string TrackOptions::summary() const {
  std::ostringstream o;
  o << "track: rail " << rail << ", " << sleepers << " sleepers at " << sleeper_spacing_m
    << " m, sleeper " << sleeper_mass_kg << " kg; pad " << pad_stiffness_N_per_m << " N/m "
    << pad_damping_Ns_per_m << " Ns/m; ballast " << ballast_stiffness_N_per_m << " N/m "
    << ballast_damping_Ns_per_m << (table1_values == Table1Values::per_sleeper ? " Ns/m (per sleeper); lateral pad "
                                                                                : " Ns/m (per rail seat); lateral pad ")
    << lateral.pad_stiffness_N_per_m << " N/m, ballast " << lateral.ballast_stiffness_N_per_m
    << " N/m; modes to " << max_frequency_Hz << " Hz, rail damping " << rail_modal_damping;
  return o.str();
}

}  // namespace railvv::track
