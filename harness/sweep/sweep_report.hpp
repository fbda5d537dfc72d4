// A finished sweep's figures in its case's section of the bench report:
//
//   railvv bench --sweep build/sweeps/flat-tangent [--sweep ...]
//
// reads DIR/sweep.json for the case id and copies DIR/figures/* into the report's folder of that
// case (figures/<case slug>/sweep-<DIR name>/), listed after the case's own figures. A sweep of a
// case that did not run in this bench is reported in the case-less notes of the summary instead
// of silently dropped.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bench/case_result.hpp"

namespace railvv::harness::sweep {

// Returns one line per sweep that matched no case of `results` (empty when all did). Throws
// SweepError for a folder that is not a finished sweep.
std::vector<std::string> attach_sweep_figures(std::vector<CaseResult>& results,
                                              const std::vector<std::filesystem::path>& sweep_dirs,
                                              const std::filesystem::path& report_dir);

}  // namespace railvv::harness::sweep
