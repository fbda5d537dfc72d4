// The boundary calibration's targets read from a check table (references/<case id>.csv, the
// format of references/check_table.hpp): every row named like one of BoundaryTargets::quantities(),
// its reference value the target. The case layer's half of model/calibration/boundary_calibration.hpp,
// which knows nothing of check tables:
//
//   const calibration::BoundaryTargets t =
//       calibration_cases::boundary_targets_from(ctx.reference("validation/coupled/calibration.csv"));
#pragma once

#include <filesystem>

#include "model/calibration/boundary_calibration.hpp"

namespace railvv::calibration_cases {

// At least one row must name a quantity, and each such row needs a numeric reference:
// references::ReferenceError naming the file otherwise.
calibration::BoundaryTargets boundary_targets_from(const std::filesystem::path& check_table);

}  // namespace railvv::calibration_cases
