// The verification cases of the flexible rotating wheelset (ids verification/wheelset/...): mass and
// inertia against the exact polygon integrals, rigid-body modes, mesh convergence (with mode-shape
// figures), a free-free cylinder against closed forms, the structure of the eq. (26) matrices,
// gyroscopic splitting, energy conservation in a constant curve, and the rigid option. References
// and tolerances: references/verification/wheelset/<name>.csv. The cylinder also judges another
// code's free-free frequencies of the same cylinder (docs/external-results.md).
#include "bench/case.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>

#include "bench/number_format.hpp"
#include "model/deck/wheelset_deck.hpp"
#include "model/geometry/wheelset_section.hpp"
#include "model/wheelset/eulerian_integrals.hpp"
#include "model/wheelset/fe_assembly.hpp"
#include "model/wheelset/wheelset_model.hpp"
#include "verification/wheelset_closed_forms.hpp"
#include "verification/wheelset_eigenfrequencies.hpp"

namespace railvv::verification {
namespace {

using namespace railvv::wheelset;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The paper's running condition: 150 km/h, R = 1000 m, cant 150 mm over 1.5 m between rail centres.
constexpr double kCurveRadius_m = 1000.0;
const double kCant_rad = std::asin(0.150 / 1.5);
constexpr double kRollingRadius_m = 0.46;

// The paper's wheelset: the shipped section with the defaults of docs/deck-reference.md#wheelset.
WheelsetOptions paper_options(const harness::CaseContext& ctx) {
  WheelsetOptions o;
  o.section = ctx.reference("wheelsets/trailer_920_s1002.csv");
  return o;
}

// The configured wheelset: [wheelset] of the user's deck over the paper's (section, material,
// mesh, damping), read from an empty deck of the case so that `bench --deck` reaches it. What a
// case sets after it (its cut-off, a coarse mesh) is part of what it checks.
WheelsetOptions configured_options(const harness::CaseContext& ctx, const std::string& name) {
  return deck::read_wheelset_options(ctx.parse_deck("", name).root());
}

// Quick cases check properties that hold on any mesh: a coarse one keeps them to seconds.
WheelsetOptions coarse_options(const harness::CaseContext& ctx, const std::string& name, double f_max) {
  WheelsetOptions o = configured_options(ctx, name);
  o.max_frequency_Hz = f_max;
  o.mesh.element_size_m = 0.05;
  o.mesh.elements_across_thickness = 1.5;
  o.mesh.corner_refinement = 0.5;
  return o;
}

// A check that holds for any section runs on the configured wheelset (its quantities unprefixed)
// and again on the shipped light-design section (docs/deck-reference.md#wheelset; quantities prefixed "light_"),
// with everything else the case set kept.
struct SectionRun {
  std::string prefix;  // "" or "light_"
  WheelsetOptions options;
};

std::array<SectionRun, 2> with_light_section(const harness::CaseContext& ctx, const WheelsetOptions& o) {
  WheelsetOptions light = o;
  light.section = ctx.source_dir / deck::kLightWheelsetSection;
  return {SectionRun{"", o}, SectionRun{"light_", std::move(light)}};
}

// Which section a note or table of a run is about: its file's name.
std::string section_label(const SectionRun& run) {
  return run.options.section.filename().string() + ": ";
}

double asymmetry(const Eigen::MatrixXd& X, double sign) { return (X - sign * X.transpose()).norm() / X.norm(); }

// The six unit rigid motions as harmonic fields: translations e_1, e_2, e_3, then rotations about
// X_T, Y_T, Z_T through the point y_c on the axle (e_k x (u - y_c e_2)).
FieldSet rigid_motions(const SectionMesh& mesh, double y_c) {
  FieldSet f = unit_vector_fields(mesh);
  const int nodes = static_cast<int>(mesh.nodes.size());
  f.amplitude.conservativeResize(Eigen::NoChange, 6);
  f.amplitude.rightCols(3).setZero();
  for (int p = 0; p < nodes; ++p) {
    const double y = mesh.nodes[p].x() - y_c, r = mesh.nodes[p].y();
    f.amplitude.block<3, 1>(3 * p, 3) << y, -y, -r;  // about X_T: n = 1, s = 0
    f.amplitude(3 * p + 1, 4) = r;                   // about Y_T: n = 0
    f.amplitude.block<3, 1>(3 * p, 5) << -y, y, r;   // about Z_T: n = 1, s = 1
  }
  f.n.insert(f.n.end(), {1, 0, 1});
  f.s.insert(f.s.end(), {0, 0, 1});
  f.column.insert(f.column.end(), {3, 4, 5});
  return f;
}

// 1. Mass, centre and inertia from the FE mass matrices of harmonics 0 and 1.
struct FeMassProperties {
  double mass_kg = 0.0, centre_y_m = 0.0, axial_inertia_kg_m2 = 0.0, diametral_inertia_kg_m2 = 0.0;
  std::string mesh_summary;
};

FeMassProperties fe_mass_properties(const geometry::WheelsetSection& section, const WheelsetOptions& o) {
  const auto mesh = mesh_section(section, o.mesh);
  const auto m0 = harmonic_matrices(mesh, o.material, 0).M, m1 = harmonic_matrices(mesh, o.material, 1).M;
  const int nodes = static_cast<int>(mesh.nodes.size());
  Eigen::VectorXd ey = Eigen::VectorXd::Zero(3 * nodes), y = ey, spin = ey, roll = ey;
  for (int p = 0; p < nodes; ++p) {
    const double yy = mesh.nodes[p].x(), r = mesh.nodes[p].y();
    ey(3 * p + 2) = 1.0;
    y(3 * p + 2) = yy;
    spin(3 * p + 1) = r;
    roll.segment<3>(3 * p) << yy, -yy, -r;
  }
  const double mass = ey.dot(m0 * ey), yc = ey.dot(m0 * y) / mass;
  return {mass, yc, spin.dot(m0 * spin), roll.dot(m1 * roll) - mass * yc * yc, mesh.summary()};
}

harness::Outcome mass_inertia(const harness::CaseContext& ctx) {
  harness::Outcome out;
  for (const SectionRun& run : with_light_section(ctx, configured_options(ctx, "verification/wheelset/mass-inertia"))) {
    const WheelsetOptions& o = run.options;
    const auto section = geometry::read_wheelset_section(o.section);
    const auto exact = section.integrals(o.material.density_kg_per_m3);
    const FeMassProperties fe = fe_mass_properties(section, o);
    out.measure(run.prefix + "fe_mass_kg", fe.mass_kg, exact.mass_kg);
    out.measure(run.prefix + "fe_centre_y_m", fe.centre_y_m, exact.centre_y_m);
    out.measure(run.prefix + "fe_axial_inertia_kg_m2", fe.axial_inertia_kg_m2, exact.axial_inertia_kg_m2);
    out.measure(run.prefix + "fe_diametral_inertia_kg_m2", fe.diametral_inertia_kg_m2, exact.diametral_inertia_kg_m2);
    out.report(run.prefix + "meridian_area_m2", exact.meridian_area_m2, "m2");
    out.note(section_label(run) + "mesh: " + fe.mesh_summary + ".");
  }
  out.note("FE values from the consistent mass matrices of harmonics n = 0 (translation along the axle, spin) and "
           "n = 1 (rotation about X_T).");
  return out;
}

// 1b. The shipped sections stand for the paper's wheelset: their mass is Table 1's (its reference
// holds for the paper's configuration only, so it reads no deck). Their count of free-free modes
// below the paper's cut-off, against the paper's 200 of Section 2.1, is shown, not checked: the
// paper's section is unknown (docs/deck-reference.md#wheelset).
harness::Outcome table1_mass(const harness::CaseContext& ctx) {
  harness::Outcome out;
  for (const SectionRun& run : with_light_section(ctx, paper_options(ctx))) {
    const WheelsetOptions& o = run.options;
    const FeMassProperties fe = fe_mass_properties(geometry::read_wheelset_section(o.section), o);
    out.measure(run.prefix + "table1_mass_kg", fe.mass_kg);
    const auto ws = WheelsetModel::build(o, ctx.cache_dir);
    out.report(run.prefix + "modes_below_" + harness::format_number(o.max_frequency_Hz) + "_Hz", ws.mode_count(), "-");
    out.note(section_label(run) + "mesh: " + fe.mesh_summary + ".");
  }
  out.note("The FE mass of harmonic n = 0 (exact for the polygon: verification/wheelset/mass-inertia). Modes: every "
           "free-free mode below the default cut-off on the default mesh, rigid ones included, each n >= 1 pair "
           "counted twice (the paper's count: 200 below 4.3 kHz, Section 2.1).");
  return out;
}


// Whether a shape is drawn by its circumferential displacement (torsion-like shapes have little else).
bool drawn_circumferentially(const HarmonicShape& h) {
  return h.amplitude.reshaped(3, h.amplitude.size() / 3).row(1).squaredNorm() > 0.5 * h.amplitude.squaredNorm();
}

// The meridian section at theta = 0, undeformed and deformed by one shape (its largest
// displacement drawn as 6 cm), lifted by `lift` metres; the circumferential displacement of a
// torsion-like shape is drawn radially.
std::array<harness::Series, 2> section_outlines(const ModeSampler& sampler, const ModalBasis& b,
                                                const geometry::WheelsetSection& section, const HarmonicShape& h,
                                                double lift, const std::string& label) {
  const int shape = static_cast<int>(&h - b.shapes.data());
  const bool torsion = drawn_circumferentially(h);
  harness::Series undeformed{"undeformed", {}, {}, harness::Series::Style::lines};
  harness::Series deformed{label, {}, {}, harness::Series::Style::lines};
  std::vector<Eigen::Vector3d> a;
  double amax = 0.0;
  for (const auto& v : section.vertices) {
    a.push_back(sampler.shape_amplitudes(v.x(), v.y()).col(shape));
    amax = std::max(amax, a.back().norm());
  }
  const double scale = 0.06 / amax;
  for (std::size_t i = 0; i <= section.vertices.size(); ++i) {
    const std::size_t k = i % section.vertices.size();
    const auto& v = section.vertices[k];
    undeformed.x.push_back(v.x());
    undeformed.y.push_back(v.y() + lift);
    deformed.x.push_back(v.x() + scale * a[k].z());
    deformed.y.push_back(v.y() + lift + scale * (torsion ? a[k].y() : a[k].x()));
  }
  return {undeformed, deformed};
}

harness::Figure mode_shape_figure(const ModalBasis& b, const geometry::WheelsetSection& section,
                                  const HarmonicShape& h, const std::string& name) {
  harness::Figure fig;
  fig.name = name;
  fig.title = "Mode shape: " + h.type + ", n = " + std::to_string(h.n) + ", " + harness::format_number(h.frequency_Hz, 5) +
              " Hz (meridian section at theta = 0" +
              (drawn_circumferentially(h) ? "; circumferential displacement drawn radially" : "") + ")";
  fig.x_label = "y (m)";
  fig.y_label = "r (m)";
  const auto outlines = section_outlines(ModeSampler(b), b, section, h, 0.0, "deformed (scaled)");
  fig.series = {outlines[0], outlines[1]};
  return fig;
}

// The first `count` elastic shapes in order of frequency in one figure, each section lifted
// 0.6 m above the one before: the lowest mode shapes at a glance.
harness::Figure first_elastic_modes_figure(const ModalBasis& b, const geometry::WheelsetSection& section,
                                           std::size_t count) {
  std::vector<const HarmonicShape*> elastic;
  for (const auto& h : b.shapes)
    if (!h.rigid) elastic.push_back(&h);
  std::sort(elastic.begin(), elastic.end(),
            [](const HarmonicShape* x, const HarmonicShape* y) { return x->frequency_Hz < y->frequency_Hz; });
  elastic.resize(std::min(count, elastic.size()));
  harness::Figure fig;
  fig.name = "first_elastic_modes";
  fig.title = "The first " + std::to_string(elastic.size()) +
              " elastic mode shapes (meridian section at theta = 0, each 0.6 m above the one before)";
  fig.x_label = "y (m)";
  fig.y_label = "r (m), lifted 0.6 m per mode";
  const ModeSampler sampler(b);
  for (std::size_t i = 0; i < elastic.size(); ++i) {
    const HarmonicShape& h = *elastic[i];
    auto outlines = section_outlines(sampler, b, section, h, 0.6 * static_cast<double>(i),
                                     std::to_string(i + 1) + ": " + h.type + ", n = " + std::to_string(h.n) + ", " +
                                         harness::format_number(h.frequency_Hz, 4) + " Hz");
    outlines[0].label = i == 0 ? "undeformed" : "";
    fig.series.push_back(std::move(outlines[0]));
    fig.series.push_back(std::move(outlines[1]));
  }
  return fig;
}

// The first shape of each family present in the basis, as mode-shape figures.
void add_mode_shape_figures(harness::Outcome& out, const ModalBasis& b, const geometry::WheelsetSection& section) {
  const std::vector<std::pair<std::string, int>> wanted = {{"torsion", 0},     {"axle bending", 1}, {"umbrella", 0},
                                                           {"wheel axial", 2}, {"wheel axial", 3},  {"wheel radial", 2}};
  for (const auto& [type, n] : wanted)
    for (const auto& h : b.shapes)
      if (!h.rigid && h.n == n && h.type == type) {
        std::string name = "mode_" + type + "_n" + std::to_string(n);
        std::replace(name.begin(), name.end(), ' ', '_');
        out.add_figure(mode_shape_figure(b, section, h, name));
        break;
      }
}

// 2. Rigid-body modes: near-zero eigenvalues, exact rigid motions, no strain energy.
void rigid_modes_checks(harness::Outcome& out, const SectionRun& run, const std::filesystem::path& cache_dir) {
  const auto ws = WheelsetModel::build(run.options, cache_dir);
  const ModalBasis& b = ws.basis();
  const double f1 = b.first_elastic_Hz();
  // The solver's rigid frequencies are zero in theory, round-off in practice (below 2e-3 Hz on the
  // default mesh), moving with any change of the arithmetic. Their check allows 1e-3 f1
  // (references/verification/wheelset/rigid-modes.csv); a change below a tenth of that, 1e-4 f1
  // (8e-3 Hz at f1 = 79 Hz: an eigenvalue 1e-8 of the first elastic one's, still round-off), says
  // nothing about the model.
  const double rigid_scale_Hz = 1e-4 * f1;
  double worst_f = 0.0, worst_energy = 0.0;
  std::map<int, int> rigid_of_n;  // the solver's near-zero eigenvalues of each harmonic, in its order
  for (const auto& h : b.shapes) {
    if (!h.rigid) continue;
    worst_f = std::max(worst_f, std::abs(h.solver_frequency_Hz) / f1);
    const Eigen::SparseMatrix<double> K = harmonic_matrices(b.mesh, b.material, h.n).K;
    const Eigen::VectorXd abs_a = h.amplitude.cwiseAbs();
    const Eigen::SparseMatrix<double> abs_K = K.cwiseAbs();
    worst_energy = std::max(worst_energy, std::abs(h.amplitude.dot(K * h.amplitude)) / abs_a.dot(abs_K * abs_a));
    out.report_zero_in_theory(run.prefix + "solver_rigid_n" + std::to_string(h.n) + "_" +
                                  std::to_string(++rigid_of_n[h.n]) + "_Hz",
                              h.solver_frequency_Hz, "Hz", rigid_scale_Hz);
  }
  out.measure(run.prefix + "max_rigid_to_first_elastic_ratio", worst_f);
  out.measure(run.prefix + "max_rigid_strain_energy_ratio", worst_energy);
  // Each unit rigid motion psi_k minus its projection on the rigid modes, in the mass norm.
  const double yc = ws.section().integrals(b.material.density_kg_per_m3).centre_y_m;
  const FieldSet psi = rigid_motions(b.mesh, yc);
  const FieldSet modes = mode_fields(b);
  const Eigen::MatrixXd T = ModalIntegrator(b.mesh, b.material.density_kg_per_m3, modes, psi).integrate({});
  double worst_residual = 0.0, worst_elastic = 0.0;
  for (int k = 0; k < psi.size(); ++k) {
    const auto M = harmonic_matrices(b.mesh, b.material, psi.n[k]).M;
    Eigen::VectorXd res = psi.amplitude.col(psi.column[k]);
    const double norm2 = res.dot(M * res);
    double leak = 0.0;
    for (int i = 0; i < modes.size(); ++i) {
      const bool same = modes.n[i] == psi.n[k] && (psi.n[k] == 0 || modes.s[i] == psi.s[k]);
      if (b.modes[i].rigid && same) res -= T(i, k) * modes.amplitude.col(modes.column[i]);
      else if (b.modes[i].rigid) leak += T(i, k) * T(i, k);
      else worst_elastic = std::max(worst_elastic, std::abs(T(i, k)) / std::sqrt(norm2));
    }
    worst_residual = std::max(worst_residual, std::sqrt((res.dot(M * res) + leak) / norm2));
  }
  out.measure(run.prefix + "max_rigid_motion_residual", worst_residual);
  out.measure(run.prefix + "max_elastic_rigid_coupling", worst_elastic);
  out.report(run.prefix + "first_elastic_Hz", f1, "Hz");
  out.note(section_label(run) + "modes below 500 Hz on the default mesh (" + b.mesh.summary() + ").");
  if (!run.prefix.empty()) return;  // the figures show the configured wheelset
  out.add_figure(first_elastic_modes_figure(b, ws.section(), 4));
  add_mode_shape_figures(out, b, ws.section());
}

harness::Outcome rigid_modes(const harness::CaseContext& ctx) {
  harness::Outcome out;
  WheelsetOptions configured = configured_options(ctx, "verification/wheelset/rigid-modes");
  configured.max_frequency_Hz = 500.0;  // the first elastic modes of each family (figures below)
  for (const SectionRun& run : with_light_section(ctx, configured)) rigid_modes_checks(out, run, ctx.cache_dir);
  out.note("The solver's six near-zero eigenpairs are replaced by the exact rigid fields, mass-orthonormalised; the "
           "elastic modes are M-orthogonalised against them.");
  return out;
}

struct ShapeKey {
  int n, index;
  bool operator<(const ShapeKey& o) const { return n != o.n ? n < o.n : index < o.index; }
};

// Elastic shapes keyed by (n, order within n).
std::map<ShapeKey, const HarmonicShape*> elastic_shapes(const ModalBasis& b) {
  std::map<ShapeKey, const HarmonicShape*> out;
  std::map<int, int> count;
  for (const auto& h : b.shapes)
    if (!h.rigid) out[{h.n, count[h.n]++}] = &h;
  return out;
}

// 3. Mesh convergence: default mesh against the mesh refined twice in each direction.
harness::Outcome mesh_convergence(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const WheelsetOptions o = configured_options(ctx, "verification/wheelset/mesh-convergence");
  const auto section = geometry::read_wheelset_section(o.section);
  const ModalAnalysisOptions mo{o.max_frequency_Hz, false};
  const ModalBasis coarse = free_free_modes(section, mesh_section(section, o.mesh), o.material, mo);
  ctx.progress(0.25);
  const ModalBasis fine = free_free_modes(section, mesh_section(section, o.mesh.refined(1)), o.material, mo);
  const auto a = elastic_shapes(coarse), b = elastic_shapes(fine);
  std::vector<std::pair<double, ShapeKey>> order;
  for (const auto& [k, h] : a) order.push_back({h->frequency_Hz, k});
  std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  harness::Table table{"convergence", "First 30 elastic frequencies (distinct meridian shapes)",
                       {"#", "n", "type", "default mesh (Hz)", "refined mesh (Hz)", "change (%)"}, {}};
  double worst = 0.0;
  for (std::size_t i = 0; i < order.size() && i < 30; ++i) {
    const auto& k = order[i].second;
    const auto it = b.find(k);
    const double f0 = a.at(k)->frequency_Hz, f1 = it == b.end() ? 0.0 : it->second->frequency_Hz;
    const double change = it == b.end() ? 1.0 : std::abs(f0 - f1) / f1;
    worst = std::max(worst, change);
    table.rows.push_back({std::to_string(i + 1), std::to_string(k.n), a.at(k)->type, harness::format_number(f0, 7), harness::format_number(f1, 7),
                          harness::format_number(100.0 * change, 3)});
  }
  out.measure("max_rel_change_first_30", worst);
  out.add_table(std::move(table));
  out.report("modes_below_cut_off", static_cast<double>(coarse.modes.size()), "-");
  out.report("highest_harmonic", coarse.highest_harmonic, "-");
  out.note("Default mesh: " + coarse.mesh.summary() + " (" + o.mesh.summary() + "); refined: " + fine.mesh.summary() +
           " (" + o.mesh.refined(1).summary() + "). Shapes matched by harmonic n and order within n.");
  add_mode_shape_figures(out, coarse, section);
  return out;
}

// 4. Free-free solid cylinder against Timoshenko bending, Love's axial rod and Saint-Venant torsion.
// It also judges another code's frequencies of the same cylinder (docs/external-results.md): the
// request names each mode, railvv's own come from its modal basis.
const wheelset_cf::Cylinder kCylinder{0.05, 1.0, 210e9, 0.3, 7850.0};
constexpr double kCylinderMaxFrequency_Hz = 3500.0, kCylinderElement_m = 0.01;

// How far two correct codes of this model (3D elasticity of the solid of revolution) may differ on
// the cylinder's frequencies: the tolerance of the code-to-code comparison
// (docs/external-results.md#code-to-code-comparison).
const harness::CodeToCodeTolerance kFreeFreeFrequency{
    0.005, 0.0,
    "0.5 %: both codes solve the elasticity of the same solid, so only their meshes separate them; railvv's "
    "10 mm mesh leaves its torsion modes, exact 3D solutions, within 1e-6 of Saint-Venant's closed form, and "
    "0.5 % (the case's tolerance where only the mesh error remains) leaves another code's coarser mesh room"};

// The shortest text that reads back as the same double.
std::string exact(double v) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}

harness::ResultsRequest cylinder_request(const harness::CaseContext&) {
  const wheelset_cf::Cylinder& c = kCylinder;
  std::string section = "# meridian half-section of the cylinder: y along the axis, r from it (m)\ny_m,r_m\n";
  const auto outline = geometry::cylinder_section(c.radius_m, c.length_m).vertices;
  for (std::size_t i = 0; i <= outline.size(); ++i) {
    const Eigen::Vector2d& p = outline[i % outline.size()];  // the last row repeats the first
    section += exact(p.x()) + "," + exact(p.y()) + "\n";
  }
  const std::string deck =
      "# a free-free solid steel cylinder, R = " + exact(c.radius_m) + " m, L = " + exact(c.length_m) +
      " m: the solid of revolution of cylinder.csv, no support, not rotating\n[wheelset]\nsection = \"cylinder.csv\"\n"
      "youngs_modulus_Pa = " + exact(c.youngs_modulus_Pa) + "\npoisson_ratio = " + exact(c.poisson_ratio) +
      "\ndensity_kg_per_m3 = " + exact(c.density_kg_per_m3) +
      "\n# railvv's discretisation (yours is your own: say it in the manifest's notes)\nmax_frequency_Hz = " +
      exact(kCylinderMaxFrequency_Hz) + "\nelement_size_m = " + exact(kCylinderElement_m) + "\n";
  const std::string accuracy = ", below 3500 Hz, to 6 significant digits of the code's converged value";
  auto bending = [&](int k) {
    return harness::ResultsColumn{"bending_" + std::to_string(k), "Hz", "Hz",
                                  "frequency of free-free bending mode " + std::to_string(k) + " in ascending order "
                                  "(circumferential order n = 1: the axis bends; a pair of equal frequencies in two "
                                  "planes, counted once)" + accuracy, kFreeFreeFrequency};
  };
  auto torsion = [&](int k) {
    return harness::ResultsColumn{"torsion_" + std::to_string(k), "Hz", "Hz",
                                  "frequency of torsion mode " + std::to_string(k) + " in ascending order (n = 0, circumferential "
                                  "displacement: the sections turn about the axis)" + accuracy, kFreeFreeFrequency};
  };
  harness::ResultsRequest r;
  r.summary = "The first free-free frequencies of a solid steel cylinder (L/D = 10): three bending, two torsion and "
              "one axial, against the Timoshenko beam, Saint-Venant torsion and Love's rod.";
  r.scenarios = {{"cylinder.toml", deck, "a solid cylinder in place of the wheelset section, free-free", {},
                  {{"cylinder.csv", section}}}};
  r.files = {{"cylinder_frequencies.csv", "cylinder.toml", "one row",
              {bending(1), bending(2), bending(3), torsion(1), torsion(2),
               {"axial_1", "Hz", "Hz", "frequency of the first axial mode (n = 0, axial displacement: the ends move "
                                       "apart)" + accuracy, kFreeFreeFrequency}}}};
  return r;
}

// railvv's frequencies of the cylinder by mode family (harmonic n and dominant displacement), in
// ascending order; a mode the basis lacks is 0 Hz, which fails its check.
harness::ResultTables cylinder_tables(const WheelsetModel& ws) {
  std::vector<double> bending, torsion, axial;
  for (const auto& h : ws.basis().shapes) {
    if (h.rigid) continue;
    const auto a = h.amplitude.reshaped(3, h.amplitude.size() / 3);
    if (h.n == 1) bending.push_back(h.frequency_Hz);
    if (h.n == 0 && a.row(1).squaredNorm() > 0.5 * a.squaredNorm()) torsion.push_back(h.frequency_Hz);
    if (h.n == 0 && a.row(2).squaredNorm() > 0.5 * a.squaredNorm()) axial.push_back(h.frequency_Hz);
  }
  harness::ResultsTable t;
  auto add = [&t](const std::string& family, std::vector<double> f, int count) {
    std::sort(f.begin(), f.end());
    for (int k = 0; k < count; ++k)
      t.add_column(family + "_" + std::to_string(k + 1) + "_Hz", {k < static_cast<int>(f.size()) ? f[k] : 0.0});
  };
  add("bending", bending, 3);
  add("torsion", torsion, 2);
  add("axial", axial, 1);
  return {{"cylinder_frequencies.csv", t}};
}

harness::Outcome cylinder(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const wheelset_cf::Cylinder& c = kCylinder;
  WheelsetOptions o = paper_options(ctx);  // the cylinder's own steel: the closed forms use c
  o.material.youngs_modulus_Pa = c.youngs_modulus_Pa;
  o.material.poisson_ratio = c.poisson_ratio;
  o.material.density_kg_per_m3 = c.density_kg_per_m3;
  o.max_frequency_Hz = kCylinderMaxFrequency_Hz;
  o.mesh.element_size_m = kCylinderElement_m;
  std::string mesh;
  const harness::ResultTables results = ctx.results([&] {
    const auto ws = WheelsetModel::build(geometry::cylinder_section(c.radius_m, c.length_m), o, ctx.cache_dir);
    mesh = ws.basis().mesh.summary();
    return cylinder_tables(ws);
  });
  const harness::ResultsTable& f = results.at("cylinder_frequencies.csv");
  const auto timo = wheelset_cf::timoshenko_free_free_bending_Hz(c, 3);
  for (int k = 0; k < 3; ++k) {
    const std::string q = "bending_" + std::to_string(k + 1) + "_Hz";
    out.measure(q, f.value(q), timo[k]);
  }
  for (int k = 0; k < 2; ++k) {
    const std::string q = "torsion_" + std::to_string(k + 1) + "_Hz";
    out.measure(q, f.value(q), wheelset_cf::torsion_Hz(c, k + 1));
  }
  out.measure("axial_1_Hz", f.value("axial_1_Hz"), wheelset_cf::love_axial_Hz(c, 1));
  const double eb = std::pow(4.730040745, 2) / (kTwoPi * c.length_m * c.length_m) * std::sqrt(210e9 * c.radius_m * c.radius_m / (4 * 7850.0));
  out.report("euler_bernoulli_bending_1_Hz", eb, "Hz");
  out.note("Cylinder R = 0.05 m, L = 1 m (L/D = 10), steel; " +
           (ctx.external() ? std::string("supplied frequencies") : "mesh " + mesh) +
           "; Timoshenko shear coefficient (Cowper) " + harness::format_number(wheelset_cf::cowper_shear_coefficient(0.3), 4) + ".");
  return out;
}

FrameMotion paper_curve(double speed_kmh) {
  return FrameMotion::steady_curve(speed_kmh / 3.6, kCurveRadius_m, kCant_rad, kRollingRadius_m);
}

// 5. Structure of the eq. (26) matrices.
void matrix_structure_checks(harness::Outcome& out, const SectionRun& run, const std::filesystem::path& cache_dir) {
  const auto ws = WheelsetModel::build(run.options, cache_dir);
  FrameMotion m = paper_curve(150.0);
  m.angular_acceleration_rad_s2 << 0.01, -0.02, 0.03;  // R and H vanish in a constant curve: exercise them
  const Eq26 e = ws.equations(m);
  out.measure(run.prefix + "V_skew_residual", asymmetry(e.V, -1));
  out.measure(run.prefix + "P_skew_residual", asymmetry(e.P, -1));
  out.measure(run.prefix + "R_skew_residual", asymmetry(e.R, -1));
  out.measure(run.prefix + "A_minus_C_symmetry_residual", asymmetry(e.A - e.C, 1));
  out.measure(run.prefix + "S_symmetry_residual", asymmetry(e.S, 1));
  out.measure(run.prefix + "B_symmetry_residual", asymmetry(e.B, 1));
  const Eigen::VectorXd ac = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(e.A - e.C).eigenvalues();
  const Eigen::VectorXd bb = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(e.B).eigenvalues();
  out.measure(run.prefix + "A_minus_C_max_eigenvalue_rel", ac.maxCoeff() / ac.cwiseAbs().maxCoeff());
  out.measure(run.prefix + "B_min_eigenvalue_rel", -bb.minCoeff() / bb.cwiseAbs().maxCoeff());
  // D: the modal stiffness Phi^T K_n Phi from the FE stiffness, against diag(omega^2).
  const ModalBasis& b = ws.basis();
  double worst = 0.0, wmax = 0.0;
  for (const auto& h : b.shapes) wmax = std::max(wmax, std::pow(kTwoPi * h.frequency_Hz, 2));
  for (int n = 0; n <= b.highest_harmonic; ++n) {
    const auto K = harmonic_matrices(b.mesh, b.material, n).K;
    for (const auto& hi : b.shapes)
      for (const auto& hj : b.shapes)
        if (hi.n == n && hj.n == n) {
          const double kij = hi.amplitude.dot(K * hj.amplitude);
          const double dij = &hi == &hj ? std::pow(kTwoPi * hi.frequency_Hz, 2) : 0.0;
          worst = std::max(worst, std::abs(kij - dij) / wmax);
        }
  }
  double dmax = 0.0;
  for (int i = 0; i < e.D.size(); ++i) dmax = std::max(dmax, std::abs(e.D(i) - std::pow(kTwoPi * b.modes[i].frequency_Hz, 2)));
  out.measure(run.prefix + "D_modal_stiffness_residual", std::max(worst, dmax / wmax));
  out.report(run.prefix + "A_asymmetry", asymmetry(e.A, 1), "-");
  out.report(run.prefix + "C_asymmetry", asymmetry(e.C, 1), "-");
  out.report(run.prefix + "modes", ws.mode_count(), "-");
  out.note(section_label(run) + "coarse mesh (" + b.mesh.summary() + "), modes below 4300 Hz; frame motion: " +
           m.summary() + ".");
}

harness::Outcome matrix_structure(const harness::CaseContext& ctx) {
  harness::Outcome out;
  for (const SectionRun& run : with_light_section(ctx, coarse_options(ctx, "verification/wheelset/matrix-structure", 4300.0)))
    matrix_structure_checks(out, run, ctx.cache_dir);
  return out;
}

// 6. Gyroscopic splitting of the wheel modes in the paper's curve at 150 and 300 km/h.
void gyroscopic_splitting_checks(harness::Outcome& out, const SectionRun& run, const std::filesystem::path& cache_dir) {
  const auto ws = WheelsetModel::build(run.options, cache_dir);
  const ModalBasis& b = ws.basis();
  const Eigen::SparseMatrix<double> meridian = assemble(b.mesh, MeridianMass(b.material.density_kg_per_m3));
  std::map<int, Eigen::SparseMatrix<double>> mass_of_harmonic;
  harness::Table table{run.prefix + "splitting",
                       section_label(run) + "wheel mode families (n >= 1): forward/backward half-splitting against n Omega / 2 pi",
                       {"speed (km/h)", "n", "type", "f (Hz)", "half-split (Hz)", "n Omega/2pi (Hz)", "error (%)",
                        "Omega |n + beta|/2pi (Hz)", "error (%)"}, {}};
  for (double kmh : {150.0, 300.0}) {
    const FrameMotion m = paper_curve(kmh);
    const Eq26 e = ws.equations(m);
    const auto eig = homogeneous_eigenfrequencies(b, e.stiffness(), e.gyroscopic());
    // Families: elastic shapes of one n within 1 % of each other (the two wheels in and out of phase).
    std::vector<std::vector<int>> families;
    for (int s = 0; s < static_cast<int>(b.shapes.size()); ++s) {
      const auto& h = b.shapes[s];
      if (h.rigid) continue;
      bool placed = false;
      for (auto& fam : families) {
        const auto& g = b.shapes[fam.front()];
        if (g.n == h.n && g.type == h.type && std::abs(g.frequency_Hz - h.frequency_Hz) < 0.01 * h.frequency_Hz) {
          fam.push_back(s);
          placed = true;
        }
      }
      if (!placed) families.push_back({s});
    }
    double worst_coriolis = 0.0, worst_plain = 0.0, worst_n0 = 0.0, n1_split = 0.0, torsion_shift = 0.0,
           torsion_vs_centrifugal = 0.0;
    for (const auto& fam : families) {
      const auto& h = b.shapes[fam.front()];
      std::vector<double> f;
      for (const auto& e : eig)
        if (std::find(fam.begin(), fam.end(), e.shape) != fam.end()) f.push_back(e.f_Hz);
      std::sort(f.begin(), f.end());
      auto cached = mass_of_harmonic.find(h.n);
      if (cached == mass_of_harmonic.end())
        cached = mass_of_harmonic.emplace(h.n, assemble(b.mesh, HarmonicMass(h.n, b.material.density_kg_per_m3))).first;
      const Eigen::SparseMatrix<double>& M = cached->second;
      const auto part = [&](const Eigen::VectorXd& a, int k) {
        Eigen::VectorXd p = Eigen::VectorXd::Zero(a.size());
        for (Eigen::Index i = k; i < a.size(); i += 3) p(i) = a(i);
        return p;
      };
      if (h.n == 0) {
        const bool wheel = h.type == "umbrella" || h.type.rfind("wheel", 0) == 0;
        for (std::size_t i = 0; i < f.size(); ++i) {
          const double shift = std::abs(f[i] - h.frequency_Hz) / h.frequency_Hz;
          if (wheel) worst_n0 = std::max(worst_n0, shift);
        }
        if (wheel && f.size() != fam.size()) worst_n0 = 1.0;
        if (h.type == "torsion" && torsion_shift == 0.0 && f.size() == 1) {
          // centrifugal softening of eq. (26): omega^2 - Omega^2 int rho |L Phi|^2, |L Phi|^2 = a_r^2 + a_th^2
          const Eigen::VectorXd ar = part(h.amplitude, 0), at = part(h.amplitude, 1);
          const double kappa = ar.dot(M * ar) + at.dot(M * at);
          const double w0 = kTwoPi * h.frequency_Hz;
          const double predicted = std::sqrt(w0 * w0 - m.spin_rad_s * m.spin_rad_s * kappa) / kTwoPi;
          torsion_shift = (f[0] - h.frequency_Hz) / h.frequency_Hz;
          torsion_vs_centrifugal = std::abs(f[0] - predicted) / h.frequency_Hz;
        }
        continue;
      }
      const double expected = h.n * m.spin_rad_s / kTwoPi;
      // First-order splitting of an isolated pair: Omega |V_cs| with V_cs = n + beta, beta = 2 pi int rho a_r a_th r dA
      // (the Coriolis coupling of the basis rotation, Bryan's effect).
      double coriolis = 0.0;
      for (int s : fam) {
        const Eigen::VectorXd& a = b.shapes[s].amplitude;
        const Eigen::VectorXd ar = a(Eigen::seq(0, Eigen::last, 3)), at = a(Eigen::seq(1, Eigen::last, 3));
        const double beta = kTwoPi * ar.dot(meridian * at);
        coriolis += std::abs(h.n + beta) * m.spin_rad_s / kTwoPi / fam.size();
      }
      double half = 0.0;
      if (f.size() == 2 * fam.size()) {
        const std::size_t k = fam.size();
        double lo = 0.0, hi = 0.0;
        for (std::size_t i = 0; i < k; ++i) {
          lo += f[i] / k;
          hi += f[k + i] / k;
        }
        half = 0.5 * (hi - lo);
      }
      if (h.n == 1) {
        if (n1_split == 0.0 && h.type == "axle bending") n1_split = 2.0 * half;
        continue;
      }
      if (h.type.rfind("wheel", 0) != 0) continue;
      const double plain = std::abs(half - expected) / expected, corrected = std::abs(half - coriolis) / expected;
      worst_plain = std::max(worst_plain, plain);
      worst_coriolis = std::max(worst_coriolis, corrected);
      table.rows.push_back({harness::format_number(kmh, 4), std::to_string(h.n), h.type, harness::format_number(h.frequency_Hz, 6), harness::format_number(half, 5),
                            harness::format_number(expected, 5), harness::format_number(100.0 * plain, 3), harness::format_number(coriolis, 5), harness::format_number(100.0 * corrected, 3)});
    }
    const std::string v = std::to_string(static_cast<int>(kmh));
    out.measure(run.prefix + "worst_n2plus_split_error_" + v + "kmh", worst_coriolis);
    out.measure(run.prefix + "worst_n0_wheel_shift_" + v + "kmh", worst_n0);
    out.measure(run.prefix + "torsion_1_shift_vs_centrifugal_" + v + "kmh", torsion_vs_centrifugal);
    out.report(run.prefix + "worst_n2plus_split_error_vs_n_Omega_" + v + "kmh", worst_plain, "-");
    out.report(run.prefix + "torsion_1_shift_" + v + "kmh", torsion_shift, "-");
    out.report(run.prefix + "first_axle_bending_split_" + v + "kmh_Hz", n1_split, "Hz");
  }
  out.add_table(std::move(table));
  out.note(section_label(run) + "coarse mesh (" + b.mesh.summary() + ").");
}

harness::Outcome gyroscopic_splitting(const harness::CaseContext& ctx) {
  harness::Outcome out;
  for (const SectionRun& run : with_light_section(ctx, coarse_options(ctx, "verification/wheelset/gyroscopic-splitting", 3000.0)))
    gyroscopic_splitting_checks(out, run, ctx.cache_dir);
  out.note("Eigenvalues of the homogeneous eq. (26), q'' + (2 Omega V + 2 P) q' + (Omega^2 (A - C) + 2 Omega S - B + D) q = 0, "
           "all modes below 3000 Hz, coarse mesh, curve R = 1000 m, cant 150 mm. Each eigenvector "
           "is assigned to its dominant meridian shape; a family (shapes of one n and type within 1 %, e.g. both wheels) "
           "splits into forward and backward waves. The plain kinematic value n Omega / 2 pi neglects the Coriolis coupling "
           "beta = 2 pi int rho a_r a_th r dA of the pair (Bryan's effect), small for the out-of-plane a-modes (about 3 %) but "
           "not for in-plane and mixed modes (up to 28 %): the check uses Omega |n + beta| / 2 pi. The first axle torsion "
           "mode (n = 0) softens by the Omega^2 (A - C) term of eq. (26), omega^2 - Omega^2 int rho |L Phi|^2 (1.7 % at "
           "150 km/h): a property of the linear Eulerian model (no centrifugal prestress), checked against that closed form; "
           "the n = 0 wheel modes are checked against a 1 % shift.");
  return out;
}

// 7. Energy conservation of the undamped, unforced elastic modes in a constant curve.
void energy_checks(harness::Outcome& out, const SectionRun& run, const std::filesystem::path& cache_dir) {
  const auto ws = WheelsetModel::build(run.options, cache_dir);
  const Eq26 e = ws.equations(paper_curve(150.0));
  std::vector<int> el;
  for (int i = 0; i < ws.mode_count(); ++i)
    if (!ws.basis().modes[i].rigid) el.push_back(i);
  const int n = static_cast<int>(el.size());
  const Eigen::MatrixXd K = e.stiffness()(el, el), G = e.gyroscopic()(el, el);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -K;
  A.bottomRightCorner(n, n) = -G;
  const double dt = 5e-5, duration = 1.0;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2 * n, 2 * n);
  const Eigen::MatrixXd step = (I - 0.5 * dt * A).partialPivLu().solve(I + 0.5 * dt * A);  // implicit midpoint
  Eigen::VectorXd x(2 * n);
  for (int i = 0; i < n; ++i) {
    x(i) = 1e-6;
    x(n + i) = 1e-6 * std::sqrt(e.D(el[i]));
  }
  const auto energy_of = [&](const Eigen::VectorXd& s) {
    return 0.5 * s.tail(n).squaredNorm() + 0.5 * s.head(n).dot(K * s.head(n));
  };
  const double e0 = energy_of(x);
  double worst = 0.0;
  harness::Series drift{"(E(t) - E(0)) / E(0)", {}, {}, harness::Series::Style::lines};
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 1; k <= steps; ++k) {
    x = step * x;
    const double rel = (energy_of(x) - e0) / e0;
    worst = std::max(worst, std::abs(rel));
    if (k % 200 == 0) {
      drift.x.push_back(k * dt);
      drift.y.push_back(rel);
    }
  }
  out.measure(run.prefix + "max_rel_energy_drift", worst);
  out.report(run.prefix + "elastic_modes", n, "-");
  out.report(run.prefix + "K_asymmetry", asymmetry(K, 1), "-");
  out.report(run.prefix + "gyroscopic_skew_residual", asymmetry(G, -1), "-");
  out.note(section_label(run) + "coarse mesh (" + ws.basis().mesh.summary() + ").");
  if (!run.prefix.empty()) return;  // the figure shows the configured wheelset
  harness::Figure fig{"energy_drift", "Quadratic form 1/2 q'^T q' + 1/2 q^T K q over 1 s, 150 km/h in the curve", "t (s)",
                      "relative change", harness::Figure::Axes::linear, {drift}, {}};
  out.add_figure(std::move(fig));
}

harness::Outcome energy(const harness::CaseContext& ctx) {
  harness::Outcome out;
  for (const SectionRun& run : with_light_section(ctx, coarse_options(ctx, "verification/wheelset/energy", 3000.0)))
    energy_checks(out, run, ctx.cache_dir);
  out.note("Implicit midpoint rule (a Gauss collocation method: it conserves every quadratic invariant of a linear system, "
           "so any drift beyond round-off comes from a non-symmetric K or a non-skew gyroscopic matrix), dt = 50 us, "
           "elastic modes below 3000 Hz, coarse mesh, R = 1000 m, cant 150 mm, 150 km/h; every mode started at q = 1e-6, "
           "q' = 1e-6 omega.");
  return out;
}

// 8. The rigid wheelset of Section 5: six rigid-body modes whose mass matrix is the rigid-body one.
void rigid_option_checks(harness::Outcome& out, const SectionRun& run, const std::filesystem::path& cache_dir) {
  const auto ws = WheelsetModel::build(run.options, cache_dir);
  const ModalBasis& b = ws.basis();
  const auto exact = ws.section().integrals(b.material.density_kg_per_m3);
  const FieldSet psi = rigid_motions(b.mesh, exact.centre_y_m);
  const Eigen::MatrixXd T = ModalIntegrator(b.mesh, b.material.density_kg_per_m3, mode_fields(b), psi).integrate({});
  const Eigen::MatrixXd M6 = T.transpose() * T;  // int rho psi^T psi through the modes
  const double ref[6] = {exact.mass_kg, exact.mass_kg, exact.mass_kg, exact.diametral_inertia_kg_m2,
                         exact.axial_inertia_kg_m2, exact.diametral_inertia_kg_m2};
  const char* names[6] = {"mass_x_kg", "mass_y_kg", "mass_z_kg", "inertia_x_kg_m2", "inertia_y_kg_m2", "inertia_z_kg_m2"};
  double off = 0.0;
  for (int i = 0; i < 6; ++i) {
    out.measure(run.prefix + names[i], M6(i, i), ref[i]);
    for (int j = 0; j < 6; ++j)
      if (i != j) off = std::max(off, std::abs(M6(i, j)) / std::sqrt(M6(i, i) * M6(j, j)));
  }
  out.measure(run.prefix + "max_offdiagonal_rel", off);
  const auto& t = ws.tensors();
  const Eigen::MatrixXd Im = t.mass[0] + t.mass[4] + t.mass[8];
  out.measure(run.prefix + "modal_mass_identity_residual", (Im - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff());
  out.report(run.prefix + "modes", ws.mode_count(), "-");
  out.report(run.prefix + "max_modal_stiffness_rad2_s2", t.omega2.cwiseAbs().maxCoeff(), "rad2/s2");
  out.note(section_label(run) + "default mesh (" + b.mesh.summary() + ").");
}

harness::Outcome rigid_option(const harness::CaseContext& ctx) {
  harness::Outcome out;
  WheelsetOptions o = configured_options(ctx, "verification/wheelset/rigid-option");
  o.rigid = true;
  for (const SectionRun& run : with_light_section(ctx, o)) rigid_option_checks(out, run, ctx.cache_dir);
  out.note("wheelset.model = \"rigid\": no eigensolution, the six exact rigid fields mass-orthonormalised; "
           "M6 = T^T T with T = int rho Phi^T psi for unit translations and rotations about the centre of mass.");
  return out;
}

}  // namespace

harness::CaseTable wheelset_cases() {
  return {
      {"verification/wheelset/mass-inertia", "Mass, centre of mass and inertia from the FE mass matrices against the exact polygon integrals", true, mass_inertia},
      {"verification/wheelset/table1-mass", "The shipped wheelset section's mass against Table 1 of the paper", true, table1_mass},
      {"verification/wheelset/rigid-modes", "Six rigid-body modes: near-zero eigenvalues, exact translations and rotations", true, rigid_modes},
      {"verification/wheelset/mesh-convergence", "First 30 elastic frequencies: default mesh against the mesh refined twice in each direction", false, mesh_convergence},
      {"verification/wheelset/cylinder", "Free-free cylinder: Timoshenko bending, Love axial and Saint-Venant torsion modes", true, cylinder, {}, cylinder_request},
      {"verification/wheelset/matrix-structure", "Eq. (26) matrices: skew V, P, R; symmetric A - C, S, B; signs; D = diag(omega^2)", true, matrix_structure},
      {"verification/wheelset/gyroscopic-splitting", "Eigenvalues of the homogeneous eq. (26) at 150 and 300 km/h: travelling-wave splitting", true, gyroscopic_splitting},
      {"verification/wheelset/energy", "Energy conservation of the undamped elastic modes over 1 s in a constant curve", true, energy},
      {"verification/wheelset/rigid-option", "Rigid wheelset option: the rigid-body mass and inertia exactly", true, rigid_option},
  };
}

}  // namespace railvv::verification
