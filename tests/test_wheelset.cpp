#define BOOST_TEST_MODULE wheelset
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <string>

#include "model/deck/wheelset_deck.hpp"
#include "model/geometry/wheelset_section.hpp"
#include "model/wheelset/fe_assembly.hpp"
#include "model/wheelset/harmonic_field.hpp"
#include "model/wheelset/wheelset_model.hpp"

using namespace railvv;
using namespace railvv::wheelset;

namespace {

const std::filesystem::path kRoot = deck::source_dir();
const std::filesystem::path kSection = kRoot / deck::kDefaultWheelsetSection;

constexpr char kModule[] = "wheelset";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

std::filesystem::path temp_dir() { return test::scratch_dir(kModule); }

std::filesystem::path write_csv(const std::string& name, const std::string& body) {
  const auto p = temp_dir() / name;
  std::ofstream(p) << "# test polygon\ny_m,r_m\n" << body;
  return p;
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Modes to 2500 Hz unless a test needs other.
WheelsetOptions coarse(double f_max = 2500.0) { return test::coarse_wheelset(f_max); }

const WheelsetModel& coarse_model() {
  static const WheelsetModel m = WheelsetModel::build(coarse());
  return m;
}

double asymmetry(const Eigen::MatrixXd& X, double sign) {
  return (X - sign * X.transpose()).norm() / X.norm();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(section)

BOOST_AUTO_TEST_CASE(shipped_wheelset_mass_within_half_percent_of_table_1) {
  const auto s = geometry::read_wheelset_section(kSection);
  const auto I = s.integrals(7850.0);
  BOOST_TEST(std::abs(I.mass_kg - 1375.0) / 1375.0 < 0.005);
  BOOST_TEST(std::abs(I.centre_y_m) < 1e-9);
  BOOST_TEST(s.outer_radius_at(0.75) == 0.46, boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(cylinder_integrals_are_exact) {
  const auto s = geometry::cylinder_section(0.1, 2.0);
  const auto I = s.integrals(1000.0);
  const double m = std::numbers::pi * 0.01 * 2.0 * 1000.0;
  BOOST_TEST(I.mass_kg == m, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(I.axial_inertia_kg_m2 == 0.5 * m * 0.01, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(I.diametral_inertia_kg_m2 == m * (3 * 0.01 + 4.0) / 12.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(open_polygon_names_file_and_row) {
  const auto p = write_csv("open.csv", "0,0\n1,0\n1,1\n0,1\n");
  const std::string e = error_of([&] { geometry::read_wheelset_section(p); });
  BOOST_TEST(contains(e, "open polygon"));
  BOOST_TEST(contains(e, p.string() + ":6"));
}

BOOST_AUTO_TEST_CASE(negative_radius_names_file_and_row) {
  const auto p = write_csv("negative.csv", "0,0\n1,0\n1,-0.1\n0,1\n0,0\n");
  const std::string e = error_of([&] { geometry::read_wheelset_section(p); });
  BOOST_TEST(contains(e, "r_m"));
  BOOST_TEST(contains(e, p.string() + ":5"));
}

BOOST_AUTO_TEST_CASE(self_intersecting_polygon_names_the_rows) {
  const auto p = write_csv("bowtie.csv", "0,0\n1,0\n0,1\n1,1\n0,0\n");
  const std::string e = error_of([&] { geometry::read_wheelset_section(p); });
  BOOST_TEST(contains(e, "self-intersecting"));
  BOOST_TEST(contains(e, p.string()));
  BOOST_TEST(contains(e, "row 4"));
}

BOOST_AUTO_TEST_CASE(missing_axis_segment_is_an_error) {
  const auto p = write_csv("floating.csv", "0,0.1\n1,0.1\n1,0.2\n0,0.2\n0,0.1\n");
  const std::string e = error_of([&] { geometry::read_wheelset_section(p); });
  BOOST_TEST(contains(e, "no axis segment"));
  BOOST_TEST(contains(e, p.string()));
}

BOOST_AUTO_TEST_CASE(clockwise_input_is_reoriented) {
  const auto p = write_csv("cw.csv", "0,0\n0,1\n1,1\n1,0\n0,0\n");
  const auto s = geometry::read_wheelset_section(p);
  BOOST_TEST(s.integrals(1.0).meridian_area_m2 == 1.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(mesh)

// Options far too fine once ran for hours (or ran out of memory); now they are refused at once,
// naming the keys to change.
BOOST_AUTO_TEST_CASE(a_mesh_far_too_fine_is_refused_naming_the_keys, *boost::unit_test::timeout(60)) {
  const auto s = geometry::read_wheelset_section(kSection);
  MeshOptions tiny_elements = coarse().mesh, tiny_corners = coarse().mesh;
  tiny_elements.element_size_m = 1e-7;
  tiny_corners.corner_refinement = 1e-9;
  for (const MeshOptions& o : {tiny_elements, tiny_corners}) {
    const std::string m = test::error_of<std::invalid_argument>([&] { mesh_section(s, o); });
    BOOST_TEST(contains(m, "finer than the mesher builds"), m);
    BOOST_TEST(contains(m, "wheelset.element_size_m"));
    BOOST_TEST(contains(m, "wheelset.corner_refinement"));
    BOOST_TEST(contains(m, s.source));
  }
}

BOOST_AUTO_TEST_CASE(mesh_covers_the_section_with_positive_triangles) {
  const auto s = geometry::read_wheelset_section(kSection);
  const auto m = mesh_section(s, coarse().mesh);
  double area = 0.0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector2d a = m.nodes[t[0]], b = m.nodes[t[1]], c = m.nodes[t[2]];
    const double A = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    BOOST_REQUIRE(A > 0.0);
    area += A;
    for (int i = 0; i < 3; ++i)  // straight-sided: mid-edge nodes at the midpoints
      BOOST_REQUIRE((m.nodes[t[3 + i]] - 0.5 * (m.nodes[t[i]] + m.nodes[t[(i + 1) % 3]])).norm() < 1e-12);
  }
  BOOST_TEST(area == s.integrals(1.0).meridian_area_m2, boost::test_tools::tolerance(1e-10));
  const auto fine = mesh_section(s, coarse().mesh.refined(1));
  BOOST_TEST(fine.triangles.size() > 2 * m.triangles.size());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(finite_elements)

BOOST_AUTO_TEST_CASE(rigid_fields_carry_no_strain_energy) {
  const auto s = geometry::read_wheelset_section(kSection);
  const auto m = mesh_section(s, coarse().mesh);
  for (int n : {0, 1}) {
    const auto h = harmonic_matrices(m, Material{}, n);
    const Eigen::MatrixXd R = rigid_fields(m, n);
    for (int j = 0; j < R.cols(); ++j) {
      const double energy = R.col(j).dot(h.K * R.col(j));
      const double scale = R.col(j).dot(h.M * R.col(j)) * std::pow(2 * std::numbers::pi * 100.0, 2);
      BOOST_TEST(std::abs(energy) < 1e-10 * scale);
    }
  }
}

BOOST_AUTO_TEST_CASE(cylinder_torsion_and_axial_frequencies) {
  const auto c = geometry::cylinder_section(0.05, 1.0);
  WheelsetOptions o = coarse();
  o.section.clear();  // the cylinder is given, not read
  o.mesh.element_size_m = 0.02;
  o.max_frequency_Hz = 3000.0;
  const auto ws = WheelsetModel::build(c, o);
  const double G = 210e9 / 2.6;
  const double f_torsion = 0.5 * std::sqrt(G / 7850.0);
  bool found = false;
  for (const auto& m : ws.basis().modes)
    if (m.n == 0 && std::abs(m.frequency_Hz - f_torsion) < 0.005 * f_torsion) found = true;
  BOOST_TEST(found);
}

BOOST_AUTO_TEST_CASE(cut_off_below_first_elastic_mode_names_the_key) {
  const std::string e = error_of([] { WheelsetModel::build(coarse(20.0)); });
  BOOST_TEST(contains(e, "wheelset.max_frequency_Hz"));
}

BOOST_AUTO_TEST_CASE(modes_are_mass_orthonormal_and_labelled) {
  const auto& ws = coarse_model();
  const auto& t = ws.tensors();
  const Eigen::MatrixXd I = t.mass[0] + t.mass[4] + t.mass[8];
  BOOST_TEST((I - Eigen::MatrixXd::Identity(I.rows(), I.cols())).cwiseAbs().maxCoeff() < 1e-9);
  BOOST_TEST(ws.basis().rigid_count() == 6);
  for (const auto& m : ws.basis().modes) BOOST_TEST(!m.type.empty());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(eulerian)

// The fast integrals (angular kernels x meridian Grams) against a brute-force 3D quadrature of the
// reconstructed fields: Dunavant points x 64 angles, Phi and L Phi from the element shape functions.
BOOST_AUTO_TEST_CASE(integrals_match_brute_force_3d_quadrature) {
  const auto& ws = coarse_model();
  const auto& b = ws.basis();
  const FieldSet f = mode_fields(b);
  Eigen::Matrix3d M;
  M << 0.3, -1.2, 0.5, 0.7, 0.1, -0.4, 2.0, 0.9, -0.6;
  const ModalIntegrator integ(b.mesh, b.material.density_kg_per_m3, f, f);
  const Eigen::MatrixXd fast = integ.integrate({M, Operator::L});
  const std::vector<int> pick = {0, 4, 6, 7, 12, 20, 21, 30};
  Eigen::MatrixXd slow = Eigen::MatrixXd::Zero(pick.size(), pick.size());
  const double l[7][3] = {{1. / 3, 1. / 3, 0.225},
                          {0.059715871789770, 0.470142064105115, 0.132394152788506},
                          {0.470142064105115, 0.059715871789770, 0.132394152788506},
                          {0.470142064105115, 0.470142064105115, 0.132394152788506},
                          {0.797426985353087, 0.101286507323456, 0.125939180544827},
                          {0.101286507323456, 0.797426985353087, 0.125939180544827},
                          {0.101286507323456, 0.101286507323456, 0.125939180544827}};
  const int nth = 64;
  for (const auto& t : b.mesh.triangles) {
    const Eigen::Vector2d A = b.mesh.nodes[t[0]], B = b.mesh.nodes[t[1]], C = b.mesh.nodes[t[2]];
    const double area = 0.5 * ((B - A).x() * (C - A).y() - (B - A).y() * (C - A).x());
    for (const auto& q : l) {
      const auto N = t6_shape(q[0], q[1]);
      const Eigen::Vector2d yr = q[0] * A + q[1] * B + (1 - q[0] - q[1]) * C;
      for (int k = 0; k < nth; ++k) {
        const double th = 2 * std::numbers::pi * k / nth;
        const double w = 7850.0 * yr.y() * area * q[2] * 2 * std::numbers::pi / nth;
        std::vector<Eigen::Vector3d> phi, Lphi;
        for (int i : pick) {
          Eigen::Vector3d a = Eigen::Vector3d::Zero();
          for (int p = 0; p < 6; ++p) a += N(p) * f.amplitude.col(f.column[i]).segment<3>(3 * t[p]);
          phi.push_back(angular_factor(f.n[i], f.s[i], th, 0) * a);
          Lphi.push_back(angular_factor(f.n[i], f.s[i], th, 1) * a);
        }
        for (std::size_t i = 0; i < pick.size(); ++i)
          for (std::size_t j = 0; j < pick.size(); ++j) slow(i, j) += w * phi[i].dot(M * Lphi[j]);
      }
    }
  }
  for (std::size_t i = 0; i < pick.size(); ++i)
    for (std::size_t j = 0; j < pick.size(); ++j)
      BOOST_TEST(std::abs(fast(pick[i], pick[j]) - slow(i, j)) < 1e-9 * (1.0 + std::abs(slow(i, j))));
}

// L Phi = dPhi/dtheta and sum_ij u~_i u~_j d2 Phi/du_i du_j = L^2 Phi + r dPhi/dr, by finite differences
// of the sampled 3D field.
BOOST_AUTO_TEST_CASE(convective_derivatives_match_finite_differences) {
  const auto& ws = coarse_model();
  const ModeSampler& s = ws.sampler();
  // at an element's centroid, so that the differences stay inside one (polynomial) element
  const auto& mesh = ws.basis().mesh;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& t : mesh.triangles) {
    c = (mesh.nodes[t[0]] + mesh.nodes[t[1]] + mesh.nodes[t[2]]) / 3.0;
    if (c.y() > 0.05) break;
  }
  const Eigen::Vector3d u = spatial_point(c.x(), c.y(), 0.7);
  const Eigen::Vector3d ut(u.z(), 0.0, -u.x());  // u~
  const double h = 2e-5;
  const auto p0 = s.at(u);
  const auto pp = s.at(u + h * ut / ut.norm()), pm = s.at(u - h * ut / ut.norm());
  const double r = std::hypot(u.x(), u.z());
  const double dth = 1e-5;
  const auto tp = s.at_meridian(u.y(), r, 0.7 + dth), tm = s.at_meridian(u.y(), r, 0.7 - dth);
  const Eigen::Matrix3Xd L_fd = (tp.phi - tm.phi) / (2 * dth);
  BOOST_TEST((L_fd - p0.L_phi).norm() < 1e-6 * p0.L_phi.norm());
  const Eigen::Matrix3Xd second = (pp.phi - 2 * p0.phi + pm.phi) / (h * h) * ut.squaredNorm();
  const auto rp = s.at_meridian(u.y(), r + h, 0.7), rm = s.at_meridian(u.y(), r - h, 0.7);
  const Eigen::Matrix3Xd L2 = (tp.L_phi - tm.L_phi) / (2 * dth);
  const Eigen::Matrix3Xd expected = L2 + r * (rp.phi - rm.phi) / (2 * h);
  BOOST_TEST((second - expected).norm() < 1e-4 * expected.norm());
}

BOOST_AUTO_TEST_CASE(eq26_matrix_properties) {
  const auto& ws = coarse_model();
  FrameMotion m = FrameMotion::steady_curve(150 / 3.6, 1000.0, std::asin(0.1), 0.46);
  m.angular_acceleration_rad_s2 << 0.01, -0.02, 0.03;
  const Eq26 e = ws.equations(m);
  BOOST_TEST(asymmetry(e.V, -1) < 1e-10);
  BOOST_TEST(asymmetry(e.P, -1) < 1e-10);
  BOOST_TEST(asymmetry(e.R, -1) < 1e-10);
  BOOST_TEST(asymmetry(e.A - e.C, 1) < 1e-10);
  BOOST_TEST(asymmetry(e.S, 1) < 1e-10);
  BOOST_TEST(asymmetry(e.B, 1) < 1e-10);
  BOOST_TEST(asymmetry(e.A, 1) > 1e-3);  // not symmetric on its own
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ac(e.A - e.C), bb(e.B);
  BOOST_TEST(ac.eigenvalues().maxCoeff() <= 1e-10 * ac.eigenvalues().cwiseAbs().maxCoeff());
  BOOST_TEST(bb.eigenvalues().minCoeff() >= -1e-10 * bb.eigenvalues().cwiseAbs().maxCoeff());
}

// The gyroscopic moment of the spinning wheelset yawing in a curve, I_axle Omega omega_z about X_T,
// is the rigid roll mode's share of -2 Omega U.
BOOST_AUTO_TEST_CASE(gyroscopic_moment_of_the_rigid_wheelset) {
  WheelsetOptions o = coarse();
  o.rigid = true;
  const auto ws = WheelsetModel::build(o);
  BOOST_REQUIRE(ws.mode_count() == 6);
  FrameMotion m;
  m.spin_rad_s = 90.0;
  m.angular_velocity_rad_s << 0.0, 0.0, 0.04;
  const Eq26 e = ws.equations(m);
  const auto I = ws.section().integrals(7850.0);
  const Eigen::VectorXd f = -2.0 * m.spin_rad_s * e.U;
  int roll = -1;
  for (int i = 0; i < ws.mode_count(); ++i) {
    const auto& md = ws.basis().modes[i];
    if (md.n == 1 && md.s == 0 && ws.basis().shapes[md.shape].amplitude.segment<3>(0).norm() > 0 &&
        std::abs(ws.tensors().translation(i, 2)) < 1e-9)
      roll = i;
  }
  BOOST_REQUIRE(roll >= 0);
  const double expected = I.axial_inertia_kg_m2 * 90.0 * 0.04 / std::sqrt(I.diametral_inertia_kg_m2);
  BOOST_TEST(std::abs(f(roll)) == expected, boost::test_tools::tolerance(1e-8));
}

BOOST_AUTO_TEST_CASE(steady_curve_frame_motion) {
  // At the balanced speed, tan(cant) = V^2 / (R g), the net lateral acceleration in the frame vanishes.
  const double R = 1000.0, cant = 0.1, V = std::sqrt(R * 9.81 * std::tan(cant));
  const FrameMotion m = FrameMotion::steady_curve(V, R, cant, 0.46);
  BOOST_TEST(std::abs((m.origin_acceleration_m_s2 - m.gravity_m_s2).y()) < 1e-12);
  BOOST_TEST(m.angular_velocity_rad_s.norm() == V / R, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(m.origin_acceleration_m_s2.y() < 0.0);  // the centre of the curve is at -Y_T
  BOOST_TEST(m.spin_rad_s == V / 0.46, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(surface_table_interpolates_the_sampler) {
  const auto& ws = coarse_model();
  const auto table = ws.surface_table(geometry::Side::outer);
  Eigen::Matrix3Xd phi(3, ws.mode_count()), L_phi(3, ws.mode_count());
  table.evaluate(0.75, phi, L_phi);
  const auto p = ws.sampler().at_meridian(0.75, ws.section().outer_radius_at(0.75), std::numbers::pi);
  BOOST_TEST((phi - p.phi).norm() < 1e-9 * p.phi.norm());
  BOOST_TEST((L_phi - p.L_phi).norm() < 1e-9 * p.L_phi.norm());
  BOOST_CHECK_THROW(table.evaluate(0.9, phi, L_phi), std::out_of_range);
  BOOST_TEST(table.y_from() == 0.680, boost::test_tools::tolerance(2e-4));  // flange back
  BOOST_TEST(table.y_to() == 0.815, boost::test_tools::tolerance(2e-4));    // field-side rim face
  const auto inner = ws.surface_table(geometry::Side::inner);
  BOOST_TEST(inner.y_from() == -0.815, boost::test_tools::tolerance(2e-4));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(cache)

BOOST_AUTO_TEST_CASE(second_build_loads_and_corrupt_file_is_recomputed) {
  const auto dir = temp_dir() / "cache";
  std::filesystem::remove_all(dir);
  WheelsetOptions o = coarse(800.0);
  const auto a = WheelsetModel::build(o, dir);
  BOOST_TEST(!a.loaded_from_cache());
  const auto b = WheelsetModel::build(o, dir);
  BOOST_TEST(b.loaded_from_cache());
  BOOST_TEST(b.mode_count() == a.mode_count());
  BOOST_TEST((b.tensors().convective2 - a.tensors().convective2).norm() == 0.0);
  {
    std::fstream f(a.cache_file(), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f << "garbage";
  }
  std::string warning;
  const auto c = WheelsetModel::build(o, dir, [&](const std::string& w) { warning = w; });
  BOOST_TEST(!c.loaded_from_cache());
  BOOST_TEST(contains(warning, "recomputing"));
  BOOST_TEST(c.mode_count() == a.mode_count());
  o.material.youngs_modulus_Pa *= 1.01;
  BOOST_TEST(cache_key(a.section(), o) != cache_key(a.section(), coarse(800.0)));
}

// Each kind of damage is found, reported in one line naming the file and what is wrong, and the
// entry rebuilt to the same bytes.
BOOST_AUTO_TEST_CASE(a_damaged_entry_is_reported_in_one_line_and_rebuilt) {
  const auto dir = temp_dir() / "damaged";
  std::filesystem::remove_all(dir);
  const WheelsetOptions o = coarse(800.0);
  const auto a = WheelsetModel::build(o, dir);
  const std::string whole = slurp(a.cache_file());
  BOOST_REQUIRE(whole.size() > 1000u);
  struct Damage {
    const char* what;
    std::function<void(std::string&)> apply;
    const char* reported;
  };
  const std::vector<Damage> damages = {
      {"truncated", [](std::string& b) { b.resize(b.size() / 2); }, "payload bytes, the header says"},
      {"shorter than its header", [](std::string& b) { b.resize(20); }, "20 bytes, shorter than the header"},
      {"one payload byte flipped", [](std::string& b) { b[b.size() - 100] ^= 0x01; }, "payload hash mismatch"},
      {"another format version", [](std::string& b) { b[7] = '0'; }, "format version 00, this build reads 01"},
      {"not a cache file", [](std::string& b) { b[0] = 'X'; }, "not a wheelset cache file"},
      {"another entry's key", [](std::string& b) { b[8] ^= 0x01; }, "key mismatch"},
  };
  for (const Damage& d : damages) {
    BOOST_TEST_CONTEXT(d.what) {
      std::string bytes = whole;
      d.apply(bytes);
      std::ofstream(a.cache_file(), std::ios::binary | std::ios::trunc) << bytes;
      std::vector<std::string> warnings;
      const auto b = WheelsetModel::build(o, dir, [&](const std::string& w) { warnings.push_back(w); });
      BOOST_TEST(!b.loaded_from_cache());
      BOOST_REQUIRE(warnings.size() == 1u);
      BOOST_TEST(contains(warnings[0], a.cache_file().string() + " is unreadable"), warnings[0]);
      BOOST_TEST(contains(warnings[0], d.reported), warnings[0]);
      BOOST_TEST(!contains(warnings[0], "\n"));
      BOOST_TEST(b.mode_count() == a.mode_count());
      BOOST_TEST((slurp(a.cache_file()) == whole));
    }
  }
  BOOST_TEST(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);
}

// Bit for bit: same size and the same bytes (so -0 differs from +0, as a reported value would).
template <typename A, typename B>
bool same_bits(const A& a, const B& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// What a run that reads the cache reports must be what the run that wrote it reported: every
// value the model gives (the solver's rigid frequencies that rigid-modes reports included).
BOOST_AUTO_TEST_CASE(a_model_read_from_the_cache_is_the_computed_one_bit_for_bit) {
  const auto dir = temp_dir() / "bit-for-bit";
  std::filesystem::remove_all(dir);
  const WheelsetOptions o = coarse(800.0);
  const auto computed = WheelsetModel::build(o, dir);
  const auto read = WheelsetModel::build(o, dir);
  BOOST_REQUIRE(!computed.loaded_from_cache());
  BOOST_REQUIRE(read.loaded_from_cache());
  const ModalBasis &a = computed.basis(), &b = read.basis();
  BOOST_TEST((a.mesh.nodes == b.mesh.nodes));
  BOOST_TEST((a.mesh.triangles == b.mesh.triangles));
  BOOST_TEST(a.mesh.corner_nodes == b.mesh.corner_nodes);
  BOOST_TEST(same_bits(a.material.youngs_modulus_Pa, b.material.youngs_modulus_Pa));
  BOOST_TEST(same_bits(a.material.poisson_ratio, b.material.poisson_ratio));
  BOOST_TEST(same_bits(a.material.density_kg_per_m3, b.material.density_kg_per_m3));
  BOOST_TEST(a.highest_harmonic == b.highest_harmonic);
  BOOST_REQUIRE(a.shapes.size() == b.shapes.size());
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    BOOST_TEST_CONTEXT("shape " << i) {
      BOOST_TEST(a.shapes[i].n == b.shapes[i].n);
      BOOST_TEST(a.shapes[i].rigid == b.shapes[i].rigid);
      BOOST_TEST(a.shapes[i].type == b.shapes[i].type);
      BOOST_TEST(same_bits(a.shapes[i].frequency_Hz, b.shapes[i].frequency_Hz));
      BOOST_TEST(same_bits(a.shapes[i].solver_frequency_Hz, b.shapes[i].solver_frequency_Hz));
      BOOST_TEST(same_bits(a.shapes[i].amplitude, b.shapes[i].amplitude));
    }
  }
  BOOST_REQUIRE(a.modes.size() == b.modes.size());
  for (std::size_t i = 0; i < a.modes.size(); ++i) {
    BOOST_TEST_CONTEXT("mode " << i) {
      BOOST_TEST(a.modes[i].shape == b.modes[i].shape);
      BOOST_TEST(a.modes[i].n == b.modes[i].n);
      BOOST_TEST(a.modes[i].s == b.modes[i].s);
      BOOST_TEST(a.modes[i].type == b.modes[i].type);
      BOOST_TEST(a.modes[i].rigid == b.modes[i].rigid);
      BOOST_TEST(same_bits(a.modes[i].frequency_Hz, b.modes[i].frequency_Hz));
    }
  }
  BOOST_TEST(same_bits(a.first_elastic_Hz(), b.first_elastic_Hz()));
  const EulerianTensors &ta = computed.tensors(), &tb = read.tensors();
  for (std::size_t k = 0; k < 9; ++k) {
    BOOST_TEST(same_bits(ta.mass[k], tb.mass[k]), "mass " << k);
    BOOST_TEST(same_bits(ta.convective[k], tb.convective[k]), "convective " << k);
    BOOST_TEST(same_bits(ta.position[k], tb.position[k]), "position " << k);
  }
  BOOST_TEST(same_bits(ta.convective2, tb.convective2));
  BOOST_TEST(same_bits(ta.radial, tb.radial));
  BOOST_TEST(same_bits(ta.translation, tb.translation));
  BOOST_TEST(same_bits(ta.omega2, tb.omega2));
  BOOST_TEST(same_bits(computed.modal_damping_coefficients(), read.modal_damping_coefficients()));
  const auto pa = computed.sampler().axle_box(o.axle_box_y_m), pb = read.sampler().axle_box(o.axle_box_y_m);
  BOOST_TEST(same_bits(pa.phi, pb.phi));
}

// Every field of the options changed in turn: the key changes, or the field is one that
// kOptionsOutsideCacheKey lists as not changing the modes, never both. The structured binding
// must name every field, so that a field added to the options does not compile here either.
BOOST_AUTO_TEST_CASE(the_key_changes_with_every_option_the_modes_depend_on) {
  const WheelsetOptions base = coarse(800.0);
  const auto section = geometry::read_wheelset_section(base.section);
  const std::uint64_t key = cache_key(section, base);
  WheelsetOptions o = base;
  std::set<std::string> changed;
  const auto change = [&](const std::string& field, auto& value, auto other) {
    BOOST_TEST_CONTEXT(field) {
      const auto kept = value;
      value = other;
      const bool outside = std::any_of(kOptionsOutsideCacheKey.begin(), kOptionsOutsideCacheKey.end(),
                                       [&](const OptionOutsideCacheKey& f) { return f.field == field; });
      BOOST_TEST((cache_key(section, o) != key) != outside);
      value = kept;
      changed.insert(field);
    }
  };
  auto& [rigid, section_file, max_frequency_Hz, modal_damping, nominal_radius_m, axle_load_N, axle_box_y_m,
         rolling_circle_y_m, contact_shape, material, mesh] = o;
  auto& [youngs_modulus_Pa, poisson_ratio, density_kg_per_m3] = material;
  auto& [element_size_m, elements_across_thickness, grading, corner_refinement] = mesh;
  change("rigid", rigid, true);
  change("section", section_file, kRoot / deck::kLightWheelsetSection);
  change("max_frequency_Hz", max_frequency_Hz, 900.0);
  change("modal_damping", modal_damping, 2e-3);
  change("nominal_radius_m", nominal_radius_m, 0.43);
  change("axle_load_N", axle_load_N, 100e3);
  change("axle_box_y_m", axle_box_y_m, 1.1);
  change("rolling_circle_y_m", rolling_circle_y_m, 0.76);
  change("contact_shape", contact_shape, ContactShape::patch);
  change("material.youngs_modulus_Pa", youngs_modulus_Pa, 1.01 * youngs_modulus_Pa);
  change("material.poisson_ratio", poisson_ratio, 0.29);
  change("material.density_kg_per_m3", density_kg_per_m3, 7800.0);
  change("mesh.element_size_m", element_size_m, 0.04);
  change("mesh.elements_across_thickness", elements_across_thickness, 2.0);
  change("mesh.grading", grading, 0.3);
  change("mesh.corner_refinement", corner_refinement, 0.4);
  BOOST_TEST(changed.size() == 16u);  // each field once
  for (const auto& f : kOptionsOutsideCacheKey) BOOST_TEST(changed.count(std::string(f.field)) == 1u, f.field);
  // What the key hashes in place of the section's path: its vertices.
  BOOST_TEST(cache_key(geometry::read_wheelset_section(kRoot / deck::kLightWheelsetSection), base) != key);
  // A rigid model has no cut-off.
  WheelsetOptions stiff = base, stiff_higher = base;
  stiff.rigid = stiff_higher.rigid = true;
  stiff_higher.max_frequency_Hz = 900.0;
  BOOST_TEST(cache_key(section, stiff) == cache_key(section, stiff_higher));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(command)

BOOST_AUTO_TEST_CASE(modes_command_writes_the_table_and_rejects_a_low_cut_off) {
  const auto dir = temp_dir();
  const auto deck = dir / "modes.toml";
  std::ofstream(deck) << "[wheelset]\nmax_frequency_Hz = 600.0\nelement_size_m = 0.05\nelements_across_thickness = 1.5\n"
                         "corner_refinement = 0.5\n";
  const auto csv = dir / "modes.csv", vtk = dir / "modes.vtk", log = dir / "modes.log";
  const std::string run = railvv::test::railvv_binary() + " modes " + deck.string() + " --out " + csv.string() +
                          " --cache '' --vtk " + vtk.string() + " --vtk-modes 3 > " + log.string() + " 2>&1";
  BOOST_REQUIRE(std::system(run.c_str()) == 0);
  std::ifstream in(csv);
  std::string header, first, seventh;
  std::getline(in, header);
  std::getline(in, first);
  for (int i = 0; i < 6; ++i) std::getline(in, seventh);
  BOOST_TEST(header == "mode,f_Hz,n,type");
  BOOST_TEST(first == "1,0,0,rigid");
  BOOST_TEST(contains(seventh, ",0,torsion"));
  BOOST_TEST(std::filesystem::file_size(vtk) > 1000u);
  std::ofstream(deck) << "[wheelset]\nmax_frequency_Hz = 20.0\nelement_size_m = 0.05\n";
  const std::string bad = railvv::test::railvv_binary() + " modes " + deck.string() + " --out " + csv.string() +
                          " --cache '' > " + log.string() + " 2>&1";
  const int rc = std::system(bad.c_str());
  BOOST_TEST(WEXITSTATUS(rc) == 2);
  std::ifstream l(log);
  const std::string message((std::istreambuf_iterator<char>(l)), std::istreambuf_iterator<char>());
  BOOST_TEST(contains(message, "modes.toml"));
  BOOST_TEST(contains(message, "wheelset.max_frequency_Hz"));
}

// A cut-off far above what the mesh resolves once reached Spectra ("nev must satisfy 1 <= nev <=
// n - 1"); now the message names the deck and key, what the mesh allows and the remedies.
BOOST_AUTO_TEST_CASE(a_cut_off_beyond_the_mesh_names_the_key_and_what_the_mesh_allows) {
  const auto dir = temp_dir();
  const auto deck = dir / "beyond.toml", log = dir / "beyond.log";
  std::ofstream(deck) << "[wheelset]\nmax_frequency_Hz = 1e7\nelement_size_m = 0.05\nelements_across_thickness = 1.5\n"
                         "corner_refinement = 0.5\n";
  test::Process run({"modes", deck.string(), "--out", (dir / "beyond.csv").string(), "--cache", ""}, log);
  BOOST_TEST(run.exit_code() == 2);
  const std::string message = slurp(log);
  BOOST_TEST(contains(message, "beyond.toml: wheelset.max_frequency_Hz = 1e+07 Hz"), message);
  BOOST_TEST(contains(message, "degrees of freedom"));
  BOOST_TEST(contains(message, "this mesh reaches at about"));
  BOOST_TEST(contains(message, "lower wheelset.max_frequency_Hz"));
  BOOST_TEST(contains(message, "wheelset.element_size_m"));
  BOOST_TEST(!contains(message, "nev"));
  BOOST_TEST(!std::filesystem::exists(dir / "beyond.csv"));
}

// Two processes build the same entry at once into an empty cache folder, while this one looks at
// the entry whenever it exists: it is always whole (as long as its header says), both runs agree,
// neither warns, no temporary is left, and a third run loads it.
BOOST_AUTO_TEST_CASE(two_processes_building_one_entry_never_see_it_torn) {
  const auto dir = temp_dir() / "concurrent";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto deck = dir / "modes.toml", cache = dir / "cache";
  std::ofstream(deck) << "[wheelset]\nmax_frequency_Hz = 1500.0\nelement_size_m = 0.05\nelements_across_thickness = 1.5\n"
                         "corner_refinement = 0.5\n";
  const auto modes = [&](const std::string& name) {
    return std::vector<std::string>{"modes", deck.string(), "--out", (dir / (name + ".csv")).string(), "--cache",
                                    cache.string()};
  };
  int whole_reads = 0, torn_reads = 0;
  {
    test::Process first(modes("first"), dir / "first.log"), second(modes("second"), dir / "second.log");
    while (first.running() || second.running()) {
      std::error_code ec;
      for (const auto& e : std::filesystem::directory_iterator(cache, ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("wheelset-", 0) != 0) continue;  // a temporary: ".wheelset-...tmp"
        // The header (magic, key, payload length, hash) and the length of the file as opened now:
        // cheap, so that the polling is fine enough to see a write in progress.
        std::ifstream in(e.path(), std::ios::binary);
        char header[32];
        std::uint64_t payload = 0;
        const bool has_header = static_cast<bool>(in.read(header, sizeof header));
        if (has_header) std::memcpy(&payload, header + 16, sizeof payload);
        in.clear();
        in.seekg(0, std::ios::end);
        const auto length = static_cast<std::uint64_t>(in.tellg());
        (has_header && length == sizeof header + payload ? whole_reads : torn_reads) += 1;
      }
    }
    BOOST_TEST(first.exit_code() == 0, slurp(dir / "first.log"));
    BOOST_TEST(second.exit_code() == 0, slurp(dir / "second.log"));
  }
  BOOST_TEST_MESSAGE(whole_reads << " looks at the entry while it was built, " << torn_reads << " torn");
  BOOST_TEST(torn_reads == 0);
  BOOST_TEST(slurp(dir / "first.csv") == slurp(dir / "second.csv"));
  for (const char* log : {"first.log", "second.log"}) BOOST_TEST(!contains(slurp(dir / log), "warning"), log);
  std::vector<std::string> entries;
  for (const auto& e : std::filesystem::directory_iterator(cache)) entries.push_back(e.path().filename().string());
  BOOST_REQUIRE(entries.size() == 1u);
  BOOST_TEST((entries[0].rfind("wheelset-", 0) == 0 && entries[0].size() > 4 &&
              entries[0].substr(entries[0].size() - 4) == ".bin"), entries[0]);
  test::Process third(modes("third"), dir / "third.log");
  BOOST_TEST(third.exit_code() == 0);
  BOOST_TEST(contains(slurp(dir / "third.log"), "(from cache"));
  BOOST_TEST(slurp(dir / "third.csv") == slurp(dir / "first.csv"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(deck_keys)

BOOST_AUTO_TEST_CASE(defaults) {
  const auto d = deck::Deck::parse("[wheelset]\n", "defaults.toml");
  const auto o = deck::read_wheelset_options(d.root());
  BOOST_TEST(!o.rigid);
  BOOST_TEST(o.max_frequency_Hz == 4300.0);
  BOOST_TEST(o.material.youngs_modulus_Pa == 210e9);
  BOOST_TEST(o.material.poisson_ratio == 0.3);
  BOOST_TEST(o.material.density_kg_per_m3 == 7850.0);
  BOOST_TEST(std::filesystem::exists(o.section));
}

BOOST_AUTO_TEST_CASE(rigid_model_and_mesh_density) {
  const auto d = deck::Deck::parse("[wheelset]\nmodel = \"rigid\"\nelement_size_m = 0.04\n", "r.toml");
  const auto o = deck::read_wheelset_options(d.root());
  BOOST_TEST(o.rigid);
  BOOST_TEST(o.mesh.element_size_m == 0.04);
}

BOOST_AUTO_TEST_CASE(unknown_key_wrong_value_and_missing_file) {
  const auto unknown = error_of([] {
    deck::read_wheelset_options(deck::Deck::parse("[wheelset]\nmax_frequency = 3\n", "u.toml").root());
  });
  BOOST_TEST(contains(unknown, "u.toml"));
  BOOST_TEST(contains(unknown, "max_frequency"));
  const auto nu = error_of([] {
    deck::read_wheelset_options(deck::Deck::parse("[wheelset]\npoisson_ratio = 0.5\n", "nu.toml").root());
  });
  BOOST_TEST(contains(nu, "poisson_ratio"));
  const auto kind = error_of([] {
    deck::read_wheelset_options(deck::Deck::parse("[wheelset]\nmodel = \"beam\"\n", "k.toml").root());
  });
  BOOST_TEST(contains(kind, "model"));
  const auto file = error_of([] {
    deck::read_wheelset_options(deck::Deck::parse("[wheelset]\nsection = \"nope.csv\"\n", "f.toml").root());
  });
  BOOST_TEST(contains(file, "section"));
  BOOST_TEST(contains(file, "\"trailer_920_light\""), file);
}

BOOST_AUTO_TEST_CASE(builtin_section_names) {
  const auto read = [](const std::string& name) {
    return deck::read_wheelset_options(deck::Deck::parse("[wheelset]\nsection = \"" + name + "\"\n", "b.toml").root());
  };
  const auto reference = read("trailer_920"), light = read("trailer_920_light");
  BOOST_TEST(std::filesystem::equivalent(reference.section, kRoot / deck::kDefaultWheelsetSection));
  BOOST_TEST(std::filesystem::equivalent(light.section, kRoot / deck::kLightWheelsetSection));
  // Both weigh Table 1's 1375 kg; the light one's web is thinner, so less of it sits in the wheels.
  const auto m_ref = geometry::read_wheelset_section(reference.section).integrals(7850.0);
  const auto m_light = geometry::read_wheelset_section(light.section).integrals(7850.0);
  BOOST_TEST(std::abs(m_light.mass_kg - 1375.0) < 0.05);
  BOOST_TEST(m_light.axial_inertia_kg_m2 < m_ref.axial_inertia_kg_m2);
}

BOOST_AUTO_TEST_SUITE_END()
