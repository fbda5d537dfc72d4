// build/railvv: the command line. Each subcommand lives in harness/commands/.
#include <CLI/CLI.hpp>

#include <iostream>

#include "harness/commands.hpp"
#include "model/io/atomic_file.hpp"

int main(int argc, char** argv) {
  railvv::io::remove_temporaries_on_signals();  // Ctrl-C leaves no temporary output behind
  CLI::App app{"railvv: verification and validation of wheelset-track interaction in curves"};
  app.require_subcommand(1);
  railvv::harness::add_list_command(app);
  railvv::harness::add_bench_command(app);
  railvv::harness::add_perf_command(app);
  railvv::harness::add_contact_table_command(app);
  railvv::harness::add_receptance_command(app);
  railvv::harness::add_simulate_command(app);
  railvv::harness::add_spectrum_command(app);
  railvv::harness::add_modes_command(app);
  railvv::harness::add_calibrate_command(app);
  railvv::harness::add_curving_command(app);
  railvv::harness::add_sweep_command(app, argc, argv);
  railvv::harness::add_consistent_reading_command(app, argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    // Bad input (a deck, a reference table, a data file): the message names the file and key.
    std::cerr << "railvv: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
