#include "model/geometry/profile_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include <Eigen/Dense>

namespace railvv::geometry {

namespace {

std::string where(const std::string& source, int row) {
  return source + ":" + std::to_string(row) + ": ";
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\"");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Parses every whitespace- or comma-separated number of a data line; false if a token is not a
// number. NaN and infinities parse (and are rejected later with their row).
bool parse_numbers(const std::string& line, std::vector<double>& out) {
  out.clear();
  std::string t = line;
  std::replace(t.begin(), t.end(), ',', ' ');
  std::replace(t.begin(), t.end(), '\t', ' ');
  std::istringstream in(t);
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') return false;
    out.push_back(v);
  }
  return true;
}

struct Line {
  int row;
  std::string text;
};

std::vector<Line> read_lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ProfileError(file.string() + ": cannot open the profile file");
  std::vector<Line> lines;
  std::string s;
  int row = 0;
  while (std::getline(in, s)) {
    ++row;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    lines.push_back({row, s});
  }
  return lines;
}

void add_point(std::vector<RawPoint>& pts, const std::string& source, const Line& l,
               const std::vector<double>& v, double s, double z) {
  (void)v;
  if (!std::isfinite(s) || !std::isfinite(z)) {
    throw ProfileError(where(source, l.row) + "not a finite number (NaN or infinite): \"" +
                       l.text + "\"");
  }
  pts.push_back({s, z, l.row});
}

std::vector<RawPoint> read_csv(const std::vector<Line>& lines, const std::string& source) {
  std::vector<RawPoint> pts;
  bool header = false;
  double scale = 1.0;
  int iy = -1, iz = -1;
  std::vector<double> v;
  for (const auto& l : lines) {
    const std::string t = trim(l.text);
    if (t.empty() || t[0] == '#') continue;
    if (!header) {
      std::vector<std::string> cols;
      std::stringstream ss(t);
      std::string c;
      while (std::getline(ss, c, ',')) cols.push_back(trim(c));
      for (size_t i = 0; i < cols.size(); ++i) {
        if (cols[i] == "y_m" || cols[i] == "y_mm") iy = static_cast<int>(i);
        if (cols[i] == "z_m" || cols[i] == "z_mm") iz = static_cast<int>(i);
      }
      if (iy < 0 || iz < 0 || (cols[iy] == "y_m") != (cols[iz] == "z_m")) {
        throw ProfileError(where(source, l.row) +
                           "expected a header with columns y_m,z_m or y_mm,z_mm, got \"" + t + "\"");
      }
      scale = cols[iy] == "y_m" ? 1.0 : 1e-3;
      header = true;
      continue;
    }
    if (!parse_numbers(t, v) || static_cast<int>(v.size()) <= std::max(iy, iz)) {
      throw ProfileError(where(source, l.row) + "expected numbers in columns " +
                         std::to_string(iy + 1) + " and " + std::to_string(iz + 1) + ", got \"" +
                         l.text + "\"");
    }
    add_point(pts, source, l, v, v[iy] * scale, v[iz] * scale);
  }
  if (!header) throw ProfileError(source + ": no header row y_m,z_m or y_mm,z_mm");
  return pts;
}

std::vector<RawPoint> read_simpack(const std::vector<Line>& lines, const std::string& source,
                                   ProfileKind kind) {
  std::map<std::string, double> keys = {{"shift.y", 0.0}, {"shift.z", 0.0},      {"rotate", 0.0},
                                        {"mirror.y", 0.0}, {"mirror.z", 0.0},    {"units.len.f", 1.0},
                                        {"bound.y.min", 1.0}, {"bound.y.max", 0.0},
                                        {"bound.z.min", 1.0}, {"bound.z.max", 0.0}, {"type", -1.0}};
  std::vector<RawPoint> raw;
  bool in_points = false, saw_points = false, in_header = false;
  std::vector<double> v;
  for (const auto& l : lines) {
    std::string t = trim(l.text);
    if (t.empty() || t[0] == '!' || t[0] == '#') continue;
    if (t == "header.begin" || t == "header.end") {
      in_header = t == "header.begin";
      continue;
    }
    if (t == "point.begin") {
      in_points = saw_points = true;
      continue;
    }
    if (t == "point.end") {
      in_points = false;
      continue;
    }
    if (in_points) {
      if (!parse_numbers(t, v) || v.size() < 2 || v.size() > 3) {
        throw ProfileError(where(source, l.row) + "expected 'y z [weight]', got \"" + l.text + "\"");
      }
      add_point(raw, source, l, v, v[0], v[1]);
      continue;
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = trim(t.substr(0, eq));
    std::string value = t.substr(eq + 1);
    if (const auto bang = value.find('!'); bang != std::string::npos) value = value.substr(0, bang);
    // 'type' means the profile kind in the header block and the data-file type in the spline block.
    if (keys.count(key) && (key != "type" || in_header)) {
      if (!parse_numbers(trim(value), v) || v.size() != 1) {
        throw ProfileError(where(source, l.row) + "expected a number for " + key);
      }
      keys[key] = v[0];
    }
  }
  if (!saw_points) throw ProfileError(source + ": no point.begin ... point.end block");
  if (keys["type"] != -1.0 && keys["type"] != 0.0 && keys["type"] != 1.0) {
    throw ProfileError(source + ": header type = " + std::to_string(keys["type"]) +
                       ", expected 0 (rail profile) or 1 (wheel profile)");
  }
  const int type = static_cast<int>(keys["type"]);
  if ((kind == ProfileKind::wheel && type == 0) || (kind == ProfileKind::rail && type == 1)) {
    throw ProfileError(source + ": header type = " + std::to_string(type) + " (" +
                       (type == 0 ? "rail" : "wheel") + " profile) where a " +
                       (kind == ProfileKind::wheel ? "wheel" : "rail") + " profile is expected");
  }
  if (keys["rotate"] != 0.0) {
    throw ProfileError(source + ": 'rotate' is not supported (got " + std::to_string(keys["rotate"]) +
                       "); rotate the points before import");
  }
  const double unit = keys["units.len.f"];
  if (!(unit > 0.0)) throw ProfileError(source + ": units.len.f must be positive");
  const bool bound_y = keys["bound.y.min"] < keys["bound.y.max"];
  const bool bound_z = keys["bound.z.min"] < keys["bound.z.max"];
  std::vector<RawPoint> pts;
  for (auto p : raw) {
    double y = p.s + keys["shift.y"], z = p.z + keys["shift.z"];
    if (bound_y && (y < keys["bound.y.min"] || y > keys["bound.y.max"])) continue;
    if (bound_z && (z < keys["bound.z.min"] || z > keys["bound.z.max"])) continue;
    if (keys["mirror.y"] != 0.0) y = -y;
    if (keys["mirror.z"] != 0.0) z = -z;
    y /= unit;
    z /= unit;
    // Wheel: SIMPACK's processed z is the radius increase; rail: z positive down.
    pts.push_back({y, kind == ProfileKind::wheel ? z : -z, p.row});
  }
  return pts;
}

std::vector<RawPoint> read_miniprof(const std::vector<Line>& lines, const std::string& source,
                                    ProfileKind kind) {
  const std::string marker = kind == ProfileKind::wheel ? "(Sd/Sh/qR)" : "ColumnDef=";
  std::vector<RawPoint> pts;
  bool data = false;
  std::vector<double> v;
  for (const auto& l : lines) {
    if (!data) {
      if (l.text.find(marker) != std::string::npos) data = true;
      continue;
    }
    const std::string t = trim(l.text);
    if (t.empty() || t[0] == '#') continue;
    if (!parse_numbers(t, v) || v.size() < 2 || v.size() > 3) {
      throw ProfileError(where(source, l.row) + "expected 'x z [flag]', got \"" + l.text + "\"");
    }
    if (kind == ProfileKind::wheel) {
      add_point(pts, source, l, v, (v[0] - 70.0) * 1e-3, v[1] * 1e-3);
    } else {
      add_point(pts, source, l, v, -v[0] * 1e-3, -v[1] * 1e-3);
    }
  }
  if (!data) throw ProfileError(source + ": no line with \"" + marker + "\" before the points");
  return pts;
}

bool segments_cross(const RawPoint& a, const RawPoint& b, const RawPoint& c, const RawPoint& d) {
  auto orient = [](const RawPoint& p, const RawPoint& q, const RawPoint& r) {
    return (q.s - p.s) * (r.z - p.z) - (q.z - p.z) * (r.s - p.s);
  };
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
               o4 = orient(c, d, b);
  return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 &&
         o4 != 0;
}

}  // namespace

std::vector<RawPoint> read_profile_points(const std::filesystem::path& file, ProfileKind kind) {
  const auto lines = read_lines(file);
  const std::string source = file.string();
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".csv") return read_csv(lines, source);
  if (ext == ".prw" || ext == ".prr") {
    if ((ext == ".prw") != (kind == ProfileKind::wheel)) {
      throw ProfileError(source + ": a " + ext + " file is a " +
                         (ext == ".prw" ? "wheel" : "rail") + " profile, expected a " +
                         (kind == ProfileKind::wheel ? "wheel" : "rail") + " profile");
    }
    return read_simpack(lines, source, kind);
  }
  if (ext == ".whl" || ext == ".ban") {
    if ((ext == ".whl") != (kind == ProfileKind::wheel)) {
      throw ProfileError(source + ": a " + ext + " file is a " +
                         (ext == ".whl" ? "wheel" : "rail") + " profile, expected a " +
                         (kind == ProfileKind::wheel ? "wheel" : "rail") + " profile");
    }
    return read_miniprof(lines, source, kind);
  }
  throw ProfileError(source + ": unknown profile format '" + ext +
                     "' (expected .csv, .prw, .prr, .whl or .ban)");
}

Profile make_profile(const std::vector<RawPoint>& input, ProfileKind kind,
                     const std::string& source, const ProfileFitOptions& options) {
  if (input.size() < 5) throw ProfileError(source + ": fewer than 5 profile points");
  for (const auto& p : input) {
    if (!std::isfinite(p.s) || !std::isfinite(p.z)) {
      throw ProfileError(where(source, p.row) + "not a finite number (NaN or infinite)");
    }
  }
  // Duplicates anywhere in the list.
  {
    std::vector<size_t> order(input.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return input[a].s < input[b].s || (input[a].s == input[b].s && input[a].z < input[b].z);
    });
    for (size_t k = 1; k < order.size(); ++k) {
      const auto& p = input[order[k - 1]];
      const auto& q = input[order[k]];
      if (std::hypot(p.s - q.s, p.z - q.z) < 1e-10) {
        throw ProfileError(where(source, std::max(p.row, q.row)) + "duplicate point (" +
                           std::to_string(q.s * 1e3) + ", " + std::to_string(q.z * 1e3) +
                           ") mm, same as row " + std::to_string(std::min(p.row, q.row)));
      }
    }
  }
  // Self-intersection of the outline (non-adjacent segments crossing).
  for (size_t i = 0; i + 1 < input.size(); ++i) {
    const auto& a = input[i];
    const auto& b = input[i + 1];
    const double smin = std::min(a.s, b.s), smax = std::max(a.s, b.s);
    const double zmin = std::min(a.z, b.z), zmax = std::max(a.z, b.z);
    for (size_t j = i + 2; j + 1 < input.size(); ++j) {
      const auto& c = input[j];
      const auto& d = input[j + 1];
      if (std::max(c.s, d.s) < smin || std::min(c.s, d.s) > smax || std::max(c.z, d.z) < zmin ||
          std::min(c.z, d.z) > zmax) {
        continue;
      }
      if (segments_cross(a, b, c, d)) {
        throw ProfileError(where(source, c.row) + "the profile intersects itself: segment rows " +
                           std::to_string(c.row) + "-" + std::to_string(d.row) + " crosses rows " +
                           std::to_string(a.row) + "-" + std::to_string(b.row));
      }
    }
  }
  // Orient by increasing s.
  std::vector<RawPoint> pts = input;
  if (pts.front().s > pts.back().s) std::reverse(pts.begin(), pts.end());
  const int n = static_cast<int>(pts.size());

  // The anchor: the taping line (wheel) or the highest point (rail); the single-valued run
  // around it.
  int anchor = 0;
  for (int i = 0; i < n; ++i) {
    if (kind == ProfileKind::wheel ? std::abs(pts[i].s) < std::abs(pts[anchor].s)
                                   : pts[i].z > pts[anchor].z) {
      anchor = i;
    }
  }
  int i0 = anchor, i1 = anchor;
  while (i0 > 0 && pts[i0 - 1].s < pts[i0].s) --i0;
  while (i1 < n - 1 && pts[i1 + 1].s > pts[i1].s) ++i1;
  auto fold_error = [&](int first_bad, const std::string& what) {
    throw ProfileError(where(source, pts[first_bad].row) +
                       "the profile is not single-valued in the lateral coordinate here (it turns "
                       "back), but must be " + what);
  };

  int lo = i0, hi = i1;
  if (kind == ProfileKind::wheel) {
    int crest = -1;
    for (int i = 0; i < n; ++i) {
      if (pts[i].s < -0.02 && (crest < 0 || pts[i].z > pts[crest].z)) crest = i;
    }
    const double z_taping = pts[anchor].z;
    if (crest < 0 || pts[crest].z - z_taping < 0.015) {
      throw ProfileError(where(source, pts[crest < 0 ? 0 : crest].row) +
                         "the wheel profile lacks a flange: its highest point on the flange side "
                         "(s < -20 mm) is " +
                         (crest < 0 ? std::string("absent")
                                    : std::to_string((pts[crest].z - z_taping) * 1e3) + " mm") +
                         " above the taping line, expected >= 15 mm");
    }
    // The flange tip itself never meets a rail head; measured tips often fold back a little.
    // From 2 mm below the crest to the field side the wheel must be single-valued.
    if (crest < i0 && pts[i0].z < pts[crest].z - 0.002) {
      fold_error(i0 - 1, "from 2 mm below the flange crest to the field side");
    }
    lo = std::max(crest, i0);
  } else {
    const double z_gauge = pts[anchor].z - 0.014;
    bool reaches = false;
    for (int i = i0; i <= anchor; ++i) reaches = reaches || pts[i].z <= z_gauge;
    if (!reaches) {
      bool anywhere = false;
      for (int i = 0; i < anchor; ++i) anywhere = anywhere || pts[i].z <= z_gauge;
      if (anywhere && i0 > 0) fold_error(i0 - 1, "from 14 mm below the top (gauge point) to the field side");
      throw ProfileError(where(source, pts[i0].row) +
                         "the rail profile lacks a gauge corner: it does not reach 14 mm below its "
                         "top on the gauge side");
    }
  }
  // Ends steeper than 10:1 cannot carry a contact and spoil the fit: trim them.
  auto steep = [&](int a, int b) {
    return std::abs(pts[b].z - pts[a].z) > 10.0 * std::abs(pts[b].s - pts[a].s);
  };
  while (hi - lo > 4 && steep(hi - 1, hi)) --hi;
  if (kind == ProfileKind::rail) {
    while (hi - lo > 4 && steep(lo, lo + 1)) ++lo;
  }
  const double s_a = pts[lo].s, s_b = pts[hi].s;
  // A wheel's tread and flange, or a rail's head, is about 0.15 m wide: a much wider contact range
  // is a file in mm read as metres or a stray point, whose grid would not fit in memory.
  constexpr double kMaxContactRange_m = 0.5;
  if (s_b - s_a > kMaxContactRange_m) {
    throw ProfileError(where(source, pts[hi].row) + "the contact range (rows " + std::to_string(pts[lo].row) + " to " +
                       std::to_string(pts[hi].row) + ") spans " + std::to_string(s_b - s_a) +
                       " m, expected at most " + std::to_string(kMaxContactRange_m) +
                       " m for a wheel or rail profile (lengths in mm need the header y_mm,z_mm)");
  }
  // The fit may use points beyond the wheel's crest (still single-valued) so that the crest
  // itself has a two-sided window.
  const int fit_lo = kind == ProfileKind::wheel ? i0 : lo;
  // Local quadratic regression (tricube weights) at every grid node; the window widens (up to 4x)
  // where the points are sparse, e.g. at the ends, so that at least 5 points carry the fit.
  auto fit = [&](double s) {
    double bw = options.bandwidth_m;
    auto count = [&](double w) {
      int c = 0;
      for (int i = fit_lo; i <= hi; ++i) c += std::abs(pts[i].s - s) < w;
      return c;
    };
    while (count(bw) < 5 && bw < 4.0 * options.bandwidth_m) bw *= 1.25;
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    int used = 0;
    for (int i = fit_lo; i <= hi; ++i) {
      const double u = pts[i].s - s;
      if (std::abs(u) >= bw) continue;
      const double q = 1.0 - std::pow(std::abs(u) / bw, 3);
      const double w = q * q * q;
      const double un = u / bw;
      const Eigen::Vector3d phi(1.0, un, un * un);
      M += w * phi * phi.transpose();
      r += w * phi * pts[i].z;
      ++used;
    }
    if (used < 4) {
      throw ProfileError(source + ": too few points (" + std::to_string(used) + ") within " +
                         std::to_string(bw * 1e3) + " mm of s = " + std::to_string(s * 1e3) +
                         " mm to fit the profile; expected at least 4 (a gap in the data?)");
    }
    const Eigen::Vector3d c = M.ldlt().solve(r);
    return ProfileSample{c(0), c(1) / bw, 2.0 * c(2) / (bw * bw)};
  };
  std::string name = std::filesystem::path(source).filename().string();
  return Profile::sample(name, kind, s_a, s_b, options.grid_step_m, fit);
}

Profile read_profile(const std::filesystem::path& file, ProfileKind kind,
                     const ProfileFitOptions& options) {
  return make_profile(read_profile_points(file, kind), kind, file.string(), options);
}

}  // namespace railvv::geometry
