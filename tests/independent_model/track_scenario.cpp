#include "track_scenario.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>

#include <toml++/toml.h>

namespace railvv_independent {

namespace {

namespace fs = std::filesystem;

// Keys railvv's deck writes that this code reads without using, and why it may.
const std::set<std::string> kUnusedTrackKeys = {
    "sleeper_roll_inertia_kg_m2",  // both rails loaded in phase: the sleeper heaves, it does not roll
    "max_frequency_Hz",            // railvv's modal cut-off: the Green's function has no modes to cut
    "residual_flexibility",        // the cut-off's correction, likewise
    "rail_half_distance_m",        // where the rails sit across the track: lateral and curving only
    "lateral",                     // [track.lateral]: this code is vertical only
};

std::string where(const fs::path& file, const toml::node& node) {
  return file.filename().string() + ": line " + std::to_string(node.source().begin.line);
}

double positive(const fs::path& file, const toml::table& track, const std::string& key, bool zero_allowed = false) {
  const toml::node* node = track.get(key);
  if (node == nullptr) throw BadInput(file.filename().string() + ": [track] key '" + key + "' missing");
  const std::optional<double> v = node->value<double>();
  if (!v || !std::isfinite(*v) || *v < 0.0 || (!zero_allowed && *v == 0.0))
    throw BadInput(where(file, *node) + ", [track] key '" + key + "': expected a " +
                   (zero_allowed ? "non-negative" : "positive") + " number");
  return *v;
}

std::string text(const fs::path& file, const toml::table& track, const std::string& key) {
  const toml::node* node = track.get(key);
  if (node == nullptr) throw BadInput(file.filename().string() + ": [track] key '" + key + "' missing");
  const std::optional<std::string> v = node->value<std::string>();
  if (!v) throw BadInput(where(file, *node) + ", [track] key '" + key + "': expected a string");
  return *v;
}

// The rail section CSV: `key,value,unit,source` rows, `#` comment lines.
std::map<std::string, double> read_rail_values(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw BadInput(csv.filename().string() + ": missing (the rail section the deck names)");
  std::map<std::string, double> values;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#' || line.rfind("key,", 0) == 0) continue;
    const std::size_t c1 = line.find(','), c2 = line.find(',', c1 + 1);
    if (c1 == std::string::npos)
      throw BadInput(csv.filename().string() + ": line " + std::to_string(n) + ": expected key,value,unit,source");
    const std::string key = line.substr(0, c1), cell = line.substr(c1 + 1, c2 - c1 - 1);
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0' || !std::isfinite(v))
      throw BadInput(csv.filename().string() + ": line " + std::to_string(n) + ", key '" + key +
                     "': expected a number, got '" + cell + "'");
    values[key] = v;
  }
  return values;
}

double rail_value(const fs::path& csv, const std::map<std::string, double>& values, const std::string& key) {
  const auto it = values.find(key);
  if (it == values.end()) throw BadInput(csv.filename().string() + ": key '" + key + "' missing");
  if (!(it->second > 0.0)) throw BadInput(csv.filename().string() + ", key '" + key + "': expected a positive number");
  return it->second;
}

}  // namespace

EulerRingTrack read_track_scenario(const fs::path& deck) {
  toml::table root;
  try {
    root = toml::parse_file(deck.string());
  } catch (const toml::parse_error& e) {
    throw BadInput(deck.filename().string() + ": line " + std::to_string(e.source().begin.line) + ": " +
                   std::string(e.description()));
  }
  for (const auto& [key, node] : root)
    if (key.str() != "track")
      throw BadInput(where(deck, node) + ": key '" + std::string(key.str()) + "': this code reads [track] only");
  const toml::table* track = root["track"].as_table();
  if (track == nullptr) throw BadInput(deck.filename().string() + ": no [track] table");

  const std::set<std::string> used = {"rail", "sleeper_spacing_m", "sleepers", "sleeper_mass_kg",
                                      "pad_stiffness_N_per_m", "pad_damping_Ns_per_m", "ballast_stiffness_N_per_m",
                                      "ballast_damping_Ns_per_m", "table1_values", "rail_modal_damping"};
  for (const auto& [key, node] : *track)
    if (!used.count(std::string(key.str())) && !kUnusedTrackKeys.count(std::string(key.str())))
      throw BadInput(where(deck, node) + ": unknown [track] key '" + std::string(key.str()) + "'");

  const toml::node* sleepers = track->get("sleepers");
  const std::optional<int64_t> n = sleepers ? sleepers->value<int64_t>() : std::nullopt;
  if (!n || *n < 2 || *n > 100000)
    throw BadInput(deck.filename().string() + ", [track] key 'sleepers': expected an integer from 2 to 100000");
  const std::string reading = text(deck, *track, "table1_values");
  if (reading != "per_rail_seat" && reading != "per_sleeper")
    throw BadInput(deck.filename().string() + ", [track] key 'table1_values': expected \"per_rail_seat\" or "
                   "\"per_sleeper\", got \"" + reading + "\"");
  // per_sleeper: the values are the whole sleeper's, shared by its two rail seats (docs/deck-reference.md).
  const double seat_share = reading == "per_sleeper" ? 0.5 : 1.0;

  const fs::path rail_csv = deck.parent_path() / text(deck, *track, "rail");
  const std::map<std::string, double> rail = read_rail_values(rail_csv);

  EulerRingTrack t;
  t.bending_stiffness_N_m2 =
      rail_value(rail_csv, rail, "youngs_modulus_Pa") * rail_value(rail_csv, rail, "second_moment_vertical_m4");
  t.mass_per_length_kg_per_m = rail_value(rail_csv, rail, "density_kg_per_m3") * rail_value(rail_csv, rail, "area_m2");
  t.modal_damping_ratio = positive(deck, *track, "rail_modal_damping", true);
  if (t.modal_damping_ratio >= 1.0)
    throw BadInput(deck.filename().string() + ", [track] key 'rail_modal_damping': expected a ratio below 1");
  t.bay_m = positive(deck, *track, "sleeper_spacing_m");
  t.supports = static_cast<int>(*n);
  t.pad_N_per_m = seat_share * positive(deck, *track, "pad_stiffness_N_per_m");
  t.pad_Ns_per_m = seat_share * positive(deck, *track, "pad_damping_Ns_per_m", true);
  t.sleeper_mass_per_rail_kg = 0.5 * positive(deck, *track, "sleeper_mass_kg", true);  // in phase: half each
  t.ballast_N_per_m = seat_share * positive(deck, *track, "ballast_stiffness_N_per_m");
  t.ballast_Ns_per_m = seat_share * positive(deck, *track, "ballast_damping_Ns_per_m", true);
  return t;
}

}  // namespace railvv_independent
