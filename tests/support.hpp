// Helpers shared by the unit tests: the message of an expected exception, and a scratch cache
// folder per test module (the wheelset's modal cache is keyed by its inputs, so modules may share
// nothing but the folder's name).
//
//   BOOST_TEST(railvv::test::error_of([] { parse(bad); }).find("line 3") != std::string::npos);
//   railvv::test::error_of<deck::DeckError>([] { ... });   // only that kind
//   const auto model = CoupledModel::build(scenario, railvv::test::cache_dir("simulation"));
#pragma once

#include <exception>
#include <filesystem>
#include <functional>
#include <string>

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

}  // namespace railvv::test
