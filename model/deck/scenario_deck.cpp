#include "model/deck/scenario_deck.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "model/deck/contact_deck.hpp"
#include "model/deck/excitation_deck.hpp"
#include "model/deck/receptance_deck.hpp"
#include "model/deck/track_deck.hpp"
#include "model/deck/vehicle_deck.hpp"
#include "model/deck/wheelset_deck.hpp"
#include "model/excitation/wheel_flat.hpp"

namespace railvv::deck {

simulation::RunOptions read_run(DeckTable root) {
  DeckTable t = root.table("run");
  simulation::RunOptions o;
  if (t.has("speed_kmh") && t.has("speed_m_s")) t.fail("speed_m_s", "give either speed_kmh or speed_m_s, not both");
  if (t.has("speed_kmh")) {
    o.speed_m_s = t.required_number("speed_kmh", Range::positive("km/h")) / 3.6;
  } else {
    o.speed_m_s = t.number("speed_m_s", o.speed_m_s, Range::positive("m/s"));
  }
  o.duration_s = t.number("duration_s", o.duration_s, Range::positive("s"));
  o.time_step_s = t.optional_number("time_step_s", Range::positive("s"));
  o.output_step_s = t.number("output_step_s", o.output_step_s, Range::positive("s"));
  o.start_position_m = t.number("start_position_m", o.start_position_m, Range::any("m"));
  o.integrator = t.choice("integrator", o.integrator, simulation::kIntegratorNames);
  t.finish();
  return o;
}

simulation::PrimarySuspension read_primary_suspension(DeckTable root) {
  DeckTable t = root.table("primary_suspension");
  simulation::PrimarySuspension o;
  o.longitudinal_stiffness_N_per_m = t.number("longitudinal_stiffness_N_per_m", o.longitudinal_stiffness_N_per_m, Range::positive("N/m"));
  o.lateral_stiffness_N_per_m = t.number("lateral_stiffness_N_per_m", o.lateral_stiffness_N_per_m, Range::positive("N/m"));
  o.vertical_stiffness_N_per_m = t.number("vertical_stiffness_N_per_m", o.vertical_stiffness_N_per_m, Range::positive("N/m"));
  o.longitudinal_damping_Ns_per_m = t.number("longitudinal_damping_Ns_per_m", o.longitudinal_damping_Ns_per_m, Range::non_negative("Ns/m"));
  o.lateral_damping_Ns_per_m = t.number("lateral_damping_Ns_per_m", o.lateral_damping_Ns_per_m, Range::non_negative("Ns/m"));
  o.vertical_damping_Ns_per_m = t.number("vertical_damping_Ns_per_m", o.vertical_damping_Ns_per_m, Range::non_negative("Ns/m"));
  t.finish();
  return o;
}

simulation::BoundaryConditions read_boundary(DeckTable root) {
  DeckTable t = root.table("boundary");
  simulation::BoundaryConditions o;
  static const std::vector<std::string> kNumbers = {"outer_vertical_N", "inner_vertical_N", "lateral_N",
                                                    "outer_longitudinal_offset_m", "inner_longitudinal_offset_m"};
  std::string given;  // the first number the table gives
  for (const std::string& key : kNumbers) {
    if (given.empty() && t.has(key)) given = key;
  }
  // Numbers without a source are the user's own (the struct's default); no numbers, the vehicle's
  // steady curving.
  o.source = t.choice("source", given.empty() ? simulation::BoundarySource::vehicle : o.source,
                      simulation::kBoundarySourceNames);
  if (o.source == simulation::BoundarySource::vehicle && !given.empty()) {
    t.fail(given, "source = \"vehicle\" computes the seat forces from the vehicle's steady curving: remove the numbers, "
                  "or set source = \"explicit\" to run on them");
  }
  o.outer_vertical_N = t.optional_number("outer_vertical_N", Range::non_negative("N"));
  o.inner_vertical_N = t.optional_number("inner_vertical_N", Range::non_negative("N"));
  o.lateral_N = t.number("lateral_N", o.lateral_N, Range::any("N"));
  o.outer_longitudinal_offset_m =
      t.number("outer_longitudinal_offset_m", o.outer_longitudinal_offset_m, Range::between(-0.05, 0.05, "m"));
  o.inner_longitudinal_offset_m =
      t.number("inner_longitudinal_offset_m", o.inner_longitudinal_offset_m, Range::between(-0.05, 0.05, "m"));
  if (o.source == simulation::BoundarySource::table2) {
    for (const std::string& key : kNumbers) {
      if (!t.has(key)) t.fail("source", "source = \"table2\" runs on the forces `railvv calibrate boundary` fitted to Table 2: " + key + " is missing");
    }
  }
  if (t.has("targets")) read_boundary_targets(root);  // validated here, used by `railvv calibrate boundary`
  t.finish();
  return o;
}

// An override of an input the vehicle's steady curving depends on (a band point's friction or
// profile, a sweep's curve or speed) leaves the conditions Table 2's forces were fitted at: the
// point runs on its own vehicle's boundary instead. The first such key, or "".
std::string boundary_input_overridden(const Deck& deck) {
  static const std::vector<std::string> kInputs = {"contact.", "curve.", "run.speed", "vehicle.", "primary_suspension.",
                                                   "wheelset.nominal_radius_m", "wheelset.axle_load_N", "wheelset.axle_box_y_m"};
  for (const std::string& key : deck.overridden_keys()) {
    for (const std::string& input : kInputs) {
      if (key.rfind(input, 0) == 0) return key;
    }
  }
  return "";
}

// Table 2's boundary belongs to the paper's running condition only: elsewhere the deck must say
// where its forces come from.
void check_table2_condition(DeckTable root, const simulation::Scenario& s) {
  if (s.boundary.source != simulation::BoundarySource::table2 || s.paper_running_condition()) return;
  root.table("boundary").fail("source", "\"table2\" holds for the paper's running condition only (R = 1000 m, cant 0.150 m, "
                                         "150 km/h); this deck runs another: set source = \"vehicle\"");
}

std::vector<std::pair<std::string, double>> read_boundary_targets(DeckTable root) {
  DeckTable t = root.table("boundary").table("targets");
  std::vector<std::pair<std::string, double>> targets;
  for (const char* q : {"outer_vertical_N", "inner_vertical_N", "lateral_sum_N", "outer_longitudinal_N", "inner_longitudinal_N"}) {
    const Range range = std::string_view(q).find("vertical") != std::string_view::npos ? Range::positive("N") : Range::any("N");
    if (const std::optional<double> v = t.optional_number(q, range)) targets.emplace_back(q, *v);
  }
  t.finish();
  return targets;
}

simulation::Scenario read_scenario(const Deck& deck) {
  DeckTable root = deck.root();
  simulation::Scenario s;
  s.run = read_run(root);
  s.curve = read_curve(root);
  s.wheelset = read_wheelset_options(root);
  s.suspension = read_primary_suspension(root);
  s.boundary = read_boundary(root);
  s.vehicle = read_vehicle(root, s.wheelset, s.suspension);
  s.track = read_track(root);
  check_receptance(root);  // a receptance deck's [receptance] may sit beside a run
  DeckTable contact = root.table("contact");
  const bool contact_radius = contact.has("nominal_radius_m");
  s.contact = read_contact_options(root);
  if (!contact_radius) {
    s.contact.layout.taping_radius_m = s.wheelset.nominal_radius_m;
  } else if (std::abs(s.contact.layout.taping_radius_m - s.wheelset.nominal_radius_m) > 1e-12) {
    contact.fail("nominal_radius_m", "contradicts wheelset.nominal_radius_m (" + std::to_string(s.wheelset.nominal_radius_m) +
                                         " m); give the rolling radius once, in [wheelset]");
  }
  s.excitation = read_excitation(root);
  if (s.excitation.kind == excitation::ExcitationKind::wheel_flat) {
    // The flat's limits depend on the wheel's radius, which [excitation] does not know.
    try {
      excitation::RoundedWheelFlat(s.excitation.flat_length_m, s.wheelset.nominal_radius_m, s.excitation.flat_angle_rad,
                                   s.excitation.flat_depth_m);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      root.table("excitation").fail(what.find("depth") != std::string::npos ? "flat_depth_m" : "flat_length_m", what);
    }
  }
  if (s.boundary.source == simulation::BoundarySource::table2) {
    const std::string key = boundary_input_overridden(deck);
    if (!key.empty()) {
      s.boundary = simulation::BoundaryConditions{};
      s.boundary.source = simulation::BoundarySource::vehicle;
      s.boundary.replaced_table2_because = key;
    }
  }
  check_table2_condition(root, s);
  s.deck_name = deck.file().string();
  root.finish();
  return s;
}

std::string boundary_deck_text(const std::filesystem::path& input, const simulation::BoundaryConditions& b,
                               const std::string& header) {
  toml::table doc;
  try {
    doc = toml::parse_file(input.string());
  } catch (const toml::parse_error& e) {
    throw DeckError(input.string() + ": not valid TOML: " + std::string(e.description()));
  }
  toml::table boundary;
  boundary.insert("source", simulation::to_string(b.source));
  boundary.insert("outer_vertical_N", *b.outer_vertical_N);
  boundary.insert("inner_vertical_N", *b.inner_vertical_N);
  boundary.insert("lateral_N", b.lateral_N);
  boundary.insert("outer_longitudinal_offset_m", b.outer_longitudinal_offset_m);
  boundary.insert("inner_longitudinal_offset_m", b.inner_longitudinal_offset_m);
  doc.insert_or_assign("boundary", std::move(boundary));
  std::ostringstream out;
  out << header << doc << "\n";
  return out.str();
}

}  // namespace railvv::deck
