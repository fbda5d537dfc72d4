#include "model/deck/calibration_deck.hpp"

#include "model/parsing/parse_number.hpp"

#include <toml++/toml.h>

#include "model/deck/track_deck.hpp"

#include <cmath>
#include <sstream>

namespace railvv::deck {

namespace {

double parse_number(const std::string& text, const std::string& what, DeckTable& t) {
  const std::optional<double> v = parsing::parse_finite(text);
  if (!v)
    t.fail("band_weights", "expected a number for " + what + ", got \"" + text +
                               "\" (format \"f_lo-f_hi:weight, ...\" in Hz)");
  return *v;
}

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

}  // namespace

std::vector<calibration::BandWeight> parse_band_weights(const std::string& text, DeckTable& t) {
  std::vector<calibration::BandWeight> bands;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    item = trimmed(item);
    const auto dash = item.find('-', 1);  // not a leading sign
    const auto colon = item.find(':');
    if (dash == std::string::npos || colon == std::string::npos || colon < dash)
      t.fail("band_weights", "band \"" + item + "\" is not of the form f_lo-f_hi:weight (Hz)");
    calibration::BandWeight b;
    b.f_min_Hz = parse_number(trimmed(item.substr(0, dash)), "f_lo", t);
    b.f_max_Hz = parse_number(trimmed(item.substr(dash + 1, colon - dash - 1)), "f_hi", t);
    b.weight = parse_number(trimmed(item.substr(colon + 1)), "the weight", t);
    if (!(b.f_min_Hz >= 0.0) || !(b.f_max_Hz > b.f_min_Hz))
      t.fail("band_weights", "band \"" + item + "\": need 0 <= f_lo < f_hi");
    if (!(b.weight >= 0.0)) t.fail("band_weights", "band \"" + item + "\": the weight must be >= 0");
    bands.push_back(b);
  }
  if (bands.empty()) t.fail("band_weights", "no band given (format \"f_lo-f_hi:weight, ...\")");
  return bands;
}

calibration::CalibrationOptions read_calibration(DeckTable root, const track::TrackOptions& start) {
  using namespace calibration;
  CalibrationOptions o;
  DeckTable t = root.table("calibration");
  o.objective.use_phase = t.boolean("phase", o.objective.use_phase);
  o.objective.phase_weight =
      t.number("phase_weight", o.objective.phase_weight, Range::non_negative(""));
  if (auto bands = t.optional_string("band_weights")) o.objective.bands = parse_band_weights(*bands, t);
  const double factor = t.number("bound_factor", kDefaultBoundFactor, Range::left_open(1.0, 1e6, ""));

  if (t.has("fit")) {
    DeckTable fit = t.table("fit");
    for (const auto& p : track_parameters()) {
      if (!fit.has(p.name)) continue;
      DeckTable b = fit.table(p.name);
      const double v = value(start, p.id);
      if (!(v > 0.0))
        fit.fail(p.name, std::string("cannot be fitted from the deck's value ") + std::to_string(v) +
                             " (track." + p.deck_key + "): the fit works on ln p, start > 0");
      const Range r = Range::positive(p.unit);
      FittedParameter f{p.id, b.number("lower", v / factor, r), b.number("upper", v * factor, r)};
      b.finish();
      if (!(f.lower <= v && v <= f.upper)) {
        std::ostringstream m;
        m << "bounds [" << f.lower << ", " << f.upper << "] " << p.unit
          << " must hold the deck's value " << v << " (track." << p.deck_key
          << ", the starting point)";
        fit.fail(p.name, m.str());
      }
      o.parameters.push_back(f);
    }
    fit.finish();
    if (o.parameters.empty())
      t.fail("fit", "no parameter chosen; valid names: " + parameter_names());
  } else {
    o.parameters = default_parameters(start, factor);
  }

  DeckTable g = t.table("global");
  o.global = g.choice("algorithm", o.global, kGlobalAlgorithmNames);
  o.global_max_evaluations =
      static_cast<int>(g.integer("max_evaluations", o.global_max_evaluations, 1, 1000000));
  o.seed = static_cast<unsigned>(g.integer("seed", o.seed, 0, 4294967295L));
  g.finish();

  DeckTable l = t.table("local");
  o.local = l.choice("algorithm", o.local, kLocalAlgorithmNames);
  o.local_max_evaluations =
      static_cast<int>(l.integer("max_evaluations", o.local_max_evaluations, 1, 1000000));
  o.x_tolerance = l.number("x_tolerance", o.x_tolerance, Range::positive(""));
  o.f_tolerance = l.number("f_tolerance", o.f_tolerance, Range::non_negative(""));
  l.finish();
  t.finish();
  return o;
}

calibration::ModelInputs read_model_inputs(DeckTable root) {
  calibration::ModelInputs in;
  in.track = read_track(root);
  in.curve = read_curve(root);
  in.measurement = read_receptance(root);
  in.section = in.track.load_rail_section();
  return in;
}

std::string fitted_deck_text(const std::filesystem::path& input, const track::TrackOptions& fitted,
                             const std::vector<calibration::TrackParameter>& parameters,
                             const std::string& header) {
  toml::table doc;
  try {
    doc = toml::parse_file(input.string());
  } catch (const toml::parse_error& e) {
    throw DeckError(input.string() + ": " + std::string(e.description()));
  }
  auto table_at = [](toml::table& parent, const char* key) -> toml::table& {
    if (!parent.contains(key)) parent.insert(key, toml::table{});
    toml::table* t = parent[key].as_table();
    if (!t) throw DeckError(std::string("fitted deck: '") + key + "' is not a table");
    return *t;
  };
  toml::table& track = table_at(doc, "track");
  for (calibration::TrackParameter p : parameters) {
    const std::string key = calibration::info(p).deck_key;
    const double v = calibration::value(fitted, p);
    if (key.rfind("lateral.", 0) == 0)
      table_at(track, "lateral").insert_or_assign(key.substr(8), v);
    else
      track.insert_or_assign(key, v);
    if (p == calibration::TrackParameter::sleeper_mass)
      track.insert_or_assign("sleeper_roll_inertia_kg_m2", fitted.sleeper_roll_inertia_kg_m2);
  }
  std::ostringstream o;
  o << header << doc << "\n";
  return o.str();
}

}  // namespace railvv::deck
