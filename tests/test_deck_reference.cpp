// docs/deck-reference.md against the deck readers: every key the readers accept is documented with
// the default they take, and every documented key is accepted. The readers say what they accept:
// each deck records the keys its tables were asked for, with their defaults (deck::KeyRecord), and
// the test reads an empty deck of each kind, asked to record them. The reference's key tables are those whose header
// starts "| `[table]` key |" (or "| `[table]` key with `k = "v"` |" for the keys a setting selects:
// read from a deck holding just that setting); their rows hold one `key` and its default as the
// reader prints it (numbers bare, strings and enums in backticks: `"UIC60"`; "absent" for a key
// without a default).
#define BOOST_TEST_MODULE deck_reference
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "model/deck/calibration_deck.hpp"
#include "model/deck/deck.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/deck/track_deck.hpp"

using namespace railvv;

namespace {

// A documented key: its table's qualifier ("" or `k = "v"`), the default cell, the line.
struct DocumentedKey {
  std::string qualifier;
  std::string key;  // dotted
  std::string default_text;
  int line = 0;
};

std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  bool in_code = false;
  for (std::size_t i = 1; i < row.size(); ++i) {  // past the leading '|'
    const char c = row[i];
    if (c == '`') in_code = !in_code;
    if (c == '|' && !in_code) {
      const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
      cell.clear();
    } else {
      cell += c;
    }
  }
  return cells;
}

std::string without_backticks(const std::string& cell) {
  if (cell.size() >= 2 && cell.front() == '`' && cell.back() == '`') return cell.substr(1, cell.size() - 2);
  return cell;
}

// Every key table of the reference; a row that is not one `key` fails the test.
std::vector<DocumentedKey> documented_keys(const std::filesystem::path& file) {
  std::ifstream in(file);
  BOOST_REQUIRE_MESSAGE(in, "cannot open " << file);
  static const std::regex header(R"(^\| `\[([a-z0-9_.]+)\]` key(?: with `([a-z_]+ = "[a-z_]+")`)? \|.*)");
  static const std::regex key_cell(R"(^`([A-Za-z0-9_]+)`$)");
  std::vector<DocumentedKey> keys;
  std::string line, table, qualifier;
  bool in_table = false;
  for (int n = 1; std::getline(in, line); ++n) {
    std::smatch m;
    if (std::regex_match(line, m, header)) {
      table = m[1];
      qualifier = m[2];
      in_table = true;
      std::getline(in, line);  // |---|---|
      ++n;
      continue;
    }
    if (line.rfind("|", 0) != 0) {
      in_table = false;
      continue;
    }
    if (!in_table) continue;
    const std::vector<std::string> cells = cells_of(line);
    BOOST_TEST_REQUIRE(cells.size() >= 3, file.filename().string() << ":" << n << ": a key row has key | unit | default | ...");
    std::smatch k;
    BOOST_TEST(std::regex_match(cells[0], k, key_cell),
               file.filename().string() << ":" << n << ": the key cell holds one `key`, got " << cells[0]);
    if (k.empty()) continue;
    keys.push_back({qualifier, table + "." + k[1].str(), without_backticks(cells[2]), n});
  }
  return keys;
}

// The keys read from the deck `text` by the readers of a run deck: [run], [curve], [wheelset], ...,
// [receptance] of either structure, and [boundary.targets] (read by `railvv calibrate boundary`).
deck::KeyRecord run_deck_keys(const std::string& text) {
  deck::Deck d = deck::Deck::parse(text, "run.toml", {}, test::source_dir());
  d.record_keys();
  deck::read_scenario(d);
  deck::read_boundary_targets(d.root());
  return d.keys_read();
}

// The keys of a calibration deck (`railvv calibrate track`).
deck::KeyRecord calibration_deck_keys() {
  deck::Deck d = deck::Deck::parse("", "calibration.toml", {}, test::source_dir());
  d.record_keys();
  deck::read_calibration(d.root(), deck::read_model_inputs(d.root()).track);
  return d.keys_read();
}

// One record of several decks; a key two readers default differently fails the test.
deck::KeyRecord merged(const std::vector<deck::KeyRecord>& records) {
  deck::KeyRecord all;
  for (const deck::KeyRecord& r : records) {
    for (const auto& [key, text] : r) {
      const auto [it, inserted] = all.emplace(key, text);
      BOOST_TEST((inserted || it->second == text), key << ": read with defaults " << it->second << " and " << text);
    }
  }
  return all;
}

// Holds the documented keys of one qualifier to the record: `prefix` limits both sides to the
// qualified table's keys, `skip` is the qualifying key itself.
void check(const std::vector<DocumentedKey>& documented, const std::string& qualifier, const deck::KeyRecord& record,
           const std::string& prefix = "", const std::string& skip = "") {
  std::map<std::string, const DocumentedKey*> by_key;
  for (const DocumentedKey& d : documented) {
    if (d.qualifier != qualifier) continue;
    BOOST_TEST(by_key.emplace(d.key, &d).second, "deck-reference.md:" << d.line << ": " << d.key << " documented twice");
  }
  int read = 0;
  for (const auto& [key, text] : record) {
    if (text == "table" || key.rfind(prefix, 0) != 0 || key == skip) continue;
    ++read;
    const auto it = by_key.find(key);
    BOOST_TEST((it != by_key.end()),
               key << " (default " << text << ") is read but not documented" << (qualifier.empty() ? "" : " with ")
                   << qualifier);
    if (it != by_key.end())
      BOOST_TEST(it->second->default_text == text,
                 "deck-reference.md:" << it->second->line << ": " << key << " documents the default "
                                      << it->second->default_text << ", the reader takes " << text);
  }
  BOOST_TEST(read > 0, "no key read for " << (qualifier.empty() ? "the plain tables" : qualifier));
  for (const auto& [key, d] : by_key) {
    if (key.rfind(prefix, 0) != 0) continue;
    const auto it = record.find(key);
    BOOST_TEST((it != record.end() && it->second != "table"),
               "deck-reference.md:" << d->line << ": " << key << " is documented but no reader accepts it");
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(deck_reference)

BOOST_AUTO_TEST_CASE(the_record_holds_each_key_with_its_default_not_the_deck_value) {
  deck::Deck d = deck::Deck::parse("[t]\ngiven = 5.0\n", "t.toml");
  BOOST_TEST(!test::error_of<std::logic_error>([&] { d.keys_read(); }).empty());  // not asked to record
  d.record_keys();
  deck::DeckTable t = d.root().table("t");
  BOOST_TEST(t.number("given", 1e9, deck::Range::positive("")) == 5.0);
  t.number("small", 2.42e-6, deck::Range::positive(""));
  t.number("plain", 120e3, deck::Range::positive(""));
  t.number("third", 150.0 / 3.6, deck::Range::positive(""));
  t.number("negative", -0.012, deck::Range::any(""));
  t.integer("count", 70, 2, 100);
  t.boolean("flag", true);
  t.string("name", "UIC60");
  t.optional_number("maybe", deck::Range::positive(""));
  t.has("only_asked");
  const deck::KeyRecord& r = d.keys_read();
  const std::map<std::string, std::string> expected = {
      {"t", "table"},           {"t.given", "1e9"},          {"t.small", "2.42e-6"},  {"t.plain", "120000"},
      {"t.third", "41.666666666666664"}, {"t.negative", "-0.012"}, {"t.count", "70"}, {"t.flag", "true"},
      {"t.name", "\"UIC60\""},  {"t.maybe", "absent"},       {"t.only_asked", "absent"}};
  BOOST_TEST((std::map<std::string, std::string>(r.begin(), r.end()) == expected));
}

BOOST_AUTO_TEST_CASE(every_key_the_readers_accept_is_documented_with_its_default) {
  const std::vector<DocumentedKey> documented = documented_keys(test::source_dir() / "docs/deck-reference.md");
  check(documented, "", merged({run_deck_keys(""), calibration_deck_keys()}));
  std::map<std::string, std::string> qualified;  // qualifier -> its table
  static const std::regex table_of(R"(^([a-z0-9_.]+)\.[A-Za-z0-9_]+$)");
  for (const DocumentedKey& d : documented) {
    std::smatch m;
    if (!d.qualifier.empty() && std::regex_match(d.key, m, table_of)) qualified.emplace(d.qualifier, m[1]);
  }
  BOOST_TEST(!qualified.empty());  // the wheelset's [receptance]
  for (const auto& [qualifier, table] : qualified) {
    const std::string setting = qualifier.substr(0, qualifier.find(' '));
    check(documented, qualifier, run_deck_keys("[" + table + "]\n" + qualifier + "\n"), table + ".",
          table + "." + setting);
  }
}

BOOST_AUTO_TEST_SUITE_END()
