#include "model/wheelset/wheelset_model.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "model/io/atomic_file.hpp"

namespace railvv::wheelset {
namespace {

// A cache file: kMagic (the last two characters the format version), the key, the payload's length
// and its FNV-1a hash, then the payload. A file that fails any of these is rebuilt, not trusted.
constexpr char kMagic[8] = {'R', 'V', 'V', 'W', 'S', 'C', '0', '1'};
constexpr std::size_t kHeaderBytes = sizeof kMagic + 3 * sizeof(std::uint64_t);
constexpr std::uint64_t kAlgorithmVersion = 2;  // bump when the mesher or the modal analysis changes

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

class Writer {
 public:
  template <typename T>
  void pod(const T& v) { buf_.append(reinterpret_cast<const char*>(&v), sizeof(T)); }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    buf_ += s;
  }
  void mat(const Eigen::MatrixXd& m) {
    pod<std::int64_t>(m.rows());
    pod<std::int64_t>(m.cols());
    buf_.append(reinterpret_cast<const char*>(m.data()), sizeof(double) * m.size());
  }
  const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
};

class Reader {
 public:
  Reader(const char* p, std::size_t n) : p_(p), end_(p + n) {}
  template <typename T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, p_, sizeof(T));
    p_ += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string s(p_, n);
    p_ += n;
    return s;
  }
  Eigen::MatrixXd mat() {
    const auto r = pod<std::int64_t>(), c = pod<std::int64_t>();
    if (r < 0 || c < 0) throw std::runtime_error("negative matrix size");
    need(sizeof(double) * r * c);
    Eigen::MatrixXd m(r, c);
    std::memcpy(m.data(), p_, sizeof(double) * r * c);
    p_ += sizeof(double) * r * c;
    return m;
  }
  bool done() const { return p_ == end_; }

 private:
  void need(std::size_t n) const {
    if (static_cast<std::size_t>(end_ - p_) < n) throw std::runtime_error("truncated");
  }
  const char* p_;
  const char* end_;
};

std::string serialise(const ModalBasis& b, const EulerianTensors& t) {
  Writer w;
  w.pod<std::uint64_t>(b.mesh.nodes.size());
  for (const auto& p : b.mesh.nodes) {
    w.pod(p.x());
    w.pod(p.y());
  }
  w.pod<std::uint64_t>(b.mesh.triangles.size());
  for (const auto& tri : b.mesh.triangles)
    for (int v : tri) w.pod<std::int32_t>(v);
  w.pod<std::int32_t>(b.mesh.corner_nodes);
  w.pod(b.material.youngs_modulus_Pa);
  w.pod(b.material.poisson_ratio);
  w.pod(b.material.density_kg_per_m3);
  w.pod<std::int32_t>(b.highest_harmonic);
  w.pod<std::uint64_t>(b.shapes.size());
  for (const auto& s : b.shapes) {
    w.pod<std::int32_t>(s.n);
    w.pod<std::uint8_t>(s.rigid);
    w.pod(s.frequency_Hz);
    w.pod(s.solver_frequency_Hz);
    w.str(s.type);
    w.mat(s.amplitude);
  }
  w.pod<std::uint64_t>(b.modes.size());
  for (const auto& m : b.modes) {
    w.pod<std::int32_t>(m.shape);
    w.pod<std::int32_t>(m.n);
    w.pod<std::int32_t>(m.s);
    w.pod(m.frequency_Hz);
    w.str(m.type);
    w.pod<std::uint8_t>(m.rigid);
  }
  for (const auto& m : t.mass) w.mat(m);
  for (const auto& m : t.convective) w.mat(m);
  w.mat(t.convective2);
  w.mat(t.radial);
  for (const auto& v : t.position) w.mat(v);
  w.mat(t.translation);
  w.mat(t.omega2);
  return w.bytes();
}

void deserialise(Reader& r, ModalBasis& b, EulerianTensors& t) {
  b.mesh.nodes.resize(r.pod<std::uint64_t>());
  for (auto& p : b.mesh.nodes) {
    p.x() = r.pod<double>();
    p.y() = r.pod<double>();
  }
  b.mesh.triangles.resize(r.pod<std::uint64_t>());
  for (auto& tri : b.mesh.triangles)
    for (int& v : tri) {
      v = r.pod<std::int32_t>();
      if (v < 0 || v >= static_cast<int>(b.mesh.nodes.size())) throw std::runtime_error("bad node index");
    }
  b.mesh.corner_nodes = r.pod<std::int32_t>();
  b.material.youngs_modulus_Pa = r.pod<double>();
  b.material.poisson_ratio = r.pod<double>();
  b.material.density_kg_per_m3 = r.pod<double>();
  b.highest_harmonic = r.pod<std::int32_t>();
  b.shapes.resize(r.pod<std::uint64_t>());
  for (auto& s : b.shapes) {
    s.n = r.pod<std::int32_t>();
    s.rigid = r.pod<std::uint8_t>();
    s.frequency_Hz = r.pod<double>();
    s.solver_frequency_Hz = r.pod<double>();
    s.type = r.str();
    s.amplitude = r.mat();
  }
  b.modes.resize(r.pod<std::uint64_t>());
  for (auto& m : b.modes) {
    m.shape = r.pod<std::int32_t>();
    m.n = r.pod<std::int32_t>();
    m.s = r.pod<std::int32_t>();
    m.frequency_Hz = r.pod<double>();
    m.type = r.str();
    m.rigid = r.pod<std::uint8_t>();
    if (m.shape < 0 || m.shape >= static_cast<int>(b.shapes.size())) throw std::runtime_error("bad shape index");
  }
  for (auto& m : t.mass) m = r.mat();
  for (auto& m : t.convective) m = r.mat();
  t.convective2 = r.mat();
  t.radial = r.mat();
  for (auto& v : t.position) v = r.mat();
  t.translation = r.mat();
  t.omega2 = r.mat();
  if (!r.done()) throw std::runtime_error("trailing bytes");
}

std::string hex(std::uint64_t v) {
  std::ostringstream s;
  s << std::hex << v;
  return s.str();
}

}  // namespace

std::string WheelsetOptions::summary() const {
  std::ostringstream s;
  s << (rigid ? "rigid" : "flexible") << " wheelset, section " << section.string() << ", modes below "
    << max_frequency_Hz << " Hz, E " << material.youngs_modulus_Pa << " Pa, nu " << material.poisson_ratio
    << ", rho " << material.density_kg_per_m3 << " kg/m3, mesh: " << mesh.summary();
  if (contact_shape == ContactShape::patch) s << ", shapes at a contact averaged over its Hertz ellipse";
  return s.str();
}

std::uint64_t cache_key(const geometry::WheelsetSection& section, const WheelsetOptions& o) {
  // Every field by name: a structured binding must name them all, so that a new field does not
  // compile until it is hashed below or listed in kOptionsOutsideCacheKey (the header).
  const auto& [rigid, section_file, max_frequency_Hz, modal_damping, nominal_radius_m, axle_load_N, axle_box_y_m,
               rolling_circle_y_m, contact_shape, material, mesh] = o;
  const auto& [youngs_modulus_Pa, poisson_ratio, density_kg_per_m3] = material;
  const auto& [element_size_m, elements_across_thickness, grading, corner_refinement] = mesh;
  std::uint64_t h = fnv1a(&kAlgorithmVersion, sizeof kAlgorithmVersion);
  for (const auto& v : section.vertices) h = fnv1a(v.data(), 2 * sizeof(double), h);
  // A rigid model has no cut-off: its six modes are the same for any.
  const double numbers[] = {rigid ? 1.0 : 0.0, rigid ? 0.0 : max_frequency_Hz, youngs_modulus_Pa, poisson_ratio,
                            density_kg_per_m3, element_size_m, elements_across_thickness, grading, corner_refinement};
  return fnv1a(numbers, sizeof numbers, h);
}

WheelsetModel WheelsetModel::build(const WheelsetOptions& options, const std::filesystem::path& cache_dir,
                                   const Warn& warn) {
  return build(geometry::read_wheelset_section(options.section), options, cache_dir, warn);
}

WheelsetModel WheelsetModel::build(const geometry::WheelsetSection& section, const WheelsetOptions& options,
                                   const std::filesystem::path& cache_dir, const Warn& warn) {
  const Warn say = warn ? warn : [](const std::string& m) { std::clog << "warning: " << m << "\n"; };
  WheelsetModel model;
  model.options_ = std::make_shared<WheelsetOptions>(options);
  model.section_ = std::make_shared<geometry::WheelsetSection>(section);
  auto basis = std::make_shared<ModalBasis>();
  auto tensors = std::make_shared<EulerianTensors>();
  const std::uint64_t key = cache_key(section, options);
  if (!cache_dir.empty()) {
    model.cache_file_ = cache_dir / ("wheelset-" + hex(key) + ".bin");
    std::ifstream in(model.cache_file_, std::ios::binary);
    if (in) {
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      try {
        if (bytes.size() < kHeaderBytes) {
          throw std::runtime_error(std::to_string(bytes.size()) + " bytes, shorter than the header");
        }
        Reader r(bytes.data(), bytes.size());
        char magic[sizeof kMagic];
        for (char& c : magic) c = r.pod<char>();
        if (std::memcmp(magic, kMagic, 6) != 0) throw std::runtime_error("not a wheelset cache file");
        if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
          throw std::runtime_error("format version " + std::string(magic + 6, 2) + ", this build reads " +
                                   std::string(kMagic + 6, 2));
        }
        if (r.pod<std::uint64_t>() != key) throw std::runtime_error("written for other inputs (key mismatch)");
        const auto size = r.pod<std::uint64_t>();
        const auto sum = r.pod<std::uint64_t>();
        if (bytes.size() != kHeaderBytes + size) {
          throw std::runtime_error(std::to_string(bytes.size() - kHeaderBytes) + " payload bytes, the header says " +
                                   std::to_string(size));
        }
        if (fnv1a(bytes.data() + kHeaderBytes, size) != sum) throw std::runtime_error("payload hash mismatch");
        Reader payload(bytes.data() + kHeaderBytes, size);
        deserialise(payload, *basis, *tensors);
        model.from_cache_ = true;
      } catch (const std::exception& e) {
        say("wheelset cache " + model.cache_file_.string() + " is unreadable (" + e.what() + "): recomputing");
        *basis = ModalBasis{};
        *tensors = EulerianTensors{};
      }
    }
  }
  if (!model.from_cache_) {
    *basis = free_free_modes(section, mesh_section(section, options.mesh), options.material,
                             {options.max_frequency_Hz, options.rigid});
    *tensors = eulerian_tensors(*basis);
    if (!cache_dir.empty()) {
      const std::string payload = serialise(*basis, *tensors);
      Writer head;
      for (char c : kMagic) head.pod(c);
      head.pod<std::uint64_t>(key);
      head.pod<std::uint64_t>(payload.size());
      head.pod<std::uint64_t>(fnv1a(payload.data(), payload.size()));
      // Written whole or not at all: a second process building the same entry, or reading it
      // meanwhile, never sees half a file. A cache that cannot be written costs only time.
      try {
        std::filesystem::create_directories(cache_dir);
        io::AtomicFile out(model.cache_file_, std::ios::binary);
        out.stream() << head.bytes() << payload;
        out.commit();
      } catch (const std::exception& e) {
        say("wheelset cache not written: " + std::string(e.what()));
      }
    }
  }
  model.basis_ = basis;
  model.tensors_ = tensors;
  model.sampler_ = std::make_shared<ModeSampler>(*basis);
  return model;
}

SurfaceModeTable WheelsetModel::surface_table(geometry::Side side, double step_m, const PatchAt& patch_at) const {
  const auto [lo, hi] = running_surface_m(side);
  return SurfaceModeTable(*basis_, *section_, lo, hi, step_m, std::numbers::pi, patch_at);
}

std::pair<double, double> WheelsetModel::running_surface_m(geometry::Side side) const {
  const double y = geometry::side_sign(side) * options_->rolling_circle_y_m, r0 = options_->nominal_radius_m;
  const auto on_wheel = [&](double yy) { return section_->outer_radius_at(yy) >= 0.9 * r0; };
  if (std::abs(section_->outer_radius_at(y) - r0) > 0.1 * r0) {
    std::ostringstream msg;
    msg << "wheelset.rolling_circle_y_m: the outline of " << section_->source << " has radius "
        << section_->outer_radius_at(y) << " m at y = " << y << " m, not near wheelset.nominal_radius_m = " << r0 << " m";
    throw WheelsetError(msg.str());
  }
  const double dy = 1e-4;
  double lo = y, hi = y;
  while (on_wheel(lo - dy)) lo -= dy;
  while (on_wheel(hi + dy)) hi += dy;
  return {lo, hi};
}

Eigen::VectorXd WheelsetModel::modal_damping_coefficients() const {
  Eigen::VectorXd c(basis_->modes.size());
  for (std::size_t i = 0; i < basis_->modes.size(); ++i)
    c(i) = basis_->modes[i].rigid ? 0.0 : 2.0 * options_->modal_damping * 2.0 * std::numbers::pi * basis_->modes[i].frequency_Hz;
  return c;
}

std::string WheelsetModel::summary() const {
  return basis_->summary() + (from_cache_ ? " (from cache " + cache_file_.string() + ")" : "");
}

}  // namespace railvv::wheelset
