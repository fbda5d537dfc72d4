// The subcommands of `railvv`. Each lives in harness/commands/<name>_command.cpp and adds itself to
// the CLI11 app; harness/command_registry.cpp lists them all once, and main adds them from there.
//
// A command's callback throws on failure, and main exits with the code of what it threw
// (harness/exit_codes.hpp): an InputError (bad input, 2), a UsageError (the command line, 3), a
// ComputationError (5); CLI::RuntimeError(exit_code::check_failed) once it has printed a failed
// check's results (1). Anything else is a bug (4).
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace railvv::simulation {
struct WorkEstimate;  // model/simulation/work_estimate.hpp
}

namespace railvv::harness {

void add_list_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_perf_command(CLI::App& app);
void add_contact_table_command(CLI::App& app);
void add_receptance_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_spectrum_command(CLI::App& app);
void add_modes_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_curving_command(CLI::App& app);
// The sweep and the consistent reading record the command line as typed (sweep.json, consistent_reading.json).
void add_sweep_command(CLI::App& app, int argc, char** argv);
void add_consistent_reading_command(CLI::App& app, int argc, char** argv);

// The command line as typed, its words joined by spaces.
std::string command_line(int argc, char** argv);

// Before long work: prints the estimate and its warnings (each naming the key) on stderr, and
// refuses (an InputError naming `deck_file` and the key) what exceeds the machine's memory.
void announce_work(const simulation::WorkEstimate& work, const std::string& deck_file);

}  // namespace railvv::harness
