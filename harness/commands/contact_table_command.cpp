// `railvv contact-table DECK.toml --out FILE.csv`: the contact table of the deck's [contact] on its
// own, one row per lateral position, wheel and active potential contact point.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <stdexcept>

#include "harness/commands.hpp"
#include "model/contact/conicity.hpp"
#include "model/contact/contact_table.hpp"
#include "model/deck/contact_deck.hpp"
#include "model/io/atomic_file.hpp"

namespace railvv::harness {

void add_contact_table_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("contact-table", "Write the wheel-rail contact table of a deck's [contact] as CSV");
  auto deck_file = std::make_shared<std::string>();
  auto out_file = std::make_shared<std::string>();
  cmd->add_option("deck", *deck_file, "Deck (TOML) with a [contact] table")->required();
  cmd->add_option("--out", *out_file, "Output CSV file")->required();
  cmd->callback([deck_file, out_file] {
    const deck::Deck d = deck::Deck::load(*deck_file);
    const contact::ContactOptions options = deck::read_contact_options(d.root());
    const contact::ContactTable table = contact::ContactTable::build(options);
    io::AtomicFile csv(*out_file);
    std::ostream& out = csv.stream();
    out.precision(10);
    out << "# " << table.summary() << "\n# " << options.summary() << "\n"
        << "# a_m, b_m, hertz_C_N_per_m1.5, approach_m at reference_load_N = " << options.reference_load_N
        << " N; y_m > 0 towards the outer rail; y_wheel_m from the taping line and y_rail_m from the rail "
           "top, both positive towards the field side\n";
    out << "y_m,wheel,point,gamma_rad,dR_m,y_wheel_m,y_rail_m,delta_m,a_m,b_m,hertz_C_N_per_m1.5,approach_m\n";
    for (const auto& row : table.rows()) {
      for (geometry::Side w : geometry::kSides) {
        for (const auto& p : row.wheels[geometry::index(w)].points) {
          if (!p.active) continue;
          out << row.y_m << "," << geometry::name(w) << "," << contact::to_string(p.kind) << ","
              << p.gamma_rad << "," << p.dR_m << "," << p.y_wheel_m << "," << p.y_rail_m << ","
              << p.delta_m << "," << p.a_ref_m << "," << p.b_ref_m << "," << p.hertz_C << ","
              << p.approach_ref_m << "\n";
        }
      }
    }
    csv.commit();
    std::cout << table.summary() << "\n";
    if (table.lateral_max_m() >= 0.003 && table.lateral_min_m() <= -0.003) {
      std::cout << "equivalent conicity at 3 mm: " << contact::equivalent_conicity(table, 0.003) << "\n";
    }
    std::cout << "wrote " << *out_file << "\n";
  });
}

}  // namespace railvv::harness
