// A bench report's results.json as the tests read it: the whole document, and one case's entry by
// its id.
//
//   const nlohmann::json r = railvv::test::results_of(report_dir);
//   const nlohmann::json* c = railvv::test::case_of(r, "verification/track/pinned-pinned");
#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace railvv::test {

inline nlohmann::json results_of(const std::filesystem::path& report) {
  std::ifstream in(report / "results.json");
  if (!in) throw std::runtime_error("no results.json in " + report.string());
  return nlohmann::json::parse(in);
}

// The entry of case `id`; nullptr when the report has none.
inline const nlohmann::json* case_of(const nlohmann::json& results, const std::string& id) {
  for (const auto& c : results["cases"])
    if (c["id"] == id) return &c;
  return nullptr;
}

}  // namespace railvv::test
