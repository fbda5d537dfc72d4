// The wheelset's meridian half-section: the closed polygon whose revolution about the axle is the
// wheelset solid (axle, wheels, brake discs), read from CSV and validated.
//
//   WheelsetSection s = read_wheelset_section("references/wheelsets/trailer_920_s1002.csv");
//   SectionIntegrals exact = s.integrals(7850.0);   // mass, centre of mass, inertia (Green)
//
// CSV: '#' comment lines, a header `y_m,r_m`, then one vertex per row: y along the axle (Y_T),
// r >= 0 the distance from the axle. The last row repeats the first (closed polygon). The outline
// must contain at least one edge on the axis (r = 0), must not intersect itself, and may be
// clockwise or counter-clockwise (stored counter-clockwise in the (y, r) plane).
// Every violation throws SectionError naming the file and the row (file line).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/io/input_error.hpp"

namespace railvv::geometry {

class SectionError : public InputError {
 public:
  using InputError::InputError;
};

// Exact integrals over the solid of revolution of the polygon, for a uniform density.
struct SectionIntegrals {
  double mass_kg = 0.0;
  double centre_y_m = 0.0;            // centre of mass on the axle
  double axial_inertia_kg_m2 = 0.0;   // about the axle
  double diametral_inertia_kg_m2 = 0.0;  // about a diameter through the centre of mass
  double meridian_area_m2 = 0.0;
};

struct WheelsetSection {
  std::vector<Eigen::Vector2d> vertices;  // (y, r), counter-clockwise, not repeated at the end
  std::string source;                     // file name (or a label) for messages and hashing

  // Exact (Green's theorem, Gauss-Legendre on each edge) integrals of the revolved solid.
  SectionIntegrals integrals(double density_kg_per_m3) const;
  double max_radius_m() const;
  double min_y_m() const;
  double max_y_m() const;
  // Radius of the outline's outermost point above axial position y (the tread at a wheel), or 0.
  double outer_radius_at(double y_m) const;
};

// Validates `points` (closed: last == first) and returns the section. `lines[i]` is the file line of
// points[i] for messages (empty: rows are numbered from 1).
WheelsetSection make_wheelset_section(std::vector<Eigen::Vector2d> points, const std::string& source,
                                      const std::vector<int>& lines = {});

WheelsetSection read_wheelset_section(const std::filesystem::path& csv_file);

// A rectangle [0, radius] x [-length/2, length/2]: a solid cylinder (verification).
WheelsetSection cylinder_section(double radius_m, double length_m);

}  // namespace railvv::geometry
