// Helpers shared by the unit tests: the message of an expected exception, the built-in data files,
// the coarse wheelset of the wheelset tests, a cache folder per test module, a scratch folder per test process for the files a test writes
// (removed when the module ends), and the railvv binary run as a child process.
//
// The cache folder is the one place that concurrent test processes (and two ctest runs at once)
// share, on purpose: an entry is keyed by its inputs and written whole under a temporary name
// (io::AtomicFile), so sharing it saves the modal analyses without any process seeing another's
// half-written file. Everything else a test writes goes under scratch_dir().
//
//   BOOST_TEST(railvv::test::error_of([] { parse(bad); }).find("line 3") != std::string::npos);
//   railvv::test::error_of<deck::DeckError>([] { ... });   // only that kind
//   track::TrackOptions o;  o.rail_file = railvv::test::builtin_rail_file();   // no deck: say the file
//   const auto model = CoupledModel::build(scenario, railvv::test::cache_dir("simulation"));
//
//   constexpr char kModule[] = "calibration";
//   using RemoveScratch = railvv::test::RemoveScratchAtEnd<kModule>;
//   BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);
//   std::ofstream(railvv::test::scratch_dir(kModule) / "bad.csv") << text;
//
//   railvv::test::Process run({"modes", deck, "--out", csv}, log);  // build/railvv, started now
//   std::system((railvv::test::railvv_binary() + " modes " + deck).c_str());
//   while (run.running()) { ... }                  // watch what it writes
//   BOOST_TEST(run.exit_code() == 0);
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "model/deck/builtin_data.hpp"
#include "model/deck/wheelset_deck.hpp"
#include "model/track/track_options.hpp"
#include "model/wheelset/wheelset_model.hpp"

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

// A path that ctest gives the test in its environment (CMakeLists.txt, RAILVV_TEST_ENVIRONMENT):
// given at run time rather than compiled in, so that a compiled test serves every checkout.
inline std::string environment_path(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0')
    throw std::runtime_error(std::string(name) + " is not set: run the tests through ctest (./railvv test)");
  return value;
}

// The railvv binary under test, and the source tree (its references/ and tests/).
inline std::string railvv_binary() { return environment_path("RAILVV_BINARY"); }
inline std::filesystem::path source_dir() { return environment_path("RAILVV_SOURCE_DIR"); }

// The built-in data under source_dir(), as a deck resolves it (model/deck/builtin_data.hpp), for the
// option structs a test builds without a deck.
inline std::filesystem::path builtin_rail_file() { return deck::builtin_rail_file(source_dir(), deck::kBuiltinRail); }
inline std::filesystem::path kalker_table_file() { return deck::kalker_table_file(source_dir()); }
// The built-in UIC60 section, read once per test executable.
inline const track::RailSection& uic60_section() {
  static const track::RailSection s = [] {
    track::TrackOptions o;
    o.rail_file = builtin_rail_file();
    return o.load_rail_section();
  }();
  return s;
}

// The default wheelset section on a coarse mesh, modes to max_frequency_Hz: for the tests of
// properties that hold on any mesh (the modal analysis in seconds, not minutes).
inline wheelset::WheelsetOptions coarse_wheelset(double max_frequency_Hz) {
  wheelset::WheelsetOptions o;
  o.section = source_dir() / deck::kDefaultWheelsetSection;
  o.max_frequency_Hz = max_frequency_Hz;
  o.mesh.element_size_m = 0.05;
  o.mesh.elements_across_thickness = 1.5;
  o.mesh.corner_refinement = 0.5;
  return o;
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

// The railvv binary (railvv_binary()) run as a child process with `args`, stdout and stderr into
// `log`, so that a test can watch it run, signal it and read how it ended. The destructor waits.
class Process {
 public:
  Process(const std::vector<std::string>& args, const std::filesystem::path& log) {
    std::vector<std::string> words{railvv_binary()};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {  // the child: only async-signal-safe calls until exec
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
      }
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  ~Process() { wait(); }

  pid_t pid() const { return pid_; }
  bool running() {
    if (ended_) return false;
    ended_ = ::waitpid(pid_, &status_, WNOHANG) == pid_;
    return !ended_;
  }
  // The waitpid status once it has ended.
  int wait() {
    if (!ended_) ended_ = ::waitpid(pid_, &status_, 0) == pid_;
    return status_;
  }
  // The exit code, or -1 when a signal ended it.
  int exit_code() {
    const int s = wait();
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool ended_ = false;
};

}  // namespace railvv::test
