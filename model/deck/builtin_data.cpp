#include "model/deck/builtin_data.hpp"

#include <stdexcept>

namespace railvv::deck {

std::filesystem::path builtin_rail_file(const std::filesystem::path& root, const std::string& name) {
  if (name == kBuiltinRail) return root / "references/rails/uic60_60E1.csv";
  throw std::invalid_argument("unknown built-in rail \"" + name + "\" (built-in: \"" + kBuiltinRail + "\")");
}

std::filesystem::path kalker_table_file(const std::filesystem::path& root) {
  return root / "references/contact/kalker_creep_coefficients.csv";
}

std::filesystem::path iso3095_spectrum_file(const std::filesystem::path& root) {
  return root / "references/excitation/iso3095_rail_roughness_limit.csv";
}

}  // namespace railvv::deck
