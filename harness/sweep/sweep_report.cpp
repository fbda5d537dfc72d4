#include "harness/sweep/sweep_report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

#include "harness/sweep/sweep.hpp"

namespace railvv::harness::sweep {

std::vector<std::string> attach_sweep_figures(std::vector<CaseResult>& results,
                                              const std::vector<std::filesystem::path>& sweep_dirs,
                                              const std::filesystem::path& report_dir) {
  std::vector<std::string> unmatched;
  for (const auto& dir : sweep_dirs) {
    std::ifstream in(dir / "sweep.json");
    if (!in) throw SweepError("--sweep " + dir.string() + ": no sweep.json (not a sweep's output folder)");
    std::string case_id;
    try {
      case_id = nlohmann::json::parse(in).at("command").at("case").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      throw SweepError("--sweep " + dir.string() + ": sweep.json without its command's case (" + e.what() + ")");
    }
    auto c = std::find_if(results.begin(), results.end(), [&](const CaseResult& r) { return r.id == case_id; });
    if (c == results.end()) {
      unmatched.push_back("sweep " + dir.string() + " is of " + case_id + ", which did not run in this bench");
      continue;
    }
    const auto figures = dir / "figures";
    if (!std::filesystem::is_directory(figures)) throw SweepError("--sweep " + dir.string() + ": no figures/ (run it without --no-figures)");
    const auto target = report_dir / "figures" / slug(case_id) / ("sweep-" + std::filesystem::absolute(dir).lexically_normal().filename().string());
    std::filesystem::create_directories(target);
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(figures)) {
      if (entry.is_regular_file()) files.push_back(entry.path());
    }
    // PNG before SVG of each figure, as the report lists a case's own figures.
    std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
      return a.stem() != b.stem() ? a.stem() < b.stem() : a.extension() == ".png";
    });
    for (const auto& f : files) {
      std::filesystem::copy_file(f, target / f.filename(), std::filesystem::copy_options::overwrite_existing);
      c->figure_files.push_back(std::filesystem::relative(target / f.filename(), report_dir).string());
    }
  }
  return unmatched;
}

}  // namespace railvv::harness::sweep
