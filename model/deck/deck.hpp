// The typed configuration layer: a TOML deck (toml++) read into the model's option structs.
//
// Every part reads its own section through a `deck::DeckTable`, which knows the file, checks types
// and ranges, and remembers which keys it was asked for, so that `finish()` can reject any other
// key with its file:line and the list of valid keys:
//
//   deck::Deck deck = deck::Deck::load("case.toml");          // DeckError if missing or bad TOML
//   deck::DeckTable track = deck.root().table("track");
//   track::TrackOptions opts;                                  // the defaults
//   opts.pad_stiffness_N_per_m =
//       track.number("pad_stiffness_N_per_m", opts.pad_stiffness_N_per_m, deck::Range::positive("N/m"));
//   opts.table1_values = track.choice("table1_values", opts.table1_values, track::kTable1ValuesNames);
//   track.finish();                                            // unknown keys -> DeckError
//
// A key's default lives in its options struct only: the reader passes the default-constructed
// value (never a copy of the literal), and an enum's words are its one name table beside the enum
// (model/parsing/name_table.hpp). The Deck records each key asked for with that default
// (KeyRecord), which docs/deck-reference.md is checked against.
// Relative file paths resolve against the deck's folder first, then the deck's data root (the
// repository root it was loaded under), where its built-in names are found too (builtin_data.hpp).
//
// Overrides set dotted keys over what the file says, before any part reads it (`railvv sweep`
// varies a case's decks this way); the parts then check them like any other key, and their
// messages name the override instead of a line:
//
//   deck::Overrides o{{"excitation.flat_depth_m", 0.46e-3, "--vary"}};
//   deck::Deck d = deck::Deck::load("case.toml", o);
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "model/io/input_error.hpp"
#include "model/parsing/name_table.hpp"

namespace toml {
inline namespace v3 {
class table;
}
}  // namespace toml

namespace railvv::deck {

// Any error of a deck: the message names the file, the line where known, the key and what was
// expected.
class DeckError : public InputError {
 public:
  using InputError::InputError;
};

// The admissible interval of a number, with the unit to show in messages. Named by its kind, so
// that a reader says which ends are open: Range::left_open(0.0, 1.0, "") is (0, 1].
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;
  std::string unit;

  static Range positive(std::string unit) { return {0.0, kInf, false, true, std::move(unit)}; }
  static Range non_negative(std::string unit) { return {0.0, kInf, true, true, std::move(unit)}; }
  // [lo, hi]
  static Range between(double lo, double hi, std::string unit) {
    return {lo, hi, true, true, std::move(unit)};
  }
  // (lo, hi]
  static Range left_open(double lo, double hi, std::string unit) {
    return {lo, hi, false, true, std::move(unit)};
  }
  // [lo, hi)
  static Range right_open(double lo, double hi, std::string unit) {
    return {lo, hi, true, false, std::move(unit)};
  }
  static Range any(std::string unit) { return {-kInf, kInf, true, true, std::move(unit)}; }

  bool contains(double v) const;
  std::string describe() const;  // "> 0 N/m", "in [0, 0.5]"

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

class Deck;

// The keys a deck's readers asked for, by dotted key ("track.lateral.pad_stiffness_N_per_m"), each
// with the default the reader takes where the deck leaves the key out, written as a deck would:
// 0.6, 1e9, 70, true, "UIC60" (an enum by its table name); "absent" for a key without one (an
// optional value, or a key read only where another is given), "table" for a table. Kept by a
// Deck asked to (Deck::record_keys), so that what the readers accept is known from the readers
// themselves: tests/test_deck_reference.cpp holds docs/deck-reference.md to it.
using KeyRecord = std::map<std::string, std::string, std::less<>>;

// A value set on a dotted key over a deck's own: `key` is "table.sub.key" (tables are created
// where absent), `origin` says where it came from for messages ("--vary").
struct Override {
  using Value = std::variant<double, long, bool, std::string>;
  std::string key;
  Value value;
  std::string origin;

  // The value as TOML would write it: 0.05, 70, true, "S1002".
  std::string value_text() const;
  // "key = value (origin)".
  std::string describe() const;
  // A value written on a command line: an integer literal, a number, true/false, else a string.
  static Value parse_value(std::string_view text);
};
using Overrides = std::vector<Override>;

// A view on one table of a deck. Cheap to copy; all copies share the record of asked-for keys.
class DeckTable {
 public:
  // Numbers: integers in the file are accepted where a float is asked for.
  double number(std::string_view key, double default_value, const Range& range);
  double required_number(std::string_view key, const Range& range);
  std::optional<double> optional_number(std::string_view key, const Range& range);
  long integer(std::string_view key, long default_value, long min, long max);
  bool boolean(std::string_view key, bool default_value);
  std::string string(std::string_view key, std::string default_value);
  std::optional<std::string> optional_string(std::string_view key);
  // A string that must be one of `choices`.
  std::string choice(std::string_view key, std::string default_value,
                     const std::vector<std::string>& choices);
  // An enum through its one table of names: the default is the options struct's value, so that the
  // reader repeats neither the default nor the names; a wrong value's message lists the table.
  //   o.integrator = t.choice("integrator", o.integrator, simulation::kIntegratorNames);
  template <class Enum, std::size_t N>
  Enum choice(std::string_view key, Enum default_value, const parsing::NameTable<Enum, N>& names) {
    std::vector<std::string> choices;
    for (const auto& [value, name] : names) choices.emplace_back(name);
    const char* default_name = parsing::name_of(names, default_value);
    if (!parsing::value_named(names, default_name))
      throw std::logic_error("DeckTable::choice: the default of '" + dotted(key) + "' has no name in its table");
    return *parsing::value_named(names, choice(key, default_name, choices));
  }
  // A file path (resolved, must exist). Also accepts a built-in name listed in `builtins`.
  std::string file_or_builtin(std::string_view key, std::string default_value,
                              const std::vector<std::string>& builtins);
  std::filesystem::path required_file(std::string_view key);

  // Whether the key is present; asking makes it a known key of this table.
  bool has(std::string_view key);
  // A sub-table; an absent one reads as empty (all defaults). Not a table: DeckError.
  DeckTable table(std::string_view key);
  // Rejects every key that was not asked for, naming file:line and the valid keys.
  void finish() const;

  // "[track.lateral]" for messages.
  const std::string& path() const { return path_; }
  // The deck's data root (Deck::load), under which the readers find built-in data.
  const std::filesystem::path& data_root() const;
  // "file:line:col" of a key, or "file" where the key is absent.
  std::string where(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

 private:
  friend class Deck;
  struct Shared;
  DeckTable(std::shared_ptr<Shared> shared, const toml::table* table, std::string path);
  std::string dotted(std::string_view key) const;
  // Makes `key` a known key of this table and, where the deck records keys, records it with the
  // text of its default, or "absent" unless a default is recorded already.
  void note(std::string_view key, std::optional<std::string> default_text = std::nullopt);

  std::shared_ptr<Shared> shared_;
  const toml::table* table_ = nullptr;  // null for an absent table
  std::string path_;
  std::shared_ptr<std::set<std::string, std::less<>>> asked_;
};

// The default data root, the repository root (where references/ and validation/cases/ live):
// $RAILVV_ROOT if set, else the source tree the binary was built from. Read by the command layer
// and by Deck::load where no root is given; nothing below the deck reads it.
std::filesystem::path source_dir();

// A parsed deck file.
class Deck {
 public:
  // Overrides that do not fit the document (a key below a value that is not a table, an empty
  // key) are a DeckError naming the override. `data_root` is the repository root that relative
  // paths fall back to and built-in names resolve under: the runner passes its own
  // (CaseContext::source_dir), everything else the default.
  static Deck load(const std::filesystem::path& file, const Overrides& overrides = {},
                   const std::filesystem::path& data_root = source_dir());
  static Deck parse(std::string_view text, const std::string& source_name, const Overrides& overrides = {},
                    const std::filesystem::path& data_root = source_dir());

  DeckTable root() const;
  const std::filesystem::path& file() const;
  // Resolves a relative path against the deck's folder, then the data root.
  std::filesystem::path resolve(const std::string& value) const;
  // Whether the two documents, overrides applied, hold the same keys with the same types and
  // values (toml++'s equality: 0.35 set by an override equals 0.35 in the file; 0.35 and
  // 0.35000000000000003 differ). Files, data roots and where values came from are not compared.
  bool same_settings(const Deck& other) const;
  // The dotted keys that overrides set, in order of the key.
  std::vector<std::string> overridden_keys() const;
  // From now on, records every key its tables (and its copies' tables) are asked for, with its
  // default: keys_read(). Off unless asked, so that a deck read by several threads at once stays
  // read-only.
  void record_keys();
  // The keys asked for since record_keys() (std::logic_error without it).
  const KeyRecord& keys_read() const;

 private:
  friend class DeckTable;
  explicit Deck(std::shared_ptr<DeckTable::Shared> shared);
  std::shared_ptr<DeckTable::Shared> shared_;
};

}  // namespace railvv::deck
