// `railvv perf`: the performance benchmarks (figures, not pass/fail).
#include <CLI/CLI.hpp>

#include <iomanip>
#include <iostream>
#include <memory>

#include "bench/case_registry.hpp"
#include "bench/number_format.hpp"
#include "harness/commands.hpp"
#include "harness/perf.hpp"
#include "model/deck/deck.hpp"

namespace railvv::harness {

void add_perf_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("perf", "Run the performance benchmarks and print their figures");
  auto only = std::make_shared<std::string>();
  cmd->add_option("--only", *only, "Glob over benchmark names");
  cmd->callback([only] {
    const PerfRegistry registry = all_perf();
    PerfContext ctx;
    ctx.source_dir = deck::source_dir();
    ctx.cache_dir = ctx.source_dir / "build" / "cache";
    std::filesystem::create_directories(ctx.cache_dir);
    std::size_t ran = 0;
    for (const auto& b : registry.benchmarks()) {
      if (!glob_match(*only, b.name)) continue;
      ++ran;
      std::cout << b.name << ": " << b.title << "\n" << std::flush;
      const PerfResult r = b.run(ctx);
      for (const auto& f : r.figures) {
        std::cout << "  " << std::left << std::setw(40) << f.name << std::right << std::setw(14)
                  << format_number(f.value, 5) << " " << std::left << std::setw(6) << f.unit;
        if (!f.target.empty()) {
          std::cout << " target " << f.target;
          if (f.meets_target) std::cout << (*f.meets_target ? "  (met)" : "  (NOT met)");
        }
        std::cout << "\n";
      }
      for (const auto& n : r.notes) std::cout << "  " << n << "\n";
    }
    if (ran == 0) std::cout << "no benchmark matches '" << *only << "'\n";
  });
}

}  // namespace railvv::harness
