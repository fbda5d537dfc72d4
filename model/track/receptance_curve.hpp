// The receptance sweep that `railvv receptance` writes and the report plots: the [receptance] deck
// section (model/deck/track_deck.hpp) turned into loads and probes of CoupledReceptance.
//
//   track::ReceptanceOptions o;                 // mid-span, vertical, both rails, point
//   o.position = track::ReceptancePosition::both;
//   for (const auto& row : track::receptance_curve(track, o)) ...   // f_Hz, position, ...
//   track::receptance_curve(track, o, [&](double done) { progress.advanced("receptance", done); });
//
// Load points: vertical force Z_T at the top of the rail head on the rail axis; lateral force Y_T
// at the gauge point height (14 mm below the top), so the lateral receptance includes rail roll.
// Positions: mid-span (x = d_j/2) or over a sleeper (x = 0) of each loaded rail. `rail` names the
// loaded rail for one-rail loading and the rail whose response is reported. Responses: point (at the
// load), transfer (same rail, transfer_distance_m further along) or cross_rail (the other rail at
// the same sleeper phase). Both rails loaded: equal unit loads in phase (same direction).
// Directions: geometry::Direction (model/geometry/direction.hpp), the wheelset's receptance's too.
#pragma once

#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "model/geometry/direction.hpp"
#include "model/parsing/name_table.hpp"
#include "model/track/curve.hpp"
#include "model/track/coupled_receptance.hpp"

namespace railvv::track {

enum class ReceptancePosition { mid_span, over_sleeper, both };
inline constexpr parsing::NameTable<ReceptancePosition, 3> kReceptancePositionNames{
    {{ReceptancePosition::mid_span, "mid_span"},
     {ReceptancePosition::over_sleeper, "over_sleeper"},
     {ReceptancePosition::both, "both"}}};
enum class ReceptanceLoading { one_rail, both_rails };
inline constexpr parsing::NameTable<ReceptanceLoading, 2> kReceptanceLoadingNames{
    {{ReceptanceLoading::both_rails, "both_rails"}, {ReceptanceLoading::one_rail, "one_rail"}}};
// Where the rail's response is taken. Not the wheelset's WheelReceptanceResponse
// (model/wheelset/wheelset_receptance.hpp): a rail has a transfer receptance along itself and a
// cross_rail one across the sleepers; a wheel has no "along", and its cross_wheel one is across the
// axle. Same words for the point receptance, different sets, hence two enums named for their part.
enum class RailReceptanceResponse { point, transfer, cross_rail };
inline constexpr parsing::NameTable<RailReceptanceResponse, 3> kRailReceptanceResponseNames{
    {{RailReceptanceResponse::point, "point"},
     {RailReceptanceResponse::transfer, "transfer"},
     {RailReceptanceResponse::cross_rail, "cross_rail"}}};

struct ReceptanceOptions {
  ReceptancePosition position = ReceptancePosition::mid_span;
  geometry::Direction direction = geometry::Direction::vertical;
  ReceptanceLoading loading = ReceptanceLoading::both_rails;
  RailReceptanceResponse response = RailReceptanceResponse::point;
  Side rail = Side::outer;
  double transfer_distance_m = 0.6;
  double f_min_Hz = 10.0;
  double f_max_Hz = 3000.0;
  int points = 500;  // logarithmically spaced, both ends included

  void validate() const;  // std::invalid_argument naming the [receptance] key
};

struct ReceptanceRow {
  double f_Hz = 0.0;
  std::string position;   // "mid_span" | "over_sleeper"
  std::string direction;  // "vertical" | "lateral"
  std::complex<double> receptance_m_per_N;
};

std::vector<double> log_frequencies(double f_min_Hz, double f_max_Hz, int points);
// `progress` is called after each frequency solved with the fraction of all the curve's solves
// (every position and direction) done, for a command's progress line.
std::vector<ReceptanceRow> receptance_curve(const Track& track, const ReceptanceOptions& options,
                                            const std::function<void(double)>& progress = {});

// The loads and probe of one (position, direction) of `options`, for building CoupledReceptance.
struct ReceptanceSetup {
  std::vector<AxisLoad> loads;
  AxisProbe probe;
};
ReceptanceSetup receptance_setup(const Track& track, const ReceptanceOptions& options,
                                 ReceptancePosition position, geometry::Direction direction);

const char* to_string(ReceptancePosition p);

}  // namespace railvv::track
