#include "model/track/rail_section.hpp"

#include <libfccp/csv.h>

#include <cmath>
#include <map>
#include <sstream>

#include "model/io/input_error.hpp"
#include "model/parsing/parse_number.hpp"

namespace railvv::track {

namespace {

// A user's rail CSV is input like a deck: "FILE[:LINE]: what was expected" (model/io/input_error.hpp).
[[noreturn]] void fail(const std::filesystem::path& file, long line, const std::string& what) {
  throw InputError(file.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

}  // namespace

RailSection RailSection::load(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) fail(file, 0, "rail section file not found");
  std::map<std::string, std::pair<double, int>> values;
  try {
    io::CSVReader<4, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>,
                  io::throw_on_overflow, io::single_and_empty_line_comment<'#'>>
        in(file.string());
    in.read_header(io::ignore_extra_column, "key", "value", "unit", "source");
    // The value is read as text: fccp's own number parser reads an empty cell as 0 and loops
    // for ever on an exponent of -2^31.
    std::string key, value, unit, source;
    while (in.read_row(key, value, unit, source)) {
      const std::optional<double> v = parsing::parse_finite(value);
      if (!v) fail(file, in.get_file_line(), "value of '" + key + "': expected a finite number, got \"" + value + "\"");
      values[key] = {*v, static_cast<int>(in.get_file_line())};
    }
  } catch (const io::error::base& e) {
    fail(file, 0, std::string("rail section: ") + e.what() + " (expected the columns key,value,unit,source)");
  }
  RailSection s;
  s.name = file.stem().string();
  auto get = [&](const char* key, bool positive) {
    auto it = values.find(key);
    if (it == values.end()) fail(file, 0, std::string("missing row '") + key + "'");
    const double v = it->second.first;
    if (positive ? !(v > 0.0) : !(v >= 0.0))
      fail(file, it->second.second,
           std::string("'") + key + "' must be " + (positive ? "> 0" : ">= 0") + ", got " + std::to_string(v));
    return v;
  };
  s.area_m2 = get("area_m2", true);
  s.second_moment_vertical_m4 = get("second_moment_vertical_m4", true);
  s.second_moment_lateral_m4 = get("second_moment_lateral_m4", true);
  s.torsion_constant_m4 = get("torsion_constant_m4", true);
  s.polar_moment_m4 = get("polar_moment_m4", true);
  s.shear_coefficient_vertical = get("shear_coefficient_vertical", true);
  s.shear_coefficient_lateral = get("shear_coefficient_lateral", true);
  s.youngs_modulus_Pa = get("youngs_modulus_Pa", true);
  s.poisson_ratio = get("poisson_ratio", false);
  s.density_kg_per_m3 = get("density_kg_per_m3", true);
  s.height_m = get("height_m", true);
  s.centroid_above_foot_m = get("centroid_above_foot_m", true);
  s.gauge_point_below_top_m = get("gauge_point_below_top_m", false);
  if (s.poisson_ratio >= 0.5) fail(file, values.at("poisson_ratio").second, "'poisson_ratio' must be < 0.5");
  if (s.centroid_above_foot_m >= s.height_m)
    fail(file, values.at("centroid_above_foot_m").second, "'centroid_above_foot_m' must be below 'height_m'");
  return s;
}

std::string RailSection::summary() const {
  std::ostringstream o;
  o << "rail " << name << ": A " << area_m2 * 1e4 << " cm2, Iy " << second_moment_vertical_m4 * 1e8
    << " cm4, Iz " << second_moment_lateral_m4 * 1e8 << " cm4, J " << torsion_constant_m4 * 1e8
    << " cm4, kappa " << shear_coefficient_vertical << "/" << shear_coefficient_lateral << ", "
    << mass_per_m() << " kg/m";
  return o.str();
}

}  // namespace railvv::track
