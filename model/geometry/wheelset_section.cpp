#include "model/geometry/wheelset_section.hpp"

#include <libfccp/csv.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include "model/parsing/parse_number.hpp"

namespace railvv::geometry {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Closed segments [p0,p1] and [q0,q1] share a point.
bool segments_touch(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
                    const Eigen::Vector2d& q1, double eps) {
  const auto orient = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const double v = cross(b - a, c - a);
    const double scale = (b - a).norm() * (c - a).norm();
    return std::abs(v) <= eps * scale ? 0 : (v > 0 ? 1 : -1);
  };
  const auto on_segment = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return std::min(a.x(), b.x()) - eps <= c.x() && c.x() <= std::max(a.x(), b.x()) + eps &&
           std::min(a.y(), b.y()) - eps <= c.y() && c.y() <= std::max(a.y(), b.y()) + eps;
  };
  const int o1 = orient(p0, p1, q0), o2 = orient(p0, p1, q1), o3 = orient(q0, q1, p0),
            o4 = orient(q0, q1, p1);
  if (o1 != o2 && o3 != o4 && o1 * o2 <= 0 && o3 * o4 <= 0 && (o1 != 0 || o2 != 0)) return true;
  if (o1 == 0 && on_segment(p0, p1, q0)) return true;
  if (o2 == 0 && on_segment(p0, p1, q1)) return true;
  if (o3 == 0 && on_segment(q0, q1, p0)) return true;
  if (o4 == 0 && on_segment(q0, q1, p1)) return true;
  return false;
}

}  // namespace

WheelsetSection make_wheelset_section(std::vector<Eigen::Vector2d> points, const std::string& source,
                                      const std::vector<int>& lines) {
  const auto row = [&](std::size_t i) {
    std::ostringstream s;
    s << source << ":" << (lines.empty() ? static_cast<int>(i) + 1 : lines.at(i));
    return s.str();
  };
  if (points.size() < 4)
    throw SectionError(source + ": a closed polygon needs at least 3 vertices and the first repeated "
                       "as the last row; got " + std::to_string(points.size()) + " rows");
  double scale = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()))
      throw SectionError(row(i) + ": non-finite coordinate");
    if (points[i].y() < 0.0)
      throw SectionError(row(i) + ": r_m = " + std::to_string(points[i].y()) +
                         " < 0 (the half-section lies at r >= 0)");
    scale = std::max(scale, points[i].cwiseAbs().maxCoeff());
  }
  const double eps = 1e-9 * scale;
  if ((points.front() - points.back()).norm() > eps)
    throw SectionError(row(points.size() - 1) + ": open polygon: the last row must repeat the first (" +
                       row(0) + ")");
  points.pop_back();
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i)
    if ((points[(i + 1) % n] - points[i]).norm() <= eps)
      throw SectionError(row((i + 1) % n) + ": repeats the previous vertex (zero-length edge)");
  // Self-intersection: every pair of non-adjacent edges must be disjoint; adjacent edges may only
  // share their common vertex (no fold-back).
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p0 = points[i];
    const auto& p1 = points[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto& q0 = points[j];
      const auto& q1 = points[(j + 1) % n];
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) {
        const Eigen::Vector2d a = (j == i + 1) ? p0 : q0, b = (j == i + 1) ? p1 : p0,
                              c = (j == i + 1) ? q1 : p1;
        if (std::abs(cross(b - a, c - b)) <= 1e-12 * (b - a).norm() * (c - b).norm() &&
            (b - a).dot(c - b) < 0.0)
          throw SectionError(row(j) + ": the outline folds back on itself at this vertex");
        continue;
      }
      if (segments_touch(p0, p1, q0, q1, eps))
        throw SectionError(source + ": self-intersecting polygon: the edge from row " +
                           row(i).substr(source.size() + 1) + " crosses the edge from row " +
                           row(j).substr(source.size() + 1));
    }
  }
  bool has_axis = false;
  for (std::size_t i = 0; i < n; ++i)
    if (points[i].y() <= eps && points[(i + 1) % n].y() <= eps) has_axis = true;
  if (!has_axis)
    throw SectionError(source + ": no axis segment: the outline must contain an edge on r = 0 "
                       "(the axle's centre line), e.g. the rows (y_min, 0) and (y_max, 0)");
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) area2 += cross(points[i], points[(i + 1) % n]);
  if (std::abs(area2) <= eps * eps) throw SectionError(source + ": the polygon has zero area");
  if (area2 < 0.0) std::reverse(points.begin(), points.end());
  for (auto& p : points)
    if (p.y() <= eps) p.y() = 0.0;
  WheelsetSection s;
  s.vertices = std::move(points);
  s.source = source;
  return s;
}

WheelsetSection read_wheelset_section(const std::filesystem::path& csv_file) {
  const std::string name = csv_file.string();
  if (!std::filesystem::exists(csv_file)) throw SectionError(name + ": wheelset section file not found");
  std::vector<Eigen::Vector2d> points;
  std::vector<int> lines;
  try {
    io::CSVReader<2, io::trim_chars<' ', '\t'>, io::no_quote_escape<','>, io::throw_on_overflow,
                  io::single_and_empty_line_comment<'#'>>
        in(name);
    in.read_header(io::ignore_no_column, "y_m", "r_m");
    // Cells are read as text: fccp's own number parser reads an empty cell as 0 and loops for
    // ever on an exponent of -2^31; parse_finite is the one rule for numbers in text.
    std::string y, r;
    while (in.read_row(y, r)) {
      const int line = static_cast<int>(in.get_file_line());
      auto number = [&](const std::string& text, const char* column) {
        const std::optional<double> v = parsing::parse_finite(text);
        if (!v) {
          throw SectionError(name + ":" + std::to_string(line) + ": column '" + column +
                             "': expected a finite number, got \"" + text + "\"");
        }
        return *v;
      };
      points.emplace_back(number(y, "y_m"), number(r, "r_m"));
      lines.push_back(line);
    }
  } catch (const io::error::base& e) {
    throw SectionError(name + ": " + e.what() + " (expected the header y_m,r_m and two numbers a row)");
  }
  return make_wheelset_section(std::move(points), name, lines);
}

WheelsetSection cylinder_section(double radius_m, double length_m) {
  const double h = 0.5 * length_m;
  return make_wheelset_section({{-h, 0.0}, {h, 0.0}, {h, radius_m}, {-h, radius_m}, {-h, 0.0}},
                               "cylinder R=" + std::to_string(radius_m) + " L=" + std::to_string(length_m));
}

SectionIntegrals WheelsetSection::integrals(double density_kg_per_m3) const {
  // int_A f dA = -oint G dy with dG/dr = f (counter-clockwise); G is a polynomial of degree <= 4 along
  // an edge, which 3-point Gauss-Legendre integrates exactly.
  static constexpr std::array<double, 3> xi = {-0.7745966692414834, 0.0, 0.7745966692414834};
  static constexpr std::array<double, 3> wq = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double area = 0.0, i_r = 0.0, i_ry = 0.0, i_r3 = 0.0, i_ry2 = 0.0;
  const std::size_t n = vertices.size();
  for (std::size_t e = 0; e < n; ++e) {
    const Eigen::Vector2d& a = vertices[e];
    const Eigen::Vector2d& b = vertices[(e + 1) % n];
    for (int q = 0; q < 3; ++q) {
      const double t = 0.5 * (1.0 + xi[q]);
      const double y = a.x() + t * (b.x() - a.x()), r = a.y() + t * (b.y() - a.y());
      const double dy = 0.5 * wq[q] * (b.x() - a.x());
      area -= r * dy;
      i_r -= 0.5 * r * r * dy;
      i_ry -= 0.5 * r * r * y * dy;
      i_r3 -= 0.25 * r * r * r * r * dy;
      i_ry2 -= 0.5 * r * r * y * y * dy;
    }
  }
  const double k = 2.0 * std::numbers::pi * density_kg_per_m3;
  SectionIntegrals out;
  out.meridian_area_m2 = area;
  out.mass_kg = k * i_r;
  out.centre_y_m = i_ry / i_r;
  out.axial_inertia_kg_m2 = k * i_r3;
  out.diametral_inertia_kg_m2 = k * (i_ry2 + 0.5 * i_r3) - out.mass_kg * out.centre_y_m * out.centre_y_m;
  return out;
}

double WheelsetSection::max_radius_m() const {
  double m = 0.0;
  for (const auto& p : vertices) m = std::max(m, p.y());
  return m;
}
double WheelsetSection::min_y_m() const {
  double m = vertices.front().x();
  for (const auto& p : vertices) m = std::min(m, p.x());
  return m;
}
double WheelsetSection::max_y_m() const {
  double m = vertices.front().x();
  for (const auto& p : vertices) m = std::max(m, p.x());
  return m;
}

double WheelsetSection::outer_radius_at(double y_m) const {
  double best = 0.0;
  const std::size_t n = vertices.size();
  for (std::size_t e = 0; e < n; ++e) {
    const Eigen::Vector2d& a = vertices[e];
    const Eigen::Vector2d& b = vertices[(e + 1) % n];
    const double lo = std::min(a.x(), b.x()), hi = std::max(a.x(), b.x());
    if (y_m < lo || y_m > hi) continue;
    const double r = (hi - lo) < 1e-15 ? std::max(a.y(), b.y())
                                       : a.y() + (y_m - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
    best = std::max(best, r);
  }
  return best;
}

}  // namespace railvv::geometry
