// Fuzz target: a TOML deck file through every table's reader (run, curve, wheelset, primary
// suspension, boundary and its targets, track and track.lateral, receptance, contact, excitation,
// calibration, the whole scenario) and the two writers that re-read a deck (the fitted deck of
// `calibrate track`, the boundary deck of `calibrate boundary`). Each is called on its own, so that
// a bad table does not hide the others; deck::DeckError is the documented outcome of a bad deck.
// read_model_inputs is left out: it is read_track, read_curve and read_receptance, then a rail
// section load (fuzz_rail_section), whose CSV reader allocates a large line buffer per file,
// which ASan makes slow enough to starve the fuzzing of the deck readers.
//   ./railvv fuzz deck
#include "fuzz/fuzz_reader.hpp"
#include "model/calibration/track_parameter.hpp"
#include "model/deck/calibration_deck.hpp"
#include "model/deck/contact_deck.hpp"
#include "model/deck/excitation_deck.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/deck/track_deck.hpp"
#include "model/deck/wheelset_deck.hpp"

using namespace railvv;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::read_file<deck::DeckError>(data, size, ".toml", [](const std::filesystem::path& file) {
    const deck::Deck d = deck::Deck::load(file);
    const auto each = [&](auto&& reader) { fuzz::accept<deck::DeckError>([&] { reader(d.root()); }); };
    each(deck::read_run);
    each(deck::read_curve);
    each(deck::read_wheelset_options);
    each(deck::read_primary_suspension);
    each(deck::read_boundary);
    each(deck::read_boundary_targets);
    each(deck::read_track);
    each(deck::read_receptance);
    each(deck::read_contact_options);
    each(deck::read_excitation);
    each([](deck::DeckTable root) { deck::read_calibration(root, track::TrackOptions{}); });
    fuzz::accept<deck::DeckError>([&] { deck::read_scenario(d); });
    fuzz::accept<deck::DeckError>([&] {
      deck::fitted_deck_text(file, track::TrackOptions{}, calibration::default_fitted_parameters(), "# fitted\n");
    });
    deck::boundary_deck_text(file, simulation::BoundaryConditions{}, "# calibrated\n");
  });
}
