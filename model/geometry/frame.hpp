// The one place where the trajectory frame's axes and the names of the two sides (wheels and rails)
// are fixed for the project.
//
// Trajectory frame X_T Y_T Z_T (paper, Section 2): origin at the undeformed wheelset centre,
// X_T forward (direction of travel), Z_T up (normal to the canted track plane), right-handed, so
//
//   **Y_T points to the left of the direction of travel, and the curve is a RIGHT-hand curve:
//   Y_T points towards the OUTSIDE of the curve.**
//
// The `outer` wheel and rail are at Y_T > 0, the `inner` ones at Y_T < 0 (on tangent track, outer
// = left). The curve's centre lies at Y_T = -R, so the trajectory frame yaws at -V/R about Z_T;
// the cant raises the outer rail (a positive rotation about X_T). The wheelset's spin about Y_T is
// positive when rolling forward (spin velocity Omega*J*u, J as in eq. (2) of the paper;
// docs/conventions.md#wheelset-coordinates-and-angles).
// A lateral displacement y > 0 moves the wheelset towards the outer rail; a positive yaw angle of
// attack turns its heading towards the outer rail (the flange of the leading wheelset attacks).
//
// Every side-dependent quantity is computed in a side-local frame: eta = sign(wheel) * Y_T, the
// distance from the track centre line, positive outwards (towards the field side of that rail).
// Profiles themselves use their own frames (model/geometry/profile.hpp).
//
// Reported contact forces (docs/conventions.md#reported-contact-forces) are those the wheel exerts
// on the rail, in the trajectory frame: vertical positive downwards, lateral positive along +Y_T
// (towards the outside of the curve), longitudinal positive along +X_T (direction of travel).
#pragma once

#include <array>

#include "model/parsing/name_table.hpp"

namespace railvv::geometry {

// The two sides of the track, naming its wheels and its rails alike: the outer wheel runs on the
// outer rail (track::Side and excitation's rails are this type).
enum class Side { outer = 0, inner = 1 };

inline constexpr std::array<Side, 2> kSides = {Side::outer, Side::inner};

// +1 for the outer side (Y_T > 0), -1 for the inner one: eta = side_sign(w) * Y_T.
constexpr double side_sign(Side s) { return s == Side::outer ? 1.0 : -1.0; }

// 0 outer, 1 inner: the index of a side's entry in the per-side arrays.
constexpr int index(Side s) { return static_cast<int>(s); }

// The sides' names, for a deck (a [receptance] `rail`), a written file and a message.
inline constexpr parsing::NameTable<Side, 2> kSideNames{{{Side::outer, "outer"}, {Side::inner, "inner"}}};

constexpr const char* name(Side s) { return parsing::name_of(kSideNames, s); }

// The other side: the rail across the track, the wheel at the axle's other end.
constexpr Side opposite(Side s) { return s == Side::outer ? Side::inner : Side::outer; }

}  // namespace railvv::geometry
