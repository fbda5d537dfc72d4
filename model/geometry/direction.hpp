// The direction across the track along which a load acts or a response is taken, one vocabulary
// for the track's and the wheelset's receptances, the decay rate and measured receptance data:
// vertical along +Z_T, lateral along +Y_T (model/geometry/frame.hpp), or both, a sweep over the
// two (an option's value, never the direction of one load).
//
//   o.direction = t.choice("direction", o.direction, geometry::kDirectionNames);   // a deck key
//   for (geometry::Direction d : geometry::directions_of(o.direction))
//     load(geometry::unit_vector(d));  row.direction = geometry::name(d);
#pragma once

#include <Eigen/Core>
#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

#include "model/parsing/name_table.hpp"

namespace railvv::geometry {

enum class Direction { vertical, lateral, both };

inline constexpr parsing::NameTable<Direction, 3> kDirectionNames{
    {{Direction::vertical, "vertical"}, {Direction::lateral, "lateral"}, {Direction::both, "both"}}};

constexpr const char* name(Direction d) { return parsing::name_of(kDirectionNames, d); }

// The single directions a sweep covers, vertical first: both gives {vertical, lateral}.
inline std::vector<Direction> directions_of(Direction d) {
  if (d == Direction::both) return {Direction::vertical, Direction::lateral};
  return {d};
}

// +Z_T for vertical, +Y_T for lateral; both is no one direction: std::invalid_argument.
inline Eigen::Vector3d unit_vector(Direction d) {
  if (d == Direction::both) throw std::invalid_argument("geometry::unit_vector: one direction, not both");
  return d == Direction::vertical ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
}

}  // namespace railvv::geometry
