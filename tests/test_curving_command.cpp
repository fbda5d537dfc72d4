// `railvv curving` end to end: a radius sweep of the paper's curve deck (its CSV's columns, rows
// and the leading wheelset's flange force growing as the curve tightens) and bad sweep arguments.
#define BOOST_TEST_MODULE curving_command
#include <boost/test/unit_test.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support.hpp"

namespace fs = std::filesystem;
using namespace railvv;

namespace {

constexpr char kModule[] = "curving_command";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

const std::string kColumns =
    "radius_m,curvature_1_per_m,speed_kmh,cant_m,wheelset,wheel,lateral_displacement_m,angle_of_attack_rad,vertical_N,"
    "lateral_N,longitudinal_N,longitudinal_creepage,lateral_creepage,spin_creepage_1_per_m,points_in_contact,"
    "largest_contact_angle_rad,y_over_q,nadal_limit,flange_climb,t_gamma_N,branch_jumps,status";

struct Run {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Run run_curving(const std::string& args, const std::string& name) {
  const fs::path log = test::scratch_dir(kModule) / (name + ".log");
  const std::string deck = (test::source_dir() / "validation/cases/paper-curve.toml").string();
  const int rc = std::system((test::railvv_binary() + " curving '" + deck + "' " + args + " >'" + log.string() + "' 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, s.str()};
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

// The radius sweep's CSV, run once for the suite: the header and the data rows, split.
struct RadiusSweep {
  Run run;
  std::string header;
  std::vector<std::vector<std::string>> rows;
  RadiusSweep() {
    const fs::path out = test::scratch_dir(kModule) / "radius";
    run = run_curving("--radius 3000:1000:3 --out '" + out.string() + "'", "radius");
    std::ifstream csv(out / "curving.csv");
    std::getline(csv, header);
    for (std::string line; std::getline(csv, line);) rows.push_back(split(line));
  }
  int column(const std::string& name) const {
    const std::vector<std::string> names = split(header);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return static_cast<int>(i);
    }
    BOOST_FAIL("no column " + name);
    return -1;
  }
};

const RadiusSweep& radius_sweep() {
  static const RadiusSweep s;
  return s;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(curving_command)

BOOST_AUTO_TEST_CASE(radius_sweep_writes_every_wheel_of_every_point) {
  const RadiusSweep& s = radius_sweep();
  BOOST_TEST_INFO(s.run.output);
  BOOST_TEST(s.run.exit_code == 0);
  BOOST_TEST(s.header == kColumns);
  BOOST_TEST(s.rows.size() == 3u * 8u);
  const int status = s.column("status");
  for (const auto& row : s.rows) BOOST_TEST(row.at(status) == "ok");
}

BOOST_AUTO_TEST_CASE(leading_outer_wheel_pushes_harder_as_the_curve_tightens) {
  const RadiusSweep& s = radius_sweep();
  BOOST_TEST_REQUIRE(s.run.exit_code == 0);
  const int radius = s.column("radius_m"), wheelset = s.column("wheelset"), wheel = s.column("wheel"),
            lateral = s.column("lateral_N");
  std::vector<std::pair<double, double>> by_radius;  // (radius, lateral force), in the CSV's order
  for (const auto& row : s.rows) {
    if (row.at(wheelset) == "1" && row.at(wheel) == "outer") by_radius.emplace_back(std::stod(row.at(radius)), std::stod(row.at(lateral)));
  }
  BOOST_TEST_REQUIRE(by_radius.size() == 3u);
  for (std::size_t k = 1; k < by_radius.size(); ++k) {
    BOOST_TEST_INFO("R " << by_radius[k - 1].first << " m: " << by_radius[k - 1].second << " N; R " << by_radius[k].first
                         << " m: " << by_radius[k].second << " N");
    BOOST_TEST(by_radius[k].first < by_radius[k - 1].first);
    BOOST_TEST(by_radius[k].second > by_radius[k - 1].second);
  }
}

BOOST_AUTO_TEST_CASE(malformed_radius_is_a_usage_error_naming_the_option) {
  const std::string out = (test::scratch_dir(kModule) / "malformed").string();
  for (const char* bad : {"3000:1000", "3000:x:3", "3000:1000:0", "-3000:1000:3", "3000:1000:2.5"}) {
    const Run r = run_curving(std::string("--radius='") + bad + "' --out '" + out + "'", "malformed");
    BOOST_TEST_INFO("--radius " << bad << ": " << r.output);
    BOOST_TEST(r.exit_code == 3);
    BOOST_TEST(r.output.find("--radius") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(radius_and_speed_together_are_a_usage_error) {
  const std::string out = (test::scratch_dir(kModule) / "both").string();
  const Run r = run_curving("--radius 3000:1000:3 --speed 100:200:3 --out '" + out + "'", "both");
  BOOST_TEST_INFO(r.output);
  BOOST_TEST(r.exit_code == 3);
  BOOST_TEST(r.output.find("--radius and --speed") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
