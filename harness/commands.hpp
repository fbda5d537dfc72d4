// The subcommands of `railvv`. Each lives in harness/commands/<name>_command.cpp and adds itself to
// the CLI11 app; main.cpp calls every add_* below once, in this order.
//
// A command's callback throws on failure: deck::DeckError, references::ReferenceError and
// std::runtime_error print their message and exit 2 (bad input); CLI::RuntimeError(code) exits
// with `code` (e.g. 1 when a bench check fails).
#pragma once

namespace CLI {
class App;
}

namespace railvv::harness {

void add_list_command(CLI::App& app);
void add_bench_command(CLI::App& app);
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

}  // namespace railvv::harness
