// Contact benchmarks: building the contact table (481 positions, both wheels) and one inner-loop
// contact evaluation for both wheels and all potential points (interpolation, penetration update,
// Hertz, creepages, Shen-Hedrick-Elkins, sums).
#include <chrono>
#include <cmath>

#include "harness/perf.hpp"
#include "model/deck/builtin_data.hpp"
#include "model/contact/contact_forces.hpp"
#include "model/contact/contact_table.hpp"

namespace railvv::harness {

void add_contact_perf(PerfRegistry& registry) {
  registry.add({"contact/table", "Contact table, S1002 / UIC60 1:40, y = -12..12 mm step 0.05 mm, both wheels",
                [](const PerfContext& ctx) {
                  PerfResult r;
                  contact::ContactOptions o;
                  o.kalker_table_file = deck::kalker_table_file(ctx.source_dir);
                  std::size_t rows = 0;
                  const double t = time_best_of(3, [&] { rows = contact::ContactTable::build(o).rows().size(); });
                  r.figures.push_back({"table build", t, "s", "<= 2 s", t <= 2.0});
                  r.notes.push_back(std::to_string(rows) + " positions");
                  return r;
                }});
  registry.add({"contact/evaluation", "One contact evaluation, both wheels, all potential points (SHE)",
                [](const PerfContext& ctx) {
                  PerfResult r;
                  contact::ContactOptions o;
                  o.kalker_table_file = deck::kalker_table_file(ctx.source_dir);
                  const auto table = contact::ContactTable::build(o);
                  contact::ContactOptions ofs = o;
                  ofs.creep_law = contact::CreepLaw::fastsim;
                  const contact::ContactForceModel model(o), model_fastsim(ofs);
                  const contact::RunningConditions run{41.67, table.centred_rolling_radius_m(), 1e-3,
                                                       o.layout.taping_half_distance_m()};
                  std::array<contact::PenetrationState, 2> pen;
                  std::array<contact::WheelContactGeometry, 2> g;
                  std::array<contact::WheelInput, 2> in;
                  std::array<contact::WheelForces, 2> f;
                  contact::PenetrationState::Displacements d;
                  d.fill(Eigen::Vector3d::Zero());
                  for (geometry::Side w : geometry::kSides) {
                    table.interpolate(w, 0.0045, g[geometry::index(w)]);
                    pen[geometry::index(w)].reset(w, g[geometry::index(w)], d, 80e-6);
                    in[geometry::index(w)].angle_of_attack_rad = -1e-3;
                  }
                  const int n = 1000000;
                  double sink = 0.0;
                  auto sweep = [&](const contact::ContactForceModel& m, int n) {
                    for (int i = 0; i < n; ++i) {
                      // Sweep y and the vertical motion so that nothing is loop-invariant.
                      const double y = 0.0045 + 1e-4 * std::sin(1e-3 * i);
                      d[0].z() = d[1].z() = d[2].z() = -1e-7 * std::sin(3e-3 * i);
                      for (geometry::Side w : geometry::kSides) {
                        const int k = geometry::index(w);
                        table.interpolate(w, y, g[k]);
                        pen[k].update(w, g[k], d);
                        for (int p = 0; p < contact::kMaxContactPoints; ++p) in[k].points[p].penetration_m = pen[k].penetration(p);
                        m.evaluate(w, g[k], in[k], run, f[k]);
                        sink += f[k].vertical_N;
                      }
                    }
                  };
                  const double t = time_best_of(3, [&] { sweep(model, n); });
                  const double t_fs = time_best_of(1, [&] { sweep(model_fastsim, n / 100); });
                  const double us = t / n * 1e6;
                  r.figures.push_back({"evaluation, both wheels", us, "us", "<= 2 us", us <= 2.0});
                  r.figures.push_back({"evaluation with FASTSIM (30 x 30)", t_fs / (n / 100) * 1e6, "us", "", std::nullopt});
                  r.notes.push_back("at y = 4.5 mm (two points on the outer wheel); interpolation + eq. (38) + Hertz + creepages + SHE for 2 wheels x 3 points; checksum " +
                                    std::to_string(sink / n));
                  return r;
                }});
}

}  // namespace railvv::harness
