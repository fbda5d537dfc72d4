// The inputs in fuzz/findings/<target>/ that crashed, hung or slipped through a reader (found by
// fuzzing or in review of what the fuzz targets exercise), each replayed through its reader: it
// must now fail with the reader's own error naming the file, the line and what was expected.
// `./railvv fuzz` replays the same files as part of each target's corpus.
#define BOOST_TEST_MODULE fuzz_findings
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include "model/deck/deck.hpp"
#include "model/excitation/roughness_spectrum.hpp"
#include "model/geometry/profile_io.hpp"
#include "model/geometry/wheelset_section.hpp"
#include "model/track/rail_section.hpp"

using namespace railvv;
namespace fs = std::filesystem;

namespace {

fs::path finding(const std::string& target, const std::string& name) {
  return deck::source_dir() / "fuzz/findings" / target / name;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

// fast-cpp-csv-parser's own number parser read an empty cell as 0 and looped for ever on an
// exponent of -2^31 or below; the readers that used it now read text and parse it the project's way.
BOOST_AUTO_TEST_SUITE(fccp_numbers)

BOOST_AUTO_TEST_CASE(wheelset_section_exponent_of_min_int) {
  const fs::path f = finding("wheelset_section", "exponent-min-int.csv");
  const std::string m = test::error_of<geometry::SectionError>([&] { geometry::read_wheelset_section(f); });
  BOOST_TEST(contains(m, f.string() + ":4: column 'r_m': expected a finite number, got \"1e-2147483648\""), m);
}

BOOST_AUTO_TEST_CASE(wheelset_section_empty_cell) {
  const fs::path f = finding("wheelset_section", "empty-cell.csv");
  const std::string m = test::error_of<geometry::SectionError>([&] { geometry::read_wheelset_section(f); });
  BOOST_TEST(contains(m, f.string() + ":4: column 'r_m': expected a finite number, got \"\""), m);
}

BOOST_AUTO_TEST_CASE(rail_section_exponent_underflow) {
  const fs::path f = finding("rail_section", "exponent-underflow.csv");
  const std::string m = test::error_of<std::runtime_error>([&] { track::RailSection::load(f); });
  BOOST_TEST(contains(m, f.string() + ":9: value of 'area_m2': expected a finite number, got \"1e-99999999999\""), m);
}

BOOST_AUTO_TEST_CASE(rail_section_empty_cell) {
  const fs::path f = finding("rail_section", "empty-cell.csv");
  const std::string m = test::error_of<std::runtime_error>([&] { track::RailSection::load(f); });
  BOOST_TEST(contains(m, f.string() + ":21: value of 'gauge_point_below_top_m': expected a finite number, got \"\""), m);
}

BOOST_AUTO_TEST_CASE(roughness_profile_exponent_of_min_int) {
  const fs::path f = finding("roughness_profile", "exponent-min-int.csv");
  const std::string m = test::error_of<excitation::DataError>([&] { excitation::spectrum_of_profile(f, 0.00315, 0.4); });
  BOOST_TEST(contains(m, f.string() + ":3: column 'height_m': expected a finite number, got \"1e-2147483648\""), m);
}

BOOST_AUTO_TEST_CASE(roughness_profile_empty_cell) {
  const fs::path f = finding("roughness_profile", "empty-cell.csv");
  const std::string m = test::error_of<excitation::DataError>([&] { excitation::spectrum_of_profile(f, 0.00315, 0.4); });
  BOOST_TEST(contains(m, f.string() + ":3: column 'height_m': expected a finite number, got \"\""), m);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(profile_files)

// Found in review of make_profile: a stray point 100 km out, read as a rail (where it is the top of
// the head), made the grid of the fitted profile more cells than an int holds (undefined behaviour;
// below that, a grid too large for memory).
BOOST_AUTO_TEST_CASE(stray_far_point_is_an_error_naming_its_row) {
  const fs::path f = finding("profile_csv", "stray-far-point.csv");
  const std::string m = test::error_of<geometry::ProfileError>([&] { geometry::read_profile(f, geometry::ProfileKind::rail); });
  BOOST_TEST(contains(m, f.string() + ":185: the contact range (rows "), m);
  BOOST_TEST(contains(m, "expected at most 0.500000 m for a wheel or rail profile"), m);
}

// Found by fuzz_profile_prr: a cut point block with a point 2000 km out (the same grid overflow).
BOOST_AUTO_TEST_CASE(simpack_rail_far_point) {
  const fs::path f = finding("profile_prr", "far-point.prr");
  const std::string m = test::error_of<geometry::ProfileError>([&] { geometry::read_profile(f, geometry::ProfileKind::rail); });
  BOOST_TEST(contains(m, f.string() + ":175: the contact range (rows "), m);
  BOOST_TEST(contains(m, "expected at most 0.500000 m for a wheel or rail profile"), m);
}

// A SIMPACK header type outside int was converted to int unchecked (undefined behaviour).
BOOST_AUTO_TEST_CASE(simpack_header_type_outside_int) {
  const fs::path f = finding("profile_prw", "header-type-1e99.prw");
  const std::string m = test::error_of<geometry::ProfileError>([&] { geometry::read_profile(f, geometry::ProfileKind::wheel); });
  BOOST_TEST(contains(m, f.string() + ": header type = "), m);
  BOOST_TEST(contains(m, "expected 0 (rail profile) or 1 (wheel profile)"), m);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(band_spectrum_levels)

// Found in review of what fuzz_band_spectrum reads: a level of 1e308 dB gave an infinite rms,
// accepted without an error (no crash, so not a fuzzer finding).
BOOST_AUTO_TEST_CASE(level_without_a_finite_rms) {
  const fs::path f = finding("band_spectrum", "level-1e308-dB.csv");
  const std::string m = test::error_of<excitation::DataError>([&] { excitation::read_band_spectrum(f); });
  BOOST_TEST(contains(m, f.string() + ":3: column 'L_dB_re_1um': 1e308 dB re 1 um gives no finite rms"), m);
}

BOOST_AUTO_TEST_SUITE_END()
