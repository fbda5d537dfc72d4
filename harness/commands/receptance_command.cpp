// `railvv receptance DECK.toml --out FILE.csv [--cache DIR]`: a receptance sweep as CSV, of the
// structure that [receptance] names.
//   structure = "track" (default): the coupled rail-pad-sleeper-ballast track of [track],
//     [track.lateral], [curve]; columns f_Hz,position,direction,receptance_m_per_N,phase_deg.
//   structure = "wheelset": the deck's [wheelset] at its contact points, the modal sum the coupled
//     model integrates (at rest, or at the [run] speed in the [curve]); columns f_Hz,position,
//     direction,response,response_direction,receptance_m_per_N,phase_deg,real_m_per_N,imag_m_per_N;
//     [wheelset] contact_shape = "patch" averages the shapes over the deck's contact ellipses.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "harness/commands.hpp"
#include "harness/progress.hpp"
#include "model/deck/receptance_deck.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/deck/track_deck.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/input_error.hpp"
#include "model/simulation/contact_patches.hpp"
#include "model/simulation/work_estimate.hpp"
#include "model/track/receptance_curve.hpp"
#include "model/track/track.hpp"
#include "model/wheelset/wheelset_receptance.hpp"

namespace railvv::harness {
namespace {

double phase_deg(std::complex<double> h) { return std::arg(h) * 180.0 / std::numbers::pi; }

void track_receptance(const deck::Deck& d, const std::string& deck_file, const std::string& out_file) {
  const track::TrackOptions options = deck::read_track(d.root());
  const track::Curve curve = deck::read_curve(d.root());
  const track::ReceptanceOptions rec = deck::read_receptance(d.root());
  track::Track model = [&] {
    try {  // the track's own checks name the [track] key, not the deck
      announce_work(simulation::estimate_track_receptance(options, curve, rec), deck_file);
      return track::Track::build(options, curve);
    } catch (const std::invalid_argument& e) {
      throw InputError(deck_file + ": " + e.what());
    }
  }();
  std::vector<track::ReceptanceRow> rows;
  {
    Progress progress(1, ProgressOptions::for_stderr());
    progress.started("receptance");
    rows = track::receptance_curve(model, rec, [&](double done) { progress.advanced("receptance", done); });
    progress.finished("receptance", "done");
  }
  io::AtomicFile out(out_file);
  out.stream() << "f_Hz,position,direction,receptance_m_per_N,phase_deg\n" << std::setprecision(10);
  for (const auto& r : rows)
    out.stream() << r.f_Hz << ',' << r.position << ',' << r.direction << ',' << std::abs(r.receptance_m_per_N) << ','
                 << phase_deg(r.receptance_m_per_N) << '\n';
  out.commit();
  std::cout << model.summary() << "\nwrote " << rows.size() << " rows to " << out_file << "\n";
}

void wheelset_receptance(const deck::Deck& d, const std::string& deck_file, const std::string& out_file,
                         const std::string& cache_dir) {
  // The whole deck is read as a run deck: [wheelset], and [run] and [curve] for the speed.
  const simulation::Scenario s = deck::read_scenario(d);
  const deck::WheelsetReceptanceRequest request = deck::read_wheelset_receptance(d.root());
  try {
    const wheelset::WheelsetModel model = wheelset::WheelsetModel::build(s.wheelset, cache_dir);
    wheelset::FrameMotion motion;
    if (request.at_speed) {
      const double radius = s.curve.tangent() ? std::numeric_limits<double>::infinity() : *s.curve.radius_m;
      motion = wheelset::FrameMotion::steady_curve(s.run.speed_m_s, radius, s.cant_angle_rad(), s.wheelset.nominal_radius_m);
    }
    const wheelset::ModalDynamics dynamics = wheelset::ModalDynamics::of(model, motion);
    wheelset::WheelsetReceptanceOptions options = request.options;
    if (s.wheelset.contact_shape == wheelset::ContactShape::patch) {
      // The coupled model's ellipses: the deck's contact table at the nominal wheel load.
      const auto table = std::make_shared<const contact::ContactTable>(contact::ContactTable::build(s.contact));
      const double load_N = 0.5 * s.wheelset.axle_load_N, y_wheel = options.contact_y_m;
      options.patch = [table, load_N, y_wheel](geometry::Side w) {
        return simulation::NominalContactPatches(*table, w, load_N).at(y_wheel);
      };
    }
    const auto rows = wheelset::wheelset_receptance_curve(model, dynamics, options);
    io::AtomicFile out(out_file);
    out.stream() << "f_Hz,position,direction,response,response_direction,receptance_m_per_N,phase_deg,real_m_per_N,"
                    "imag_m_per_N\n"
                 << std::setprecision(10);
    for (const auto& r : rows)
      out.stream() << r.f_Hz << ',' << r.position << ',' << r.direction << ',' << r.response << ',' << r.response_direction
                   << ',' << std::abs(r.receptance_m_per_N) << ',' << phase_deg(r.receptance_m_per_N) << ','
                   << r.receptance_m_per_N.real() << ',' << r.receptance_m_per_N.imag() << '\n';
    out.commit();
    std::cout << model.summary() << "\n"
              << (request.at_speed ? "at " + std::to_string(s.run.speed_m_s * 3.6) + " km/h: " + motion.summary()
                                   : std::string("at rest"))
              << "\nwrote " << rows.size() << " rows to " << out_file << "\n";
  } catch (const wheelset::WheelsetError& e) {
    throw InputError(deck_file + ": " + e.what());
  }
}

}  // namespace

void add_receptance_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("receptance", "Receptance of the deck's track or wheelset ([receptance] structure), as CSV");
  auto deck_file = std::make_shared<std::string>();
  auto out_file = std::make_shared<std::string>();
  auto cache_dir = std::make_shared<std::string>((deck::source_dir() / "build" / "cache").string());
  cmd->add_option("deck", *deck_file, "Deck (TOML) with [receptance] and the tables of its structure")->required();
  cmd->add_option("--out", *out_file, "Output CSV")->required();
  cmd->add_option("--cache", *cache_dir, "Wheelset modal-model cache folder (empty: no cache)")->capture_default_str();
  cmd->callback([deck_file, out_file, cache_dir] {
    const deck::Deck d = deck::Deck::load(*deck_file);
    if (deck::read_receptance_structure(d.root()) == deck::ReceptanceStructure::wheelset) {
      wheelset_receptance(d, *deck_file, *out_file, *cache_dir);
    } else {
      track_receptance(d, *deck_file, *out_file);
    }
  });
}

}  // namespace railvv::harness
