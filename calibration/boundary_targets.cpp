#include "calibration/boundary_targets.hpp"

#include <string>

#include "references/check_table.hpp"

namespace railvv::calibration_cases {

calibration::BoundaryTargets boundary_targets_from(const std::filesystem::path& file) {
  const references::CheckTable t = references::read_check_table(file);
  calibration::BoundaryTargets b;
  for (const std::string& q : calibration::BoundaryTargets::quantities()) {
    if (const references::CheckRow* row = t.find(q)) {
      if (!row->reference) throw references::ReferenceError(file.string() + ": row '" + q + "' has no numeric target");
      b.targets.emplace_back(q, *row->reference);
    }
  }
  if (b.targets.empty()) {
    throw references::ReferenceError(file.string() + ": no row names a boundary calibration target (outer_vertical_N, "
                                     "inner_vertical_N, lateral_sum_N, outer_longitudinal_N, inner_longitudinal_N)");
  }
  return b;
}

}  // namespace railvv::calibration_cases
