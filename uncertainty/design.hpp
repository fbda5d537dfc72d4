// What a sweep varies and where: the factors (deck keys over a range or a list of readings) and
// the designs that turn them into points, each point a set of deck overrides. `railvv sweep
// --vary KEY=SPEC` (harness/sweep) and the validation cases' bands under uncertainty
// (uncertainty/band_study.hpp) both use it.
//
//   std::vector<uncertainty::Factor> f{uncertainty::Factor::parse("excitation.flat_length_m=0.03:0.07:5"),
//                                      uncertainty::Factor::parse("run.speed_kmh=100,150,200")};
//   uncertainty::Design d = uncertainty::Design::parse("oat");
//   std::vector<uncertainty::DesignPoint> points = uncertainty::make_points(f, d);  // point 0: the nominal decks
//
// SPEC is a list `v1,v2,...` (numbers, true/false or strings: deck::Override::parse_value) or a
// range `lo:hi` of numbers, optionally `lo:hi:N`. Designs:
//   oat      one at a time: point 0 has no override (the nominal decks), then each factor over
//            its values with the others nominal; a range gives N levels evenly from lo to hi
//            (N from the spec, else `levels`)
//   grid     the full factorial of the factors' values (ranges as levels), the last factor
//            varying fastest
//   lhs:N    a Latin hypercube of N points: each factor's [0, 1) is cut into N strata and every
//            stratum holds one point, at a uniform position in it; a range maps [0, 1) onto
//            [lo, hi], a list onto its values in equal shares
//   sobol:N  N points of Boost.Random's Sobol sequence over the factors (one dimension each),
//            from its `seed`-th point (1: its first, which is not the origin: Boost's sequence
//            leaves the corner of the box out), mapped as lhs
// lhs draws from boost::random::mt19937 seeded with `seed`, so every design is reproducible.
// Bad specs throw SweepError with the offending argument.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/deck/deck.hpp"
#include "model/io/input_error.hpp"
#include "model/parsing/name_table.hpp"

namespace railvv::uncertainty {

// Bad input to a sweep (a spec, a design, a command that does not match its output folder).
class SweepError : public InputError {
 public:
  using InputError::InputError;
};

// A factor given as a range of numbers, `lo:hi` or `lo:hi:N`.
struct FactorRange {
  double lo = 0.0;
  double hi = 0.0;
  std::optional<int> levels;  // from `lo:hi:N`
};

struct Factor {
  std::string key;                            // dotted deck key
  std::vector<deck::Override::Value> values;  // a list (empty for a range)
  std::optional<FactorRange> range;

  static Factor parse(const std::string& argument);  // "KEY=SPEC"
  // The spec as given back: "0.03:0.07" or "100,150,200" (for sweep.json).
  std::string spec_text() const;
  // The values of a list, or `levels` points from lo to hi of a range.
  std::vector<deck::Override::Value> levels(int default_levels) const;
  // The value at u in [0, 1): lo + u (hi - lo), or the list's value of index floor(u n).
  deck::Override::Value at(double u) const;
};

struct Design {
  enum class Kind { oat, grid, lhs, sobol };
  Kind kind = Kind::oat;
  int points = 0;            // lhs, sobol
  std::uint64_t seed = 1;    // lhs: the generator's seed; sobol: the first point (1-based)
  int levels = 5;            // oat, grid: levels of a range without its own

  static Design parse(const std::string& text);  // "oat", "grid", "lhs:N", "sobol:N"
  std::string text() const;
  // Whether a kind takes a point count, written NAME:N.
  static bool counted(Kind k) { return k == Kind::lhs || k == Kind::sobol; }
};

inline constexpr parsing::NameTable<Design::Kind, 4> kDesignKindNames{
    {{Design::Kind::oat, "oat"}, {Design::Kind::grid, "grid"}, {Design::Kind::lhs, "lhs"}, {Design::Kind::sobol, "sobol"}}};

// One point of a design: the overrides that make its decks.
struct DesignPoint {
  int index = 0;
  deck::Overrides overrides;  // one per factor (none for the oat nominal point)
};

std::vector<DesignPoint> make_points(const std::vector<Factor>& factors, const Design& design);

// The unit of a deck key from its suffix (`flat_length_m` -> "m", `speed_kmh` -> "km/h"); "-"
// for a dimensionless or a string key.
std::string unit_of_key(const std::string& key);

}  // namespace railvv::uncertainty
