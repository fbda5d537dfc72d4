// `railvv sweep`: one case over deck overrides (harness/sweep/sweep.hpp), threaded or under mpirun.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <thread>

#include "harness/all_cases.hpp"
#include "harness/commands.hpp"
#include "harness/exit_codes.hpp"
#include "harness/sweep/mpi_world.hpp"
#include "harness/sweep/sweep.hpp"
#include "model/parsing/name_table.hpp"
#include "model/simulation/run_options.hpp"

namespace railvv::harness {

namespace {

struct SweepArguments {
  std::string case_id;
  std::vector<std::string> vary;
  std::string design = "oat";
  std::string integrator = simulation::to_string(simulation::Integrator::fast);  // a kIntegratorNames name
  std::string out;
  int jobs = 0;  // 0: the number of cores, or 1 per rank under MPI
  std::uint64_t seed = 1;
  int levels = 5;
  bool figures = true;
  std::string cache;  // empty: build/cache of the repository
};

}  // namespace

void add_sweep_command(CLI::App& app, int argc, char** argv) {
  auto* cmd = app.add_subcommand("sweep", "Run one case over ranges of deck keys (oat, grid, lhs, sobol), threaded or "
                                          "under mpirun; resumable. Exit 1 when a point fails");
  auto a = std::make_shared<SweepArguments>();
  cmd->add_option("--case", a->case_id, "Case id (railvv list)")->required();
  cmd->add_option("--vary", a->vary, "KEY=SPEC: a dotted deck key and a list v1,v2,... or a range lo:hi[:N]")->required();
  cmd->add_option("--design", a->design, "oat (one at a time), grid, lhs:N or sobol:N")->default_val("oat");
  cmd->add_option("--out", a->out, "Output folder (an existing one with the same command is resumed)")->required();
  cmd->add_option("--jobs", a->jobs, "Points in parallel on this process (default: the cores; 1 per rank under MPI)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--integrator", a->integrator, "Set as run.integrator in every deck")
      ->check(CLI::IsMember(parsing::names_of(simulation::kIntegratorNames)))
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "lhs: the generator's seed; sobol: the first point of the sequence (1-based)")->default_val(1);
  cmd->add_option("--levels", a->levels, "oat, grid: levels of a range lo:hi without its own :N")
      ->check(CLI::Range(2, 1000))
      ->default_val(5);
  cmd->add_flag("!--no-figures", a->figures, "Skip drawing the figures");
  cmd->add_option("--cache", a->cache, "Precomputation cache folder (default: build/cache of the repository)");
  const std::string line = command_line(argc, argv);
  cmd->callback([a, line] {
    const std::unique_ptr<sweep::MpiWorld> world = sweep::MpiWorld::join_if_launched();
    sweep::SweepOptions o;
    o.case_id = a->case_id;
    for (const std::string& v : a->vary) o.factors.push_back(sweep::Factor::parse(v));
    o.design = sweep::Design::parse(a->design);
    o.design.seed = a->seed;
    o.design.levels = a->levels;
    o.integrator = *parsing::value_named(simulation::kIntegratorNames, a->integrator);
    o.out_dir = std::filesystem::absolute(a->out);
    o.jobs = a->jobs > 0 ? a->jobs : (world ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    o.figures = a->figures;
    if (!a->cache.empty()) o.cache_dir = std::filesystem::absolute(a->cache);
    o.command_line = line;
    const bool root = !world || world->rank() == 0;
    if (root) std::cerr << o.summary() << (world ? "  on " + std::to_string(world->size()) + " MPI ranks\n" : "");
    const sweep::SweepSummary s = sweep::run_sweep(all_cases(), o, world.get());
    if (!root) return;
    std::cout << "sweep: " << s.points << " points (" << s.skipped << " done before), " << s.failed << " failed, "
              << s.wall_s << " s; " << (o.out_dir / "points.csv").string() << "\n";
    if (s.failed > 0) throw CLI::RuntimeError(exit_code::check_failed);
  });
}

}  // namespace railvv::harness
