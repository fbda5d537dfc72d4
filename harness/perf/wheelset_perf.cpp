// Wheelset benchmarks: the cold modal model of the reference wheelset to 4.3 kHz (mesh, every
// harmonic's eigenproblem, the eq. (26) tensors; <= 60 s on one core), the cached load (<= 1 s), and what
// the coupled simulation pays per step: eq. (26) assembly for a new frame motion and the contact-point
// mode shapes from the tread table.
#include <filesystem>
#include <numbers>
#include <sstream>

#include "harness/perf.hpp"
#include "model/deck/wheelset_deck.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace railvv::harness {
namespace {

wheelset::WheelsetOptions reference_options(const PerfContext& ctx) {
  wheelset::WheelsetOptions o;
  o.section = ctx.source_dir / deck::kDefaultWheelsetSection;
  return o;
}

}  // namespace

void add_wheelset_perf(PerfRegistry& registry) {
  registry.add({"wheelset/cold", "Modal model of the reference wheelset to 4.3 kHz, no cache", [](const PerfContext& ctx) {
                  PerfResult r;
                  std::string summary;
                  const double t = time_best_of(1, [&] {
                    summary = wheelset::WheelsetModel::build(reference_options(ctx)).summary();
                  });
                  r.figures.push_back({"cold build", t, "s", "<= 60 s", t <= 60.0});
                  r.notes.push_back(summary);
                  return r;
                }});
  registry.add({"wheelset/cached", "Modal model of the reference wheelset loaded from the cache", [](const PerfContext& ctx) {
                  PerfResult r;
                  const auto o = reference_options(ctx);
                  const auto first = wheelset::WheelsetModel::build(o, ctx.cache_dir);  // fills the cache if empty
                  bool cached = false;
                  const double t = time_best_of(3, [&] { cached = wheelset::WheelsetModel::build(o, ctx.cache_dir).loaded_from_cache(); });
                  r.figures.push_back({"cached load", t, "s", "<= 1 s", t <= 1.0 && cached});
                  r.notes.push_back(first.cache_file().string() + " (" +
                                    std::to_string(std::filesystem::file_size(first.cache_file()) / 1000000) + " MB)");
                  return r;
                }});
  registry.add({"wheelset/step", "Per-step costs for the coupled simulation (reference wheelset, all modes)",
                [](const PerfContext& ctx) {
                  PerfResult r;
                  const auto ws = wheelset::WheelsetModel::build(reference_options(ctx), ctx.cache_dir);
                  const auto motion = wheelset::FrameMotion::steady_curve(150 / 3.6, 1000.0, 0.1, 0.46);
                  const double t_eq = time_best_of(5, [&] { ws.equations(motion); });
                  const auto table = ws.surface_table(geometry::Side::outer);
                  Eigen::Matrix3Xd phi(3, ws.mode_count()), L_phi(3, ws.mode_count());
                  const int calls = 100000;
                  const double t_eval = time_best_of(3, [&] {
                    for (int i = 0; i < calls; ++i) table.evaluate(0.745 + 1e-7 * (i % 1000), phi, L_phi);
                  });
                  r.figures.push_back({"eq. (26) assembly for a new frame motion", t_eq * 1e3, "ms", "", std::nullopt});
                  r.figures.push_back({"Phi, L Phi at one contact point", t_eval / calls * 1e9, "ns", "", std::nullopt});
                  r.notes.push_back(std::to_string(ws.mode_count()) + " modes");
                  return r;
                }});
}

}  // namespace railvv::harness
