#define BOOST_TEST_MODULE deck
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <fstream>

#include "model/deck/deck.hpp"

using namespace railvv;

namespace {

std::string error_of(const std::function<void()>& f) { return test::error_of<deck::DeckError>(f); }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

BOOST_AUTO_TEST_SUITE(deck_values)

BOOST_AUTO_TEST_CASE(defaults_and_values) {
  auto d = deck::Deck::parse("[track]\nsleepers = 70\npad_stiffness_N_per_m = 2e9\nrail = \"UIC60\"\n", "t.toml");
  auto t = d.root().table("track");
  BOOST_TEST(t.number("pad_stiffness_N_per_m", 1e9, deck::Range::positive("N/m")) == 2e9);
  BOOST_TEST(t.number("sleeper_spacing_m", 0.6, deck::Range::positive("m")) == 0.6);
  BOOST_TEST(t.integer("sleepers", 10, 2, 10000) == 70);
  BOOST_TEST(t.choice("rail", "UIC60", {"UIC60"}) == "UIC60");
  BOOST_CHECK_NO_THROW(t.finish());
  auto absent = d.root().table("wheelset");
  BOOST_TEST(absent.number("axle_load_N", 120e3, deck::Range::positive("N")) == 120e3);
  BOOST_CHECK_NO_THROW(absent.finish());
}

BOOST_AUTO_TEST_CASE(integer_accepted_as_number) {
  auto t = deck::Deck::parse("[run]\nspeed_kmh = 150\n", "t.toml").root().table("run");
  BOOST_TEST(t.number("speed_kmh", 0.0, deck::Range::positive("km/h")) == 150.0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(deck_errors)

BOOST_AUTO_TEST_CASE(unknown_key_names_line_and_valid_keys) {
  auto d = deck::Deck::parse("[track]\nsleepers = 70\n\npad_stifness_N_per_m = 1e9\n", "case.toml");
  auto t = d.root().table("track");
  t.integer("sleepers", 70, 2, 10000);
  t.number("pad_stiffness_N_per_m", 1e9, deck::Range::positive("N/m"));
  const auto m = error_of([&] { t.finish(); });
  BOOST_TEST(contains(m, "case.toml:4:"), m);
  BOOST_TEST(contains(m, "unknown key 'track.pad_stifness_N_per_m'"), m);
  BOOST_TEST(contains(m, "valid keys: pad_stiffness_N_per_m, sleepers"), m);
}

BOOST_AUTO_TEST_CASE(unknown_table_is_an_unknown_key) {
  auto d = deck::Deck::parse("[trak]\nsleepers = 70\n", "case.toml");
  auto root = d.root();
  root.table("track");
  const auto m = error_of([&] { root.finish(); });
  BOOST_TEST(contains(m, "case.toml:1:"), m);
  BOOST_TEST(contains(m, "unknown key 'trak'"), m);
}

BOOST_AUTO_TEST_CASE(wrong_type_names_key_and_expectation) {
  auto t = deck::Deck::parse("[track]\nsleeper_mass_kg = \"heavy\"\n", "case.toml").root().table("track");
  const auto m = error_of([&] { t.number("sleeper_mass_kg", 324.0, deck::Range::positive("kg")); });
  BOOST_TEST(contains(m, "case.toml:2:"), m);
  BOOST_TEST(contains(m, "'track.sleeper_mass_kg'"), m);
  BOOST_TEST(contains(m, "expected a number > 0 kg, got a string"), m);
}

BOOST_AUTO_TEST_CASE(negative_stiffness_is_out_of_range) {
  auto t = deck::Deck::parse("[track]\npad_stiffness_N_per_m = -1e9\n", "case.toml").root().table("track");
  const auto m = error_of([&] { t.number("pad_stiffness_N_per_m", 1e9, deck::Range::positive("N/m")); });
  BOOST_TEST(contains(m, "case.toml:2:"), m);
  BOOST_TEST(contains(m, "expected a number > 0 N/m, got -1e+09"), m);
}

BOOST_AUTO_TEST_CASE(bad_choice_lists_choices) {
  auto t = deck::Deck::parse("[wheelset]\nmodel = \"elastic\"\n", "case.toml").root().table("wheelset");
  const auto m = error_of([&] { t.choice("model", "flexible", {"flexible", "rigid"}); });
  BOOST_TEST(contains(m, "expected one of \"flexible\", \"rigid\", got \"elastic\""), m);
}

BOOST_AUTO_TEST_CASE(missing_files) {
  BOOST_TEST(contains(error_of([] { deck::Deck::load("/nonexistent/case.toml"); }),
                      "/nonexistent/case.toml: cannot open"));
  auto t = deck::Deck::parse("[wheelset]\nsection = \"no/such/section.csv\"\n", "/tmp/case.toml")
               .root()
               .table("wheelset");
  const auto m = error_of([&] { t.required_file("section"); });
  BOOST_TEST(contains(m, "/tmp/case.toml:2:"), m);
  BOOST_TEST(contains(m, "no such file \"no/such/section.csv\""), m);
}

BOOST_AUTO_TEST_CASE(invalid_toml_names_line) {
  const auto m = error_of([] { deck::Deck::parse("[track]\nsleepers = = 3\n", "case.toml"); });
  BOOST_TEST(contains(m, "case.toml:2:"), m);
  BOOST_TEST(contains(m, "not valid TOML"), m);
}

BOOST_AUTO_TEST_CASE(required_key_missing) {
  auto t = deck::Deck::parse("[boundary]\n", "case.toml").root().table("boundary");
  BOOST_TEST(contains(error_of([&] { t.required_number("lateral_N", deck::Range::any("N")); }),
                      "'boundary.lateral_N': required"));
}

BOOST_AUTO_TEST_SUITE_END()
