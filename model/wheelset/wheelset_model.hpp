// The wheelset modal model that the coupled simulation uses: section + mesh + free-free modes +
// the eq. (26) tensors, built once and cached on disk.
//
//   WheelsetOptions opts = ...;                       // model/deck/wheelset_deck.hpp reads [wheelset]
//   WheelsetModel ws = WheelsetModel::build(opts, cache_dir);   // once, then from the cache
//   Eq26 e = ws.equations(FrameMotion::steady_curve(V, R, cant, opts.nominal_radius_m));
//   SurfaceModeTable outer = ws.surface_table(geometry::Side::outer);   // Phi, L Phi there (+Y_T, theta = pi)
//   PointModes box = ws.sampler().axle_box(+opts.axle_box_y_m);
//
// The cache file is <cache_dir>/wheelset-<hash>.bin, keyed by a hash of the section vertices, the
// mesh options, the material, the cut-off and the model kind: every option the modes depend on
// (kOptionsOutsideCacheKey lists the others, with why). A file that does not read back (bad magic,
// key, size or checksum) is recomputed with a warning through `warn`; one that does gives the
// model it was written from, bit for bit.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "model/geometry/frame.hpp"
#include "model/geometry/wheelset_section.hpp"
#include "model/wheelset/eulerian_matrices.hpp"
#include "model/wheelset/modal_analysis.hpp"
#include "model/wheelset/mode_sampler.hpp"
#include "model/wheelset/section_mesh.hpp"

namespace railvv::wheelset {

struct WheelsetOptions {
  bool rigid = false;                 // wheelset.model = "rigid": the six rigid-body modes only
  std::filesystem::path section;      // wheelset.section (CSV y_m,r_m)
  double max_frequency_Hz = 4300.0;   // wheelset.max_frequency_Hz (paper: 200 modes to 4.3 kHz)
  double modal_damping = 1e-3;        // wheelset.modal_damping: damping ratio of the elastic modes
  double nominal_radius_m = 0.46;     // wheelset.nominal_radius_m (920 mm wheels)
  double axle_load_N = 120e3;         // wheelset.axle_load_N (Table 1)
  double axle_box_y_m = 1.0;          // wheelset.axle_box_y_m: journal centres at +-y
  double rolling_circle_y_m = 0.75;   // wheelset.rolling_circle_y_m: taping lines at +-y
  // wheelset.contact_shape: the shapes at a contact at its point or over its Hertz ellipse
  // (contact_patch.hpp).
  ContactShape contact_shape = ContactShape::point;
  Material material;                  // wheelset.youngs_modulus_Pa, poisson_ratio, density_kg_per_m3
  MeshOptions mesh;                   // wheelset.element_size_m, elements_across_thickness, ...

  std::string summary() const;
};

class WheelsetModel {
 public:
  using Warn = std::function<void(const std::string&)>;
  // Builds (or loads from cache_dir, when not empty) the modal model.
  static WheelsetModel build(const WheelsetOptions& options, const std::filesystem::path& cache_dir = {},
                             const Warn& warn = {});
  // Builds from a section already in memory (verification geometries).
  static WheelsetModel build(const geometry::WheelsetSection& section, const WheelsetOptions& options,
                             const std::filesystem::path& cache_dir = {}, const Warn& warn = {});

  const WheelsetOptions& options() const { return *options_; }
  const geometry::WheelsetSection& section() const { return *section_; }
  const ModalBasis& basis() const { return *basis_; }
  const EulerianTensors& tensors() const { return *tensors_; }
  const ModeSampler& sampler() const { return *sampler_; }
  int mode_count() const { return static_cast<int>(basis_->modes.size()); }
  bool loaded_from_cache() const { return from_cache_; }
  const std::filesystem::path& cache_file() const { return cache_file_; }

  Eq26 equations(const FrameMotion& motion) const { return assemble_eq26(*tensors_, motion); }
  // Phi, L Phi on the running surface (tread and flange) of the outer (at +Y_T) or inner wheel, at
  // the contact (theta = pi, the bottom): the lateral range is where the outline stays above 0.9 R0
  // around the taping line at side_sign(side) * rolling_circle_y_m (an error when the outline there
  // is not near R0). patch_at: the contact ellipse by y, for contact_shape = patch (empty: the
  // point's shapes).
  SurfaceModeTable surface_table(geometry::Side side, double step_m = 0.5e-3, const PatchAt& patch_at = {}) const;
  // The lateral range [from, to] of that running surface (same rule, same error).
  std::pair<double, double> running_surface_m(geometry::Side side) const;
  // 2 zeta omega_i per mode (0 for the rigid modes): modal damping of eq. (26)'s left side.
  Eigen::VectorXd modal_damping_coefficients() const;
  std::string summary() const;

 private:
  std::shared_ptr<const WheelsetOptions> options_;
  std::shared_ptr<const geometry::WheelsetSection> section_;
  std::shared_ptr<const ModalBasis> basis_;
  std::shared_ptr<const EulerianTensors> tensors_;
  std::shared_ptr<const ModeSampler> sampler_;
  bool from_cache_ = false;
  std::filesystem::path cache_file_;
};

// The cache key (exposed for tests): a hash of the section's vertices and of every option field
// not in kOptionsOutsideCacheKey. cache_key names every field of WheelsetOptions, Material and
// MeshOptions, so that a field added to one of them does not compile until it is hashed there or
// listed here; tests/test_wheelset.cpp changes each field in turn and holds the key to this list.
std::uint64_t cache_key(const geometry::WheelsetSection& section, const WheelsetOptions& options);

// The option fields that the modal model (modes, eq. (26) tensors, sampler) does not depend on.
struct OptionOutsideCacheKey {
  std::string_view field;  // as spelt in WheelsetOptions
  std::string_view why;
};
inline constexpr std::array<OptionOutsideCacheKey, 7> kOptionsOutsideCacheKey = {{
    {"section", "the key hashes the section's vertices, not the path they were read from"},
    {"modal_damping", "damps the modal coordinates (modal_damping_coefficients), not the modes"},
    {"nominal_radius_m", "where the running surface is looked for (running_surface_m), not the modes"},
    {"axle_load_N", "a load of the coupled model (its contact patches), not of the free-free modes"},
    {"axle_box_y_m", "where the coupled model reads the modes (the journals), not the modes"},
    {"rolling_circle_y_m", "where the running surface is centred (surface_table), not the modes"},
    {"contact_shape", "how the shapes are read at a contact (surface_table), not the modes"},
}};

}  // namespace railvv::wheelset
