// `railvv modes DECK.toml --out FILE.csv [--vtk FILE.vtk]`: the free-free modes of the deck's [wheelset]
// (built or loaded from the modal-model cache); CSV columns mode,f_Hz,n,type with mode the 1-based
// position in the modal coordinates q (a pair with n >= 1 appears twice: its cosine and sine sets).
// --vtk writes the revolved mesh (linear wedges, 36 angles) with the first --vtk-modes mode shapes as
// point vectors, a legacy VTK file for ParaView.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "harness/commands.hpp"
#include "model/deck/deck.hpp"
#include "model/deck/wheelset_deck.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/input_error.hpp"
#include "model/wheelset/harmonic_field.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace railvv::harness {
namespace {

void write_vtk(const wheelset::WheelsetModel& model, int modes, const std::string& file) {
  const auto& b = model.basis();
  const auto& m = b.mesh;
  const int angles = 36, nodes = m.corner_nodes;  // corners only: linear wedges
  io::AtomicFile vtk(file);
  std::ostream& out = vtk.stream();
  out << "# vtk DataFile Version 3.0\nrailvv wheelset modes\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << angles * nodes << " double\n" << std::setprecision(9);
  for (int k = 0; k < angles; ++k)
    for (int p = 0; p < nodes; ++p)
      out << wheelset::spatial_point(m.nodes[p].x(), m.nodes[p].y(), 2.0 * M_PI * k / angles).transpose() << "\n";
  const std::size_t cells = m.triangles.size() * angles;
  out << "CELLS " << cells << " " << cells * 7 << "\n";
  for (int k = 0; k < angles; ++k)
    for (const auto& t : m.triangles) {
      const int a = k * nodes, c = ((k + 1) % angles) * nodes;
      out << "6 " << a + t[0] << " " << a + t[1] << " " << a + t[2] << " " << c + t[0] << " " << c + t[1] << " "
          << c + t[2] << "\n";
    }
  out << "CELL_TYPES " << cells << "\n";
  for (std::size_t i = 0; i < cells; ++i) out << "13\n";
  out << "POINT_DATA " << angles * nodes << "\n";
  for (int i = 0; i < std::min<int>(modes, model.mode_count()); ++i) {
    const auto& md = b.modes[i];
    out << "VECTORS mode_" << i + 1 << "_" << static_cast<int>(std::lround(md.frequency_Hz)) << "Hz double\n";
    for (int k = 0; k < angles; ++k) {
      const Eigen::Matrix3d Q = wheelset::angular_factor(md.n, md.s, 2.0 * M_PI * k / angles, 0);
      for (int p = 0; p < nodes; ++p)
        out << (Q * b.shapes[md.shape].amplitude.segment<3>(3 * p)).transpose() << "\n";
    }
  }
  vtk.commit();
}

}  // namespace

void add_modes_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("modes", "Free-free modes of the deck's wheelset, as CSV");
  auto deck_file = std::make_shared<std::string>();
  auto out_file = std::make_shared<std::string>();
  auto cache_dir = std::make_shared<std::string>((deck::source_dir() / "build" / "cache").string());
  cmd->add_option("deck", *deck_file, "Deck (TOML) with a [wheelset] table")->required();
  cmd->add_option("--out", *out_file, "Output CSV")->required();
  cmd->add_option("--cache", *cache_dir, "Modal-model cache folder (empty: no cache)")->capture_default_str();
  auto vtk_file = std::make_shared<std::string>();
  auto vtk_modes = std::make_shared<int>(30);
  cmd->add_option("--vtk", *vtk_file, "Also write the mode shapes as a legacy VTK file (ParaView)");
  cmd->add_option("--vtk-modes", *vtk_modes, "Number of modes in the VTK file")->capture_default_str();
  cmd->callback([deck_file, out_file, cache_dir, vtk_file, vtk_modes] {
    const deck::Deck d = deck::Deck::load(*deck_file);
    const wheelset::WheelsetOptions options = deck::read_wheelset_options(d.root());
    const wheelset::WheelsetModel model = [&] {
      try {
        return wheelset::WheelsetModel::build(options, *cache_dir);
      } catch (const wheelset::WheelsetError& e) {
        throw InputError(*deck_file + ": " + e.what());
      }
    }();
    io::AtomicFile csv(*out_file);
    std::ostream& out = csv.stream();
    out << "mode,f_Hz,n,type\n" << std::setprecision(10);
    const auto& modes = model.basis().modes;
    for (std::size_t i = 0; i < modes.size(); ++i)
      out << i + 1 << ',' << modes[i].frequency_Hz << ',' << modes[i].n << ',' << modes[i].type << '\n';
    csv.commit();
    std::cout << model.summary() << "\nwrote " << modes.size() << " modes to " << *out_file << "\n";
    if (!vtk_file->empty()) {
      write_vtk(model, *vtk_modes, *vtk_file);
      std::cout << "wrote the first " << std::min<int>(*vtk_modes, model.mode_count()) << " mode shapes to " << *vtk_file << "\n";
    }
  });
}

}  // namespace railvv::harness
