// Measured or tabulated profiles read from files, checked, and turned into a Profile.
//
// Formats (chosen by the file extension) and how their coordinates map to the profile frames of
// profile.hpp (lengths in the file in mm unless stated):
//   .csv  columns y_m,z_m or y_mm,z_mm ('#' lines are comments). Already in the profile frame:
//         wheel: y from the taping line towards the field side, z radius increase;
//         rail:  y towards the field side, z up, in the track plane as laid.
//   .prw  SIMPACK wheel profile: the spline block's shift.y/z, mirror.y/z, bound.* and
//         units.len.f are applied as SIMPACK does; the result is (s, z) of the wheel frame.
//   .prr  SIMPACK rail profile: processed (y, z) with z positive DOWN: s = y, z = -z.
//   .whl  MiniProf wheel: x from the back of the flange, z up from the taping-line height:
//         s = x - 70 mm (EN 13715 taping line), z = z.
//   .ban  MiniProf rail: X positive towards the gauge side, Y positive down: s = -X, z = -Y.
// '#' lines at the top of any file carry provenance and are skipped.
//
// Checks, each an error naming the file and the row (line number) and what was expected:
// non-numeric or NaN/infinite values, duplicate points, a self-intersecting outline, a profile
// that is not single-valued over the part that must be (wheel: from 2 mm below the flange crest
// to the field side; rail: gauge corner to field side), a wheel without a flange (crest < 15 mm above the taping line), a
// rail without a gauge corner (head not reaching 14 mm below its top on the gauge side).
//
//   Profile w = read_profile("references/profiles/MBench_S1002_v3.prw", ProfileKind::wheel);
//   std::vector<RawPoint> pts = read_profile_points(path, ProfileKind::rail);   // unchecked
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/geometry/profile.hpp"
#include "model/io/input_error.hpp"

namespace railvv::geometry {

class ProfileError : public InputError {
 public:
  using InputError::InputError;
};

struct RawPoint {
  double s = 0.0;  // m, profile frame
  double z = 0.0;  // m, profile frame
  int row = 0;     // line number in the file (1-based)
};

// The points in the profile frame, in file order; only syntax and finiteness are checked.
std::vector<RawPoint> read_profile_points(const std::filesystem::path& file, ProfileKind kind);

struct ProfileFitOptions {
  double grid_step_m = 2e-5;     // grid of the resulting Profile
  double bandwidth_m = 1.0e-3;   // half-width of the local quadratic regression window
};

// Checks the points (see above), keeps the single-valued contact range and fits the grid.
// `source` names the file in messages.
Profile make_profile(const std::vector<RawPoint>& points, ProfileKind kind,
                     const std::string& source, const ProfileFitOptions& options = {});

Profile read_profile(const std::filesystem::path& file, ProfileKind kind,
                     const ProfileFitOptions& options = {});

}  // namespace railvv::geometry
