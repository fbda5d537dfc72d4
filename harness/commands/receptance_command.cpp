// `railvv receptance DECK.toml --out FILE.csv`: the receptance of the coupled rail-pad-sleeper-
// ballast track of the deck ([track], [track.lateral], [curve], [receptance]); CSV columns
// f_Hz,position,direction,receptance_m_per_N,phase_deg.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "harness/commands.hpp"
#include "model/deck/track_deck.hpp"
#include "model/io/atomic_file.hpp"
#include "model/track/receptance_curve.hpp"
#include "model/track/track.hpp"

namespace railvv::harness {

void add_receptance_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("receptance", "Receptance of the coupled track of a deck, as CSV");
  auto deck_file = std::make_shared<std::string>();
  auto out_file = std::make_shared<std::string>();
  cmd->add_option("deck", *deck_file, "Deck (TOML) with [track], [track.lateral], [curve], [receptance]")
      ->required();
  cmd->add_option("--out", *out_file, "Output CSV")->required();
  cmd->callback([deck_file, out_file] {
    const deck::Deck d = deck::Deck::load(*deck_file);
    const track::TrackOptions options = deck::read_track(d.root());
    const track::Curve curve = deck::read_curve(d.root());
    const track::ReceptanceOptions rec = deck::read_receptance(d.root());
    track::Track model = [&] {
      try {
        return track::Track::build(options, curve);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(*deck_file + ": " + e.what());
      }
    }();
    const auto rows = track::receptance_curve(model, rec);
    io::AtomicFile csv(*out_file);
    std::ostream& out = csv.stream();
    out << "f_Hz,position,direction,receptance_m_per_N,phase_deg\n" << std::setprecision(10);
    for (const auto& r : rows) {
      out << r.f_Hz << ',' << r.position << ',' << r.direction << ',' << std::abs(r.receptance_m_per_N)
          << ',' << std::arg(r.receptance_m_per_N) * 180.0 / std::numbers::pi << '\n';
    }
    csv.commit();
    std::cout << model.summary() << "\nwrote " << rows.size() << " rows to " << *out_file << "\n";
  });
}

}  // namespace railvv::harness
