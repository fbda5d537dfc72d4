#define BOOST_TEST_MODULE deck
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <fstream>

#include "model/contact/contact_table.hpp"
#include "model/deck/builtin_data.hpp"
#include "model/deck/contact_deck.hpp"
#include "model/deck/deck.hpp"
#include "model/deck/excitation_deck.hpp"
#include "model/deck/track_deck.hpp"

using namespace railvv;

namespace {

constexpr char kModule[] = "deck";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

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

BOOST_AUTO_TEST_CASE(same_settings_compares_the_documents_overrides_applied) {
  // What a study point reads equals the deck as it is when its overrides set the file's own values.
  const std::string text = "[run]\nintegrator = \"fast\"\n[contact]\nfriction = 0.35\n";
  const deck::Deck plain = deck::Deck::parse(text, "a.toml");
  const deck::Override fast{"run.integrator", std::string("fast"), "test"};
  const deck::Override same{"contact.friction", 0.3 + (0.4 - 0.3) * 1 / 2, "test"};  // 0.35 exactly
  BOOST_TEST(plain.same_settings(deck::Deck::parse(text, "b.toml", {fast, same})));
  BOOST_TEST(!plain.same_settings(deck::Deck::parse(text, "a.toml", {{"contact.friction", 0.4, "test"}})));
  BOOST_TEST(!plain.same_settings(deck::Deck::parse(text, "a.toml", {{"contact.friction", 0.35000000000000003, "test"}})));
  BOOST_TEST(!plain.same_settings(deck::Deck::parse(text, "a.toml", {{"run.speed_kmh", 150.0, "test"}})));  // a key the file lacks
  BOOST_TEST(!plain.same_settings(deck::Deck::parse(text, "a.toml", {{"run.integrator", std::string("reference"), "test"}})));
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

// [receptance] rail reads a geometry::Side through the sides' one table of names (default outer,
// as docs/deck-reference.md#receptance gives it); a wrong name's message lists the table.
BOOST_AUTO_TEST_CASE(the_receptance_rail_is_a_side) {
  const auto rail = [](const std::string& text) { return deck::read_receptance(deck::Deck::parse(text, "r.toml").root()).rail; };
  BOOST_TEST((rail("[receptance]\n") == geometry::Side::outer));
  BOOST_TEST((rail("[receptance]\nrail = \"inner\"\n") == geometry::Side::inner));
  BOOST_TEST((rail("[receptance]\nrail = \"outer\"\n") == geometry::Side::outer));
  const auto m = error_of([&] { rail("[receptance]\nrail = \"left\"\n"); });
  BOOST_TEST(contains(m, "r.toml:2:"), m);
  BOOST_TEST(contains(m, "expected one of \"outer\", \"inner\", got \"left\""), m);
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

BOOST_AUTO_TEST_SUITE(builtin_data)

// A root that is not the repository's, so that a name resolved under any other root shows.
const std::filesystem::path kRoot = "/elsewhere/railvv-root";

BOOST_AUTO_TEST_CASE(built_in_names_resolve_under_the_decks_root) {
  const auto d = deck::Deck::parse("[excitation]\nkind = \"random\"\n", "d.toml", {}, kRoot);
  BOOST_TEST(d.root().data_root() == kRoot);
  const track::TrackOptions t = deck::read_track(d.root());
  BOOST_TEST(t.rail == "UIC60");
  BOOST_TEST(t.rail_file == kRoot / "references/rails/uic60_60E1.csv");
  BOOST_TEST(deck::read_contact_options(d.root()).kalker_table_file ==
             kRoot / "references/contact/kalker_creep_coefficients.csv");
  BOOST_TEST(deck::read_excitation(d.root()).spectrum_file ==
             kRoot / "references/excitation/iso3095_rail_roughness_limit.csv");
}

BOOST_AUTO_TEST_CASE(a_relative_file_not_beside_the_deck_resolves_under_its_root) {
  const std::filesystem::path root = test::scratch_dir(kModule) / "root";
  std::filesystem::create_directories(root / "rails");
  std::ofstream(root / "rails/mine.csv") << "key,value,unit,source\n";
  const auto d = deck::Deck::parse("[track]\nrail = \"rails/mine.csv\"\n", "/nowhere/d.toml", {}, root);
  BOOST_TEST(deck::read_track(d.root()).rail_file == root / "rails/mine.csv");
  const auto other = deck::Deck::parse("[track]\nrail = \"rails/mine.csv\"\n", "/nowhere/d.toml", {}, kRoot);
  const auto m = error_of([&] { deck::read_track(other.root()); });
  BOOST_TEST(contains(m, "'track.rail'"), m);
  BOOST_TEST(contains(m, "no such file \"rails/mine.csv\""), m);
}

BOOST_AUTO_TEST_CASE(the_model_opens_no_file_it_is_not_given) {
  // Without a deck the paths stay empty, and the model says which one is missing instead of
  // looking for the data itself.
  const std::string rail = test::error_of<std::invalid_argument>([] { track::TrackOptions{}.load_rail_section(); });
  BOOST_TEST(contains(rail, "track.rail"), rail);
  BOOST_TEST(contains(rail, "rail_file"), rail);
  const std::string kalker =
      test::error_of<std::invalid_argument>([] { contact::ContactTable::build(contact::ContactOptions{}); });
  BOOST_TEST(contains(kalker, "kalker_table_file"), kalker);
  const std::string unknown = test::error_of<std::invalid_argument>([] { deck::builtin_rail_file(kRoot, "UIC54"); });
  BOOST_TEST(contains(unknown, "\"UIC54\""), unknown);
  BOOST_TEST(contains(unknown, "\"UIC60\""), unknown);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(frequency_grid)

BOOST_AUTO_TEST_CASE(the_track_grid_may_start_at_zero_and_must_rise) {
  const auto grid = deck::read_receptance(
      deck::Deck::parse("[receptance]\nf_min_Hz = 0\nf_max_Hz = 500\npoints = 7\n", "r.toml").root());
  BOOST_TEST(grid.f_min_Hz == 0.0);
  BOOST_TEST(grid.f_max_Hz == 500.0);
  BOOST_TEST(grid.points == 7);
  const auto m = error_of([] {
    deck::read_receptance(deck::Deck::parse("[receptance]\nf_min_Hz = 600\nf_max_Hz = 500\n", "r.toml").root());
  });
  BOOST_TEST(contains(m, "r.toml:3:"), m);
  BOOST_TEST(contains(m, "'receptance.f_max_Hz'"), m);
  BOOST_TEST(contains(m, "must be greater than f_min_Hz (600"), m);
}

BOOST_AUTO_TEST_SUITE_END()
