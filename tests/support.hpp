// Helpers shared by the unit tests: the message of an expected exception, a scratch cache folder
// per test module (the wheelset's modal cache is keyed by its inputs, so modules may share nothing
// but the folder's name), and a scratch folder per test process for the files a test writes,
// removed when the module ends.
//
//   BOOST_TEST(railvv::test::error_of([] { parse(bad); }).find("line 3") != std::string::npos);
//   railvv::test::error_of<deck::DeckError>([] { ... });   // only that kind
//   const auto model = CoupledModel::build(scenario, railvv::test::cache_dir("simulation"));
//
//   constexpr char kModule[] = "calibration";
//   using RemoveScratch = railvv::test::RemoveScratchAtEnd<kModule>;
//   BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);
//   std::ofstream(railvv::test::scratch_dir(kModule) / "bad.csv") << text;
#pragma once

#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <system_error>
#include <unistd.h>

namespace railvv::test {

// What `f` throws as an Error (its what()), or "" when it returns; any other exception
// propagates, so a test of one error kind fails on another.
template <class Error = std::exception>
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

inline std::filesystem::path cache_dir(const std::string& module) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("railvv-test-" + module + "-cache");
  std::filesystem::create_directories(p);
  return p;
}

// The process's own folder (ctest runs a module's suites as concurrent processes, so the pid is in
// the name); scratch_dir() creates it on first use.
inline std::filesystem::path scratch_path(const std::string& module) {
  return std::filesystem::temp_directory_path() / ("railvv-test-" + module + "-scratch-" + std::to_string(::getpid()));
}

inline std::filesystem::path scratch_dir(const std::string& module) {
  const std::filesystem::path p = scratch_path(module);
  std::filesystem::create_directories(p);
  return p;
}

// A Boost.Test global fixture that removes the module's scratch folder when the module ends.
template <const char* kModule>
struct RemoveScratchAtEnd {
  ~RemoveScratchAtEnd() {
    std::error_code ignored;  // nothing to report at exit: a left folder is only untidy
    std::filesystem::remove_all(scratch_path(kModule), ignored);
  }
};

}  // namespace railvv::test
