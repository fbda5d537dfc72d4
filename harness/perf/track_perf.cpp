// Track benchmarks: building the Table 1 track model (modes of both rails, support station) and a
// 1000-frequency receptance of the coupled track (targets <= 1 s and <= 2 s on one core).
#include <sstream>

#include "harness/perf.hpp"
#include "model/deck/builtin_data.hpp"
#include "model/track/coupled_receptance.hpp"
#include "model/track/receptance_curve.hpp"
#include "model/track/track.hpp"

namespace railvv::harness {

void add_track_perf(PerfRegistry& registry) {
  registry.add({"track/build", "Track model of Table 1 built (both rails, modes to 8 kHz)",
                [](const PerfContext& ctx) {
                  PerfResult r;
                  track::TrackOptions o;
                  o.rail_file = deck::builtin_rail_file(ctx.source_dir, o.rail);
                  std::size_t modes = 0;
                  const double t = time_best_of(3, [&] {
                    const track::Track model = track::Track::build(o, track::Curve{});
                    modes = model.rail(track::Side::outer).mode_count();
                  });
                  r.figures.push_back({"build time", t, "s", "<= 1 s", t <= 1.0});
                  r.notes.push_back(std::to_string(modes) + " modes per rail, " +
                                    std::to_string(o.sleepers) + " sleepers");
                  return r;
                }});
  registry.add({"track/receptance", "1000-frequency receptance (10-3000 Hz), mid-span vertical",
                [](const PerfContext& ctx) {
                  PerfResult r;
                  track::Curve curve;
                  curve.radius_m = 1000.0;
                  track::TrackOptions table1;
                  table1.rail_file = deck::builtin_rail_file(ctx.source_dir, table1.rail);
                  const track::Track model = track::Track::build(table1, curve);
                  track::ReceptanceOptions o;
                  o.points = 1000;
                  const double t = time_best_of(3, [&] { track::receptance_curve(model, o); });
                  r.figures.push_back({"1000-frequency receptance", t, "s", "<= 2 s", t <= 2.0});
                  r.figures.push_back({"per frequency", t * 1e3, "us", "", std::nullopt});
                  r.notes.push_back("includes the residual-flexibility set-up; R = 1000 m curve");
                  return r;
                }});
}

}  // namespace railvv::harness
