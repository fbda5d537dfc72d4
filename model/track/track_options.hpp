// The parameters of the cyclic track, [track] and [track.lateral] of a deck (model/deck/track_deck.hpp).
// Defaults are Table 1 of Martinez-Casas et al. (2014) where it gives a value, read as: pad values
// per rail seat, sleeper mass for the whole sleeper (carrying both rails), ballast per rail seat
// (or pad and ballast per sleeper: Table1Values).
// The lateral values come from the literature (references/track/lateral_support_literature.csv).
//
//   track::TrackOptions o;            // Table 1
//   o.sleepers = 140; o.validate();   // std::invalid_argument naming the deck key
//   o.rail_file = deck::builtin_rail_file(root, o.rail);  // what a deck does for "UIC60"
#pragma once

#include <filesystem>
#include <string>

#include "model/parsing/name_table.hpp"
#include "model/track/rail_section.hpp"

namespace railvv::track {

// Lateral (Y) and roll supports: not in Table 1.
struct LateralSupportOptions {
  double pad_stiffness_N_per_m = 3.75e8;          // per rail seat, lateral, at the rail foot
  double pad_damping_Ns_per_m = 5.0e4;
  double ballast_stiffness_N_per_m = 5.42e7;      // per rail seat, lateral, on the sleeper
  double ballast_damping_Ns_per_m = 8.61e4;
  double pad_roll_stiffness_Nm_per_rad = 1.875e6;  // rail roll on the pad, k_pad b^2/12
  double pad_roll_damping_Nms_per_rad = 93.75;     // c_pad b^2/12
};

// How the four Table 1 values of the vertical support (pad and track-bed stiffness and damping)
// are read; the paper does not say. per_rail_seat: each is one rail seat's, and a sleeper carries
// two (its bed stiffness is then twice the value). per_sleeper: each is the whole sleeper's, shared
// by its two rail seats: each rail seat's pad and each of the sleeper's two bed elements (under the
// rail seats) take half, so that both pads together, and the bed, give the value itself. The
// sleeper's mass and roll inertia (whole sleeper) and [track.lateral] (literature values per rail
// seat) read the same either way.
enum class Table1Values { per_rail_seat, per_sleeper };
inline constexpr parsing::NameTable<Table1Values, 2> kTable1ValuesNames{
    {{Table1Values::per_rail_seat, "per_rail_seat"}, {Table1Values::per_sleeper, "per_sleeper"}}};

struct TrackOptions {
  std::string rail = "UIC60";          // built-in name or a rail section CSV, as the deck names it
  // The section file behind `rail` (model/deck/builtin_data.hpp resolves built-in names); the
  // deck sets it, code without a deck must.
  std::filesystem::path rail_file;
  double sleeper_spacing_m = 0.6;      // bay d on the track centre line
  int sleepers = 70;                   // N; cyclic length N*d
  double sleeper_mass_kg = 324.0;      // whole sleeper (vertical, lateral)
  double sleeper_roll_inertia_kg_m2 = 182.5;  // about X_T; 324 kg x 2.6^2/12
  double pad_stiffness_N_per_m = 1e9;  // vertical, per rail seat (or per sleeper: table1_values)
  double pad_damping_Ns_per_m = 50e3;
  double ballast_stiffness_N_per_m = 200e6;  // vertical, per rail seat (or per sleeper)
  double ballast_damping_Ns_per_m = 150e3;
  Table1Values table1_values = Table1Values::per_rail_seat;  // how the four values above are read
  double max_frequency_Hz = 8000.0;    // every free-rail mode below this is kept
  double rail_modal_damping = 0.01;    // modal damping ratio of the rail modes (loss factor 0.02)
  // Add the quasi-static flexibility of the rail modes above max_frequency_Hz to the frequency
  // response (mode-acceleration correction; the point-load shear deflection of a Timoshenko beam
  // converges only as 1/k_max without it).
  bool residual_flexibility = true;
  double rail_half_distance_m = 0.753;  // half distance between the rail axes, s
  LateralSupportOptions lateral;

  // One rail seat's share of a value of the vertical pad or track bed as table1_values reads it:
  // the value itself per_rail_seat, half of it per_sleeper.
  double per_rail_seat(double table1_value) const {
    return table1_values == Table1Values::per_sleeper ? 0.5 * table1_value : table1_value;
  }

  // Throws std::invalid_argument naming the [track] key at fault.
  void validate() const;
  // The section read from rail_file, named `rail` (the file's stem where `rail` is the file itself);
  // std::invalid_argument without a rail_file, std::runtime_error from RailSection::load.
  RailSection load_rail_section() const;
  std::string summary() const;
};

}  // namespace railvv::track
