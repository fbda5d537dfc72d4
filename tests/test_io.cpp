#define BOOST_TEST_MODULE io
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "model/io/atomic_file.hpp"
#include "model/simulation/signals.hpp"

namespace fs = std::filesystem;
using namespace railvv;

namespace {

constexpr char kModule[] = "io";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

// A fresh, empty folder of this process's scratch folder.
fs::path empty_dir(const std::string& name) {
  const fs::path d = test::scratch_dir(kModule) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Runs `body` in a forked child and returns its waitpid status; the child ends with _exit(0)
// when the body returns, _exit(6) when it throws.
template <class F>
int in_child(F body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    try {
      body();
    } catch (...) {
      ::_exit(6);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(atomic_file)

BOOST_AUTO_TEST_CASE(the_target_changes_only_at_commit) {
  const fs::path dir = empty_dir("commit");
  const fs::path target = dir / "points.csv";
  std::ofstream(target) << "old\n";
  {
    io::AtomicFile out(target);
    out.stream() << "new\n";
    out.stream().flush();
    BOOST_TEST(slurp(target) == "old\n");
    BOOST_TEST(fs::exists(out.temporary()));
    BOOST_TEST(out.temporary().parent_path() == dir);  // same file system: rename(2) is atomic
    out.commit();
  }
  BOOST_TEST(slurp(target) == "new\n");
  BOOST_TEST(names_in(dir) == std::vector<std::string>{"points.csv"});
}

BOOST_AUTO_TEST_CASE(an_abandoned_file_leaves_the_target_and_no_temporary) {
  const fs::path dir = empty_dir("abandoned");
  const fs::path target = dir / "points.csv";
  std::ofstream(target) << "old\n";
  try {
    io::AtomicFile out(target);
    out.stream() << "half a ro";
    throw std::runtime_error("the run fails while writing");
  } catch (const std::runtime_error&) {
  }
  BOOST_TEST(slurp(target) == "old\n");
  BOOST_TEST(names_in(dir) == std::vector<std::string>{"points.csv"});
}

BOOST_AUTO_TEST_CASE(an_unwritable_folder_is_an_error_naming_the_target) {
  const fs::path target = test::scratch_dir(kModule) / "no" / "such" / "folder" / "points.csv";
  const std::string m = test::error_of<std::runtime_error>([&] { io::write_file_atomically(target, "x"); });
  BOOST_TEST(contains(m, target.string()), m);
}

BOOST_AUTO_TEST_CASE(a_signal_removes_the_temporaries_and_ends_the_process_as_the_signal_would) {
  for (int signal_number : {SIGINT, SIGTERM}) {
    const fs::path dir = empty_dir("signal-" + std::to_string(signal_number));
    const int status = in_child([&] {
      io::remove_temporaries_on_signals();
      io::AtomicFile done(dir / "done.csv");
      done.stream() << "whole\n";
      done.commit();
      io::AtomicFile first(dir / "first.csv"), second(dir / "second.csv");
      first.stream() << "half";
      first.stream().flush();
      second.stream().flush();
      if (names_in(dir).size() != 3u) ::_exit(3);  // both temporaries exist when the signal comes
      ::raise(signal_number);
      ::_exit(4);
    });
    BOOST_TEST_CONTEXT("signal " << signal_number) {
      BOOST_TEST(WIFSIGNALED(status));
      BOOST_TEST((WIFSIGNALED(status) && WTERMSIG(status) == signal_number));
      BOOST_TEST(names_in(dir) == std::vector<std::string>{"done.csv"});
    }
  }
}

BOOST_AUTO_TEST_CASE(an_ignored_signal_stays_ignored) {
  const int status = in_child([] {
    ::signal(SIGINT, SIG_IGN);
    io::remove_temporaries_on_signals();
    ::raise(SIGINT);
    ::_exit(5);
  });
  BOOST_TEST(WIFEXITED(status));
  BOOST_TEST(WEXITSTATUS(status) == 5);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(interrupted_run)

// A rigid wheelset on a short, coarse track: a cheap model with a long signals file (0.3 s at
// 20 kHz, 6001 rows of some thirty channels, several megabytes written after the run).
const char* kLongDeck = R"([run]
speed_kmh = 150.0
duration_s = 0.3
output_step_s = 5e-5

[wheelset]
model = "rigid"

[track]
sleepers = 10
max_frequency_Hz = 2000.0
)";
constexpr std::size_t kLongDeckRows = 6001;

BOOST_AUTO_TEST_CASE(simulate_to_the_end_writes_every_row) {
  const fs::path dir = empty_dir("complete");
  std::ofstream(dir / "long.toml") << kLongDeck;
  test::Process run({"simulate", (dir / "long.toml").string(), "--out", (dir / "out").string()}, dir / "log.txt");
  BOOST_REQUIRE_MESSAGE(run.exit_code() == 0, slurp(dir / "log.txt"));
  BOOST_TEST(simulation::Signals::read_csv(dir / "out" / "signals.csv").samples() == kLongDeckRows);
  for (const std::string& name : names_in(dir / "out")) BOOST_TEST(!contains(name, ".tmp"), name);
}

// SIGINT the moment the signals file starts to appear, i.e. while it is being written: what is
// left must be no signals.csv, or a whole one, and no temporary file.
BOOST_AUTO_TEST_CASE(simulate_interrupted_while_writing_leaves_no_torn_output) {
  const fs::path dir = empty_dir("interrupted");
  std::ofstream(dir / "long.toml") << kLongDeck;
  const fs::path out = dir / "out";
  test::Process run({"simulate", (dir / "long.toml").string(), "--out", out.string()}, dir / "log.txt");
  bool seen = false;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (!seen && run.running() && std::chrono::steady_clock::now() < give_up) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out, ec)) seen = seen || contains(e.path().filename().string(), "signals.csv");
    if (!seen) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  BOOST_REQUIRE_MESSAGE(seen, "simulate ended or hung before writing signals.csv: " + slurp(dir / "log.txt"));
  ::kill(run.pid(), SIGINT);
  const int status = run.wait();
  BOOST_TEST_MESSAGE("signals.csv seen; the run then " << (WIFSIGNALED(status) ? "ended by its signal" : "had already ended"));
  if (fs::exists(out / "signals.csv")) {
    BOOST_TEST(simulation::Signals::read_csv(out / "signals.csv").samples() == kLongDeckRows);
  }
  for (const std::string& name : names_in(out)) BOOST_TEST(!contains(name, ".tmp"), name);
  BOOST_TEST((WIFSIGNALED(status) ? WTERMSIG(status) == SIGINT : WEXITSTATUS(status) == 0));
}

BOOST_AUTO_TEST_SUITE_END()
