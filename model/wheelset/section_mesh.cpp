#include "model/wheelset/section_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace railvv::wheelset {
namespace {

using V2 = Eigen::Vector2d;

double orient(const V2& a, const V2& b, const V2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool inside_polygon(const std::vector<V2>& poly, const V2& p) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const V2& a = poly[i];
    const V2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

// The graded element size: local wall thickness / elements across, growing away from the boundary.
class SizeField {
 public:
  SizeField(const std::vector<V2>& poly, const MeshOptions& o) : o_(o) {
    const double ds = o.element_size_m / 8.0;
    std::vector<double> arc;
    double s = 0.0;
    for (std::size_t e = 0; e < poly.size(); ++e) {
      const V2& a = poly[e];
      const V2& b = poly[(e + 1) % poly.size()];
      const double len = (b - a).norm();
      const int m = std::max(1, static_cast<int>(std::ceil(len / ds)));
      for (int k = 0; k < m; ++k) {
        samples_.push_back(a + (b - a) * (static_cast<double>(k) / m));
        arc.push_back(s + len * k / m);
      }
      s += len;
    }
    const double perimeter = s;
    h_.assign(samples_.size(), o.element_size_m);
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      double t = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < samples_.size(); ++j) {
        const double d = (samples_[i] - samples_[j]).norm();
        double along = std::abs(arc[i] - arc[j]);
        along = std::min(along, perimeter - along);
        if (along > 2.0 * d && d < t) t = d;  // across a wall, not along the outline
      }
      h_[i] = std::min(o.element_size_m, t / o.elements_across_thickness);
    }
    // Re-entrant corners (stress singularities, slow convergence): a finer point source there.
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
      const V2 e_in = poly[i] - poly[(i + n - 1) % n], e_out = poly[(i + 1) % n] - poly[i];
      const double turn = std::atan2(e_in.x() * e_out.y() - e_in.y() * e_out.x(), e_in.dot(e_out));
      if (turn > -kCornerTurn) continue;
      double h = o.element_size_m;
      for (std::size_t j = 0; j < samples_.size(); ++j)
        h = std::min(h, h_[j] + o.grading * (poly[i] - samples_[j]).norm());
      samples_.push_back(poly[i]);
      h_.push_back(o.corner_refinement * h);
    }
  }
  static constexpr double kCornerTurn = 0.5;  // rad: right turns sharper than ~30 degrees
  double operator()(const V2& p) const {
    double h = o_.element_size_m;
    for (std::size_t i = 0; i < samples_.size(); ++i)
      h = std::min(h, h_[i] + o_.grading * (p - samples_[i]).norm());
    return h;
  }

 private:
  MeshOptions o_;
  std::vector<V2> samples_;
  std::vector<double> h_;
};

// An incremental Delaunay triangulation (Bowyer-Watson with a cavity grown by adjacency).
class Triangulation {
 public:
  struct Tri {
    std::array<int, 3> v{};
    std::array<int, 3> nb{};  // neighbour across the edge opposite v[i]; -1 on the hull
    V2 cc;
    double r2 = 0.0;
    bool alive = false;
  };

  Triangulation(const V2& lo, const V2& hi) {
    const V2 c = 0.5 * (lo + hi);
    const double d = 50.0 * std::max((hi - lo).maxCoeff(), 1e-3);
    pts.push_back(c + V2(-d, -d));
    pts.push_back(c + V2(d, -d));
    pts.push_back(c + V2(0.0, d));
    scale2_ = d * d;
    add_triangle({0, 1, 2}, {-1, -1, -1});
  }

  static constexpr int kSuper = 3;  // the first three points are the super triangle

  std::vector<V2> pts;
  std::vector<Tri> tris;

  // Inserts p (or returns the index of a coincident point).
  int insert(const V2& p) {
    const int t0 = locate(p);
    for (int v : tris[t0].v)
      if ((pts[v] - p).squaredNorm() <= 1e-24 * scale2_) return v;
    ++stamp_;
    if (mark_.size() < tris.size()) mark_.resize(tris.size(), 0);
    std::vector<int> cavity{t0};
    mark_[t0] = stamp_;
    for (std::size_t k = 0; k < cavity.size(); ++k) {
      for (int n : tris[cavity[k]].nb) {
        if (n < 0 || mark_[n] == stamp_) continue;
        if ((p - tris[n].cc).squaredNorm() < tris[n].r2) {
          mark_[n] = stamp_;
          cavity.push_back(n);
        }
      }
    }
    struct Edge { int a, b, out; };
    std::vector<Edge> boundary;
    for (bool star = false; !star;) {  // grow the cavity until p sees every boundary edge
      star = true;
      boundary.clear();
      for (int t : cavity)
        for (int i = 0; i < 3 && star; ++i) {
          const int n = tris[t].nb[i];
          if (n >= 0 && mark_[n] == stamp_) continue;
          const int a = tris[t].v[(i + 1) % 3], b = tris[t].v[(i + 2) % 3];
          if (orient(pts[a], pts[b], p) <= 1e-13 * (pts[b] - pts[a]).squaredNorm()) {
            if (n < 0) throw std::logic_error("mesh: point outside the super triangle");
            mark_[n] = stamp_;
            cavity.push_back(n);
            star = false;
          } else {
            boundary.push_back({a, b, n});
          }
        }
    }
    const int ip = static_cast<int>(pts.size());
    pts.push_back(p);
    for (int t : cavity) {
      tris[t].alive = false;
      free_.push_back(t);
    }
    std::vector<int> created;
    for (const Edge& e : boundary) {
      const int t = add_triangle({e.a, e.b, ip}, {-1, -1, e.out});
      created.push_back(t);
      if (e.out >= 0) {
        auto& o = tris[e.out];
        for (int i = 0; i < 3; ++i)
          if (o.v[(i + 1) % 3] == e.b && o.v[(i + 2) % 3] == e.a) o.nb[i] = t;
      }
    }
    // Link the new triangles around ip: (a, b, ip) has (b, ip) opposite a and (ip, a) opposite b.
    for (int t : created)
      for (int u : created) {
        if (t == u) continue;
        if (tris[u].v[0] == tris[t].v[1]) tris[t].nb[0] = u;  // u starts where t ends
        if (tris[u].v[1] == tris[t].v[0]) tris[t].nb[1] = u;
      }
    last_ = created.front();
    if (mark_.size() < tris.size()) mark_.resize(tris.size(), 0);
    return ip;
  }

 private:
  int add_triangle(std::array<int, 3> v, std::array<int, 3> nb) {
    Tri t;
    t.v = v;
    t.nb = nb;
    t.alive = true;
    const V2 a = pts[v[0]], b = pts[v[1]] - a, c = pts[v[2]] - a;
    const double d = 2.0 * (b.x() * c.y() - b.y() * c.x());
    const double b2 = b.squaredNorm(), c2 = c.squaredNorm();
    const V2 u((c.y() * b2 - b.y() * c2) / d, (b.x() * c2 - c.x() * b2) / d);
    t.cc = a + u;
    t.r2 = u.squaredNorm() * (1.0 - 1e-12);
    if (!free_.empty()) {
      const int i = free_.back();
      free_.pop_back();
      tris[i] = t;
      return i;
    }
    tris.push_back(t);
    return static_cast<int>(tris.size()) - 1;
  }

  int locate(const V2& p) const {
    int t = last_;
    if (t < 0 || t >= static_cast<int>(tris.size()) || !tris[t].alive)
      for (t = 0; !tris[t].alive; ++t) {}
    for (std::size_t step = 0; step < 4 * tris.size() + 16; ++step) {
      bool moved = false;
      for (int i = 0; i < 3; ++i) {
        const int a = tris[t].v[(i + 1) % 3], b = tris[t].v[(i + 2) % 3];
        if (orient(pts[a], pts[b], p) < 0.0 && tris[t].nb[i] >= 0) {
          t = tris[t].nb[i];
          moved = true;
          break;
        }
      }
      if (!moved) return t;
    }
    for (std::size_t k = 0; k < tris.size(); ++k) {  // the walk cycled (degenerate): scan
      if (!tris[k].alive) continue;
      const auto& v = tris[k].v;
      if (orient(pts[v[0]], pts[v[1]], p) >= 0 && orient(pts[v[1]], pts[v[2]], p) >= 0 &&
          orient(pts[v[2]], pts[v[0]], p) >= 0)
        return static_cast<int>(k);
    }
    throw std::logic_error("mesh: point location failed");
  }

  std::vector<int> free_;
  std::vector<int> mark_;
  int stamp_ = 0;
  int last_ = 0;
  double scale2_ = 1.0;
};

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace

MeshOptions MeshOptions::refined(int k) const {
  MeshOptions o = *this;
  const double f = std::pow(2.0, k);
  o.element_size_m /= f;
  o.elements_across_thickness *= f;
  return o;
}

std::string MeshOptions::summary() const {
  std::ostringstream s;
  s << "element size " << element_size_m << " m, " << elements_across_thickness
    << " elements across walls, grading " << grading;
  return s.str();
}

std::string SectionMesh::summary() const {
  std::ostringstream s;
  s << triangles.size() << " 6-node triangles, " << nodes.size() << " nodes";
  return s.str();
}

SectionMesh mesh_section(const geometry::WheelsetSection& section, const MeshOptions& options) {
  if (!(options.element_size_m > 0.0) || !(options.elements_across_thickness > 0.0) ||
      !(options.grading > 0.0))
    throw std::invalid_argument("mesh options must be positive: " + options.summary());
  const std::vector<V2>& poly = section.vertices;
  // Options far finer than any modal model needs are refused, naming the keys that set them,
  // before the size field (quadratic in its boundary samples, one per element_size_m / 8) or the
  // insertion of the boundary points would run for hours.
  const std::size_t max_points = 2000000, max_size_samples = 100000;
  const auto too_fine = [&] {
    return std::invalid_argument("the mesh of " + section.source + " (" + options.summary() +
                                 ") is finer than the mesher builds (at most " + std::to_string(max_points) +
                                 " points): raise wheelset.element_size_m or wheelset.corner_refinement, or lower "
                                 "wheelset.elements_across_thickness");
  };
  double perimeter = 0.0;
  for (std::size_t e = 0; e < poly.size(); ++e) perimeter += (poly[(e + 1) % poly.size()] - poly[e]).norm();
  if (perimeter / (options.element_size_m / 8.0) > max_size_samples) throw too_fine();
  const SizeField size(poly, options);
  V2 lo = poly.front(), hi = poly.front();
  for (const V2& p : poly) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Triangulation dt(lo, hi);
  std::vector<double> h;  // target size at each point
  const auto insert = [&](const V2& p) {
    const int i = dt.insert(p);
    if (i >= static_cast<int>(h.size())) h.resize(i + 1, 0.0);
    if (h[i] == 0.0) h[i] = size(p);
    return i;
  };
  h.assign(Triangulation::kSuper, options.element_size_m);

  // Boundary: each polygon edge divided evenly to the local size.
  std::vector<double> divisions(poly.size());
  double boundary_points = 0.0;
  for (std::size_t e = 0; e < poly.size(); ++e) {
    const V2& a = poly[e];
    const V2& b = poly[(e + 1) % poly.size()];
    double he = options.element_size_m;
    for (int k = 0; k <= 4; ++k) he = std::min(he, size(a + (b - a) * (k / 4.0)));
    divisions[e] = std::max(1.0, std::ceil((b - a).norm() / he - 1e-9));
    boundary_points += divisions[e];
  }
  if (boundary_points > max_points) throw too_fine();
  std::vector<std::array<int, 2>> segments;
  std::vector<int> corner(poly.size());
  for (std::size_t e = 0; e < poly.size(); ++e) corner[e] = insert(poly[e]);
  for (std::size_t e = 0; e < poly.size(); ++e) {
    const V2& a = poly[e];
    const V2& b = poly[(e + 1) % poly.size()];
    const int m = static_cast<int>(divisions[e]);
    int prev = corner[e];
    for (int k = 1; k <= m; ++k) {
      const int next = k == m ? corner[(e + 1) % poly.size()] : insert(a + (b - a) * (double(k) / m));
      segments.push_back({prev, next});
      prev = next;
    }
  }

  const auto split = [&](std::size_t s) {
    const auto [a, b] = segments[s];
    const int m = insert(0.5 * (dt.pts[a] + dt.pts[b]));
    segments[s] = {a, m};
    segments.push_back({m, b});
  };
  // Conforming: every segment an edge of the Delaunay triangulation (split the missing ones).
  const auto recover = [&] {
    for (int pass = 0; pass < 60; ++pass) {
      std::unordered_set<std::uint64_t> edges;
      for (const auto& t : dt.tris)
        if (t.alive)
          for (int i = 0; i < 3; ++i) edges.insert(edge_key(t.v[i], t.v[(i + 1) % 3]));
      std::vector<std::size_t> missing;
      for (std::size_t s = 0; s < segments.size(); ++s)
        if (!edges.count(edge_key(segments[s][0], segments[s][1]))) missing.push_back(s);
      if (missing.empty()) return;
      for (std::size_t s : missing) split(s);
    }
    throw std::runtime_error("mesh: could not recover the outline of " + section.source);
  };
  recover();

  const auto is_inside = [&](const Triangulation::Tri& t) {
    for (int v : t.v)
      if (v < Triangulation::kSuper) return false;
    return inside_polygon(poly, (dt.pts[t.v[0]] + dt.pts[t.v[1]] + dt.pts[t.v[2]]) / 3.0);
  };
  // Delaunay refinement (Ruppert): circumcentres of large or badly shaped triangles, or the midpoint
  // of a boundary segment that the circumcentre would encroach.
  for (int pass = 0; pass < 80; ++pass) {
    struct Bad { int index; std::array<int, 3> v; V2 cc; double r2; };
    std::vector<Bad> bad;
    for (std::size_t ti = 0; ti < dt.tris.size(); ++ti) {
      const auto& t = dt.tris[ti];
      if (!t.alive || !is_inside(t)) continue;
      const double target = std::min({h[t.v[0]], h[t.v[1]], h[t.v[2]]});
      double lmin = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i) lmin = std::min(lmin, (dt.pts[t.v[i]] - dt.pts[t.v[(i + 1) % 3]]).norm());
      const double r = std::sqrt(t.r2);
      const bool too_big = r > 0.65 * target;  // an equilateral triangle of edge h has r = 0.577 h
      const bool ugly = r > 1.414 * lmin && lmin > 0.2 * target;
      if (too_big || ugly) bad.push_back({static_cast<int>(ti), t.v, t.cc, t.r2});
    }
    if (bad.empty()) break;
    std::sort(bad.begin(), bad.end(), [](const Bad& a, const Bad& b) { return a.r2 > b.r2; });
    for (const Bad& b : bad) {
      const auto& now = dt.tris[b.index];
      if (!now.alive || now.v != b.v) continue;  // destroyed by an earlier insertion of this pass
      std::vector<std::size_t> enc;
      for (std::size_t s = 0; s < segments.size(); ++s) {
        const V2& p = dt.pts[segments[s][0]];
        const V2& q = dt.pts[segments[s][1]];
        if ((b.cc - 0.5 * (p + q)).squaredNorm() < 0.25 * (q - p).squaredNorm()) enc.push_back(s);
      }
      if (!enc.empty()) {
        for (std::size_t s : enc) split(s);
      } else if (inside_polygon(poly, b.cc)) {
        insert(b.cc);
      }
    }
    recover();
    if (dt.pts.size() > max_points) throw too_fine();
  }

  // Collect the triangles inside the outline, renumber, add the mid-edge nodes.
  SectionMesh mesh;
  std::vector<int> id(dt.pts.size(), -1);
  std::vector<std::array<int, 3>> corners;
  for (const auto& t : dt.tris) {
    if (!t.alive || !is_inside(t)) continue;
    std::array<int, 3> c{};
    for (int i = 0; i < 3; ++i) {
      if (id[t.v[i]] < 0) {
        id[t.v[i]] = static_cast<int>(mesh.nodes.size());
        mesh.nodes.push_back(dt.pts[t.v[i]]);
      }
      c[i] = id[t.v[i]];
    }
    corners.push_back(c);
  }
  mesh.corner_nodes = static_cast<int>(mesh.nodes.size());
  std::unordered_map<std::uint64_t, int> mid;
  for (const auto& c : corners) {
    std::array<int, 6> e{c[0], c[1], c[2], 0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      const int a = c[i], b = c[(i + 1) % 3];
      auto [it, fresh] = mid.try_emplace(edge_key(a, b), static_cast<int>(mesh.nodes.size()));
      if (fresh) mesh.nodes.push_back(0.5 * (mesh.nodes[a] + mesh.nodes[b]));
      e[3 + i] = it->second;
    }
    mesh.triangles.push_back(e);
  }
  for (auto& p : mesh.nodes)
    if (std::abs(p.y()) < 1e-14) p.y() = 0.0;
  return mesh;
}

}  // namespace railvv::wheelset
