// The excitation of a run: rail irregularities per rail (harmonic corrugation or random roughness)
// and the wheel's out-of-roundness (a rounded flat or random wheel roughness), built once from
// ExcitationOptions and then evaluated in the time loop.
//
//   ExcitationOptions o;                     // kind = none by default
//   o.kind = ExcitationKind::corrugation;    // Section 5.1: 60 mm, 2.42 um
//   Excitation e = build_excitation(o, /*wheel_radius_m=*/0.46);
//   double z = e.rail_height_m(Rail::outer, x_m);   // > 0: a bump on the rail
//   double w = e.wheel_radial_deviation_m(s_m);     // < 0: material removed from the wheel
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "model/excitation/cosine_profile.hpp"
#include "model/excitation/random_roughness.hpp"
#include "model/excitation/rolling_drop.hpp"
#include "model/excitation/wheel_flat.hpp"
#include "model/geometry/frame.hpp"
#include "model/parsing/name_table.hpp"

namespace railvv::excitation {

enum class ExcitationKind { none, corrugation, random, wheel_flat };
inline constexpr parsing::NameTable<ExcitationKind, 4> kExcitationKindNames{{{ExcitationKind::none, "none"},
                                                                           {ExcitationKind::corrugation, "corrugation"},
                                                                           {ExcitationKind::random, "random"},
                                                                           {ExcitationKind::wheel_flat, "wheel_flat"}}};
// What of a wheel flat reaches the contact: its radial deviation z at the nominal contact point
// (the paper's reading) or the rolling drop of its outline over a rigid rail (RollingDrop).
enum class FlatForm { radial_deviation, rolling_drop };
inline constexpr parsing::NameTable<FlatForm, 2> kFlatFormNames{
    {{FlatForm::radial_deviation, "radial_deviation"}, {FlatForm::rolling_drop, "rolling_drop"}}};

struct ExcitationOptions {
  ExcitationKind kind = ExcitationKind::none;
  // corrugation: the paper's Section 5.1 case (λ = one tenth of the 0.6 m bay). NB: 2.42 um is
  // the paper's value, not the ISO 3095:2013 limit at 6.3 cm (a 1.57 um sine).
  double wavelength_m = 0.060;
  double amplitude_m = 2.42e-6;
  double outer_phase_rad = 0.0;
  double inner_phase_rad = 0.0;
  // random: a band spectrum file (default the ISO 3095 limit) or a measured profile.
  std::filesystem::path spectrum_file;  // empty: no band spectrum (profile_file used instead)
  std::filesystem::path profile_file;   // measured rail roughness, distance_m,height_m
  double shortest_wavelength_m = 0.00315;  // ISO 3095 table range, for profile analysis
  double longest_wavelength_m = 0.40;
  RandomRoughnessOptions random;
  std::filesystem::path wheel_spectrum_file;  // optional random wheel roughness
  // wheel_flat: Section 5.3, 50 mm rounded flat on both wheels in phase.
  double flat_length_m = 0.050;
  std::optional<double> flat_depth_m;  // empty: l²/(16 R0) (RoundedWheelFlat)
  double flat_angle_rad = M_PI;  // flat centre half a revolution away at t = 0
  FlatForm flat_form = FlatForm::radial_deviation;

  std::string summary() const;
};

class Excitation {
 public:
  double rail_height_m(geometry::Side rail, double x_m) const;
  double rail_slope(geometry::Side rail, double x_m) const;
  // Radial deviation of the wheel's running surface at the contact point after rolling s metres
  // (both wheels in phase, as in the paper); with FlatForm::rolling_drop the flat's part is -D.
  double wheel_radial_deviation_m(double rolled_distance_m) const;
  double wheel_radial_slope(double rolled_distance_m) const;

  const CosineProfile& rail_profile(geometry::Side rail) const { return rail == geometry::Side::outer ? outer_ : inner_; }
  const CosineProfile& wheel_profile() const { return wheel_; }  // random wheel roughness (no flat)
  const std::optional<RoundedWheelFlat>& flat() const { return flat_; }
  const std::optional<RollingDrop>& rolling_drop() const { return drop_; }  // rolling_drop form only
  std::string summary() const;

 private:
  friend Excitation build_excitation(const ExcitationOptions&, double);
  CosineProfile outer_, inner_, wheel_;
  std::optional<RoundedWheelFlat> flat_;
  std::optional<RollingDrop> drop_;
};

Excitation build_excitation(const ExcitationOptions& options, double wheel_radius_m);

}  // namespace railvv::excitation
