// The cross-section of a rail as the Timoshenko rail model needs it (SI units), read from a
// `key,value,unit,source` CSV such as references/rails/uic60_60E1.csv:
//
//   track::RailSection rail = track::RailSection::load(path);   // railvv::InputError: file:line and what was expected
//
// The built-in UIC60 is a file like any other here: the deck layer finds it (TrackOptions::rail_file).
//
// The rail axis is the section centroid; the offsets (foot, head, gauge point) are measured from it
// along Z (up). The torsion axis is taken at the centroid (the shear-centre offset is not known).
#pragma once

#include <filesystem>
#include <string>

namespace railvv::track {

struct RailSection {
  std::string name;
  double area_m2 = 0.0;
  double second_moment_vertical_m4 = 0.0;  // Iy: vertical bending (w_z, psi_y)
  double second_moment_lateral_m4 = 0.0;   // Iz: lateral bending (w_y, psi_z)
  double torsion_constant_m4 = 0.0;        // St Venant J
  double polar_moment_m4 = 0.0;            // Ip = Iy + Iz: torsional inertia rho*Ip per metre
  double shear_coefficient_vertical = 0.0;
  double shear_coefficient_lateral = 0.0;
  double youngs_modulus_Pa = 0.0;
  double poisson_ratio = 0.0;
  double density_kg_per_m3 = 0.0;
  double height_m = 0.0;
  double centroid_above_foot_m = 0.0;
  double gauge_point_below_top_m = 0.0;

  double shear_modulus_Pa() const { return youngs_modulus_Pa / (2.0 * (1.0 + poisson_ratio)); }
  double mass_per_m() const { return density_kg_per_m3 * area_m2; }
  double foot_offset_m() const { return -centroid_above_foot_m; }              // z of the foot
  double head_top_offset_m() const { return height_m - centroid_above_foot_m; }  // z of the top
  double gauge_point_offset_m() const { return head_top_offset_m() - gauge_point_below_top_m; }

  // Named after the file's stem.
  static RailSection load(const std::filesystem::path& file);
  std::string summary() const;
};

}  // namespace railvv::track
