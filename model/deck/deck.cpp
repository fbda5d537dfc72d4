#include "model/deck/deck.hpp"

#include <cmath>
#include <cstdlib>
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

#include <toml++/toml.h>

namespace railvv::deck {

struct DeckTable::Shared {
  toml::table document;
  std::filesystem::path file;
  std::filesystem::path data_root;
  // Dotted key -> where its override came from, for messages (an override has no line).
  std::map<std::string, std::string, std::less<>> overridden;
  std::unique_ptr<KeyRecord> keys;  // what its tables were asked for, after Deck::record_keys
};

namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A default as a deck would write it, exactly: the shortest text that reads back as the same double,
// fixed from 0.001 to below 1e6 (0.6, 120000, 0.00315), else scientific without padding (1e9,
// 2.42e-6), so that the reference can print it and a test compare it as text.
std::string default_text(double v) {
  char buffer[40];
  const auto scientific_end = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::scientific).ptr;
  const std::string scientific(buffer, scientific_end);
  const auto e = scientific.find('e');
  const int exponent = std::stoi(scientific.substr(e + 1));
  if (v == 0.0 || (exponent >= -3 && exponent < 6)) {
    const auto fixed_end = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed).ptr;
    return std::string(buffer, fixed_end);
  }
  return scientific.substr(0, e) + "e" + std::to_string(exponent);
}

std::string string_text(const std::string& s) { return "\"" + s + "\""; }

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date or time";
  }
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = min_inclusive ? v >= min : v > min;
  const bool below = max_inclusive ? v <= max : v < max;
  return above && below;
}

std::string Range::describe() const {
  std::string s;
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max) {
    s = std::string("in ") + (min_inclusive ? "[" : "(") + format_number(min) + ", " +
        format_number(max) + (max_inclusive ? "]" : ")");
  } else if (has_min) {
    s = std::string(min_inclusive ? ">= " : "> ") + format_number(min);
  } else if (has_max) {
    s = std::string(max_inclusive ? "<= " : "< ") + format_number(max);
  } else {
    s = "finite";
  }
  if (!unit.empty()) s += " " + unit;
  return s;
}

DeckTable::DeckTable(std::shared_ptr<Shared> shared, const toml::table* table, std::string path)
    : shared_(std::move(shared)),
      table_(table),
      path_(std::move(path)),
      asked_(std::make_shared<std::set<std::string, std::less<>>>()) {}

std::string DeckTable::dotted(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void DeckTable::note(std::string_view key, std::optional<std::string> default_text) {
  asked_->emplace(key);
  if (!shared_->keys) return;
  if (default_text) {
    shared_->keys->insert_or_assign(dotted(key), std::move(*default_text));
  } else {
    shared_->keys->emplace(dotted(key), "absent");
  }
}

bool DeckTable::has(std::string_view key) {
  note(key);
  return table_ && table_->contains(key);
}

std::string DeckTable::where(std::string_view key) const {
  std::ostringstream s;
  s << shared_->file.string();
  if (auto o = shared_->overridden.find(dotted(key)); o != shared_->overridden.end()) {
    s << " (" << o->second << ")";
    return s.str();
  }
  if (table_) {
    if (const toml::node* n = table_->get(key)) {
      s << ":" << n->source().begin.line << ":" << n->source().begin.column;
    }
  }
  return s.str();
}

void DeckTable::fail(std::string_view key, const std::string& what) const {
  throw DeckError(where(key) + ": key '" + dotted(key) + "': " + what);
}

std::optional<double> DeckTable::optional_number(std::string_view key, const Range& range) {
  note(key);
  if (!has(key)) return std::nullopt;
  const toml::node& n = *table_->get(key);
  double v = 0.0;
  if (auto f = n.value_exact<double>()) {
    v = *f;
  } else if (auto i = n.value_exact<int64_t>()) {
    v = static_cast<double>(*i);
  } else {
    fail(key, "expected a number " + range.describe() + ", got " + type_name(n));
  }
  if (!range.contains(v)) {
    fail(key, "expected a number " + range.describe() + ", got " + format_number(v));
  }
  return v;
}

double DeckTable::number(std::string_view key, double default_value, const Range& range) {
  if (shared_->keys) note(key, default_text(default_value));
  return optional_number(key, range).value_or(default_value);
}

double DeckTable::required_number(std::string_view key, const Range& range) {
  auto v = optional_number(key, range);
  if (!v) fail(key, "required, a number " + range.describe());
  return *v;
}

long DeckTable::integer(std::string_view key, long default_value, long min, long max) {
  note(key, shared_->keys ? std::optional(std::to_string(default_value)) : std::nullopt);
  if (!has(key)) return default_value;
  const toml::node& n = *table_->get(key);
  auto i = n.value_exact<int64_t>();
  const std::string expected =
      "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!i) fail(key, expected + ", got " + type_name(n));
  if (*i < min || *i > max) fail(key, expected + ", got " + std::to_string(*i));
  return static_cast<long>(*i);
}

bool DeckTable::boolean(std::string_view key, bool default_value) {
  note(key, default_value ? "true" : "false");
  if (!has(key)) return default_value;
  const toml::node& n = *table_->get(key);
  auto b = n.value_exact<bool>();
  if (!b) fail(key, "expected true or false, got " + type_name(n));
  return *b;
}

std::optional<std::string> DeckTable::optional_string(std::string_view key) {
  note(key);
  if (!has(key)) return std::nullopt;
  const toml::node& n = *table_->get(key);
  auto s = n.value_exact<std::string>();
  if (!s) fail(key, "expected a string, got " + type_name(n));
  return *s;
}

std::string DeckTable::string(std::string_view key, std::string default_value) {
  if (shared_->keys) note(key, string_text(default_value));
  return optional_string(key).value_or(std::move(default_value));
}

std::string DeckTable::choice(std::string_view key, std::string default_value,
                          const std::vector<std::string>& choices) {
  std::string v = string(key, std::move(default_value));
  for (const auto& c : choices) {
    if (c == v) return v;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
  fail(key, "expected one of " + list + ", got \"" + v + "\"");
}

std::string DeckTable::file_or_builtin(std::string_view key, std::string default_value,
                                   const std::vector<std::string>& builtins) {
  std::string v = string(key, std::move(default_value));
  for (const auto& b : builtins) {
    if (b == v) return v;
  }
  const std::filesystem::path p = Deck(shared_).resolve(v);
  if (!std::filesystem::is_regular_file(p)) {
    std::string list;
    for (const auto& b : builtins) list += (list.empty() ? "\"" : ", \"") + b + "\"";
    fail(key, "no such file \"" + v + "\"" +
                  (builtins.empty() ? std::string() : " and not a built-in name (" + list + ")"));
  }
  return p.string();
}

std::filesystem::path DeckTable::required_file(std::string_view key) {
  auto v = optional_string(key);
  if (!v) fail(key, "required, a file path");
  const std::filesystem::path p = Deck(shared_).resolve(*v);
  if (!std::filesystem::is_regular_file(p)) fail(key, "no such file \"" + *v + "\"");
  return p;
}

DeckTable DeckTable::table(std::string_view key) {
  note(key, "table");
  const toml::table* sub = nullptr;
  if (has(key)) {
    const toml::node& n = *table_->get(key);
    sub = n.as_table();
    if (!sub) fail(key, "expected a table [" + dotted(key) + "], got " + type_name(n));
  }
  return DeckTable(shared_, sub, dotted(key));
}

void DeckTable::finish() const {
  if (!table_) return;
  std::string valid;
  for (const auto& k : *asked_) valid += (valid.empty() ? "" : ", ") + k;
  for (const auto& [k, node] : *table_) {
    if (asked_->count(k.str()) == 0) {
      throw DeckError(where(k.str()) + ": unknown key '" + dotted(k.str()) + "' in [" +
                      (path_.empty() ? std::string("top level") : path_) +
                      "]; valid keys: " + (valid.empty() ? "(none)" : valid));
    }
  }
}

Deck::Deck(std::shared_ptr<DeckTable::Shared> shared) : shared_(std::move(shared)) {}

std::string Override::value_text() const {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) {
          return "\"" + v + "\"";
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, long>) {
          return std::to_string(v);
        } else {
          // The shortest text that reads back as the same double (0.03, not 0.029999999999999999).
          char buffer[32];
          const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
          std::string text(buffer, end);
          if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // stays a TOML float
          return text;
        }
      },
      value);
}

std::string Override::describe() const {
  return key + " = " + value_text() + (origin.empty() ? "" : " (" + origin + ")");
}

Override::Value Override::parse_value(std::string_view text) {
  if (text == "true") return true;
  if (text == "false") return false;
  const char* end = text.data() + text.size();
  long i = 0;
  if (auto [p, ec] = std::from_chars(text.data(), end, i); ec == std::errc() && p == end) return i;
  double d = 0.0;
  if (auto [p, ec] = std::from_chars(text.data(), end, d); ec == std::errc() && p == end) return d;
  return std::string(text);
}

namespace {

// Sets one override in the document, creating the tables on its path.
void apply(toml::table& document, const Override& o, const std::string& file) {
  const auto bad = [&](const std::string& what) { throw DeckError(file + ": override " + o.describe() + ": " + what); };
  if (o.key.empty()) bad("empty key");
  toml::table* table = &document;
  std::string_view rest = o.key;
  for (std::size_t dot; (dot = rest.find('.')) != std::string_view::npos; rest.remove_prefix(dot + 1)) {
    const std::string_view name = rest.substr(0, dot);
    if (name.empty()) bad("empty table name in the dotted key");
    auto it = table->emplace<toml::table>(std::string(name)).first;
    table = it->second.as_table();
    if (!table) bad("'" + std::string(name) + "' is not a table in this deck");
  }
  if (rest.empty()) bad("the dotted key ends with '.'");
  if (const toml::node* existing = table->get(rest); existing && existing->is_table()) {
    bad("'" + std::string(rest) + "' is a table, not a value");
  }
  std::visit([&](const auto& v) { table->insert_or_assign(std::string(rest), v); }, o.value);
}

}  // namespace

Deck Deck::parse(std::string_view text, const std::string& source_name, const Overrides& overrides,
                 const std::filesystem::path& data_root) {
  auto shared = std::make_shared<DeckTable::Shared>();
  shared->file = source_name;
  shared->data_root = data_root;
  try {
    shared->document = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw DeckError(source_name + ":" + std::to_string(src.begin.line) + ":" +
                    std::to_string(src.begin.column) + ": not valid TOML: " +
                    std::string(e.description()));
  }
  for (const Override& o : overrides) {
    apply(shared->document, o, source_name);
    shared->overridden.insert_or_assign(o.key, "override " + o.describe());
  }
  return Deck(std::move(shared));
}

Deck Deck::load(const std::filesystem::path& file, const Overrides& overrides,
                const std::filesystem::path& data_root) {
  std::ifstream in(file);
  if (!in) throw DeckError(file.string() + ": cannot open the deck file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string(), overrides, data_root);
}

const std::filesystem::path& DeckTable::data_root() const { return shared_->data_root; }

DeckTable Deck::root() const { return DeckTable(shared_, &shared_->document, ""); }

const std::filesystem::path& Deck::file() const { return shared_->file; }

std::vector<std::string> Deck::overridden_keys() const {
  std::vector<std::string> keys;
  for (const auto& [key, origin] : shared_->overridden) keys.push_back(key);
  return keys;
}

void Deck::record_keys() {
  if (!shared_->keys) shared_->keys = std::make_unique<KeyRecord>();
}

const KeyRecord& Deck::keys_read() const {
  if (!shared_->keys) throw std::logic_error("Deck::keys_read: the deck records no keys (Deck::record_keys)");
  return *shared_->keys;
}

bool Deck::same_settings(const Deck& other) const { return shared_->document == other.shared_->document; }

std::filesystem::path Deck::resolve(const std::string& value) const {
  const std::filesystem::path p(value);
  if (p.is_absolute()) return p;
  const std::filesystem::path beside = shared_->file.parent_path() / p;
  if (std::filesystem::exists(beside)) return beside;
  return shared_->data_root / p;
}

std::filesystem::path source_dir() {
  if (const char* env = std::getenv("RAILVV_ROOT"); env && *env) return env;
  return RAILVV_SOURCE_DIR;
}

}  // namespace railvv::deck
