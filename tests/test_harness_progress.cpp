// harness::Progress as a reader sees it: in a log, which case runs and how many remain without a
// line per report of progress; on a terminal, a redrawn line that fits the width.
#define BOOST_TEST_MODULE harness_progress
#include <boost/test/unit_test.hpp>

#include <cstdio>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "harness/progress.hpp"

using railvv::harness::Progress;
using railvv::harness::ProgressOptions;

namespace {

// What a Progress wrote: its options write into a temporary file, read back once it is gone.
struct Captured {
  std::FILE* file = std::tmpfile();
  ProgressOptions options(bool terminal) const {
    ProgressOptions o;
    o.terminal = terminal;
    o.out = file;
    return o;
  }
  std::string text() const {
    std::fflush(file);
    std::rewind(file);
    std::string s;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) s.append(buffer, n);
    return s;
  }
  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::istringstream in(text());
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
  ~Captured() { std::fclose(file); }
};

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

BOOST_AUTO_TEST_SUITE(progress)

BOOST_AUTO_TEST_CASE(a_log_says_which_case_runs_and_how_many_remain) {
  Captured out;
  {
    Progress p(3, out.options(false));
    p.started("verification/a");
    p.started("verification/b");
    p.finished("verification/a", "PASS");
    p.finished("verification/b", "FAIL");
    p.started("validation/c");
    p.finished("validation/c", "PASS");
  }
  const auto lines = out.lines();
  BOOST_TEST_INFO(out.text());
  BOOST_TEST_REQUIRE(lines.size() == 6u);
  BOOST_TEST(lines[0] == "[0/3] start verification/a");
  BOOST_TEST(lines[1] == "[0/3] start verification/b");
  BOOST_TEST(has(lines[2], "[1/3] PASS  verification/a  "));
  BOOST_TEST(has(lines[2], " s, 2 remain"));
  BOOST_TEST(has(lines[3], "[2/3] FAIL  verification/b  "));
  BOOST_TEST(has(lines[3], ", 1 remain"));
  BOOST_TEST(lines[4] == "[2/3] start validation/c");
  // Nothing remains after the last: no "0 remain".
  BOOST_TEST(has(lines[5], "[3/3] PASS  validation/c  "));
  BOOST_TEST(!has(lines[5], "remain"));
  BOOST_TEST(!has(out.text(), "\r"));  // a log never gets a redrawn line
}

BOOST_AUTO_TEST_CASE(a_log_gets_no_line_per_report_of_progress) {
  Captured out;
  {
    ProgressOptions o = out.options(false);
    o.plain_interval = std::chrono::hours(1);
    Progress p(1, o);
    p.started("validation/long");
    for (int i = 1; i <= 10000; ++i) p.advanced("validation/long", i / 10000.0);
    p.finished("validation/long", "PASS");
  }
  BOOST_TEST_INFO(out.text());
  BOOST_TEST(out.lines().size() == 2u);  // its start and its end
}

BOOST_AUTO_TEST_CASE(a_quiet_log_line_names_the_running_cases_and_their_fractions) {
  Captured out;
  {
    ProgressOptions o = out.options(false);
    o.plain_interval = std::chrono::seconds(0);  // every report after a line may write one
    Progress p(4, o);
    p.started("validation/a");
    p.started("validation/b");
    p.advanced("validation/a", 0.4);
  }
  const auto lines = out.lines();
  BOOST_TEST_INFO(out.text());
  BOOST_TEST_REQUIRE(lines.size() == 3u);
  BOOST_TEST(has(lines[2], "[0/4] running: validation/a (40 %, "));
  BOOST_TEST(has(lines[2], "validation/b ("));
}

BOOST_AUTO_TEST_CASE(the_terminal_line_is_redrawn_within_the_width) {
  Captured out;
  {
    ProgressOptions o = out.options(true);
    o.width = 100;
    Progress p(2, o);
    p.started("verification/wheelset/a-case-with-a-rather-long-name");
    p.advanced("verification/wheelset/a-case-with-a-rather-long-name", 0.5);
    p.finished("verification/wheelset/a-case-with-a-rather-long-name", "PASS");
  }
  const std::string text = out.text();
  BOOST_TEST_INFO(text);
  // The finished case's line stays, whole, with what remains.
  BOOST_TEST(has(text, "[1/2] PASS  verification/wheelset/a-case-with-a-rather-long-name  "));
  BOOST_TEST(has(text, ", 1 remain\n"));
  // Each redraw: the cursor back to the start, the line cleared, at most width - 1 columns.
  std::size_t redraws = 0, cut = 0;
  for (std::size_t at = text.find("\r\033[K"); at != std::string::npos; at = text.find("\r\033[K", at + 1)) {
    const std::size_t from = at + 4;
    const std::size_t to = text.find_first_of("\r\n", from);
    const std::string drawn = text.substr(from, to == std::string::npos ? std::string::npos : to - from);
    if (drawn.empty() || drawn.front() != '[' || has(drawn, "PASS")) continue;
    ++redraws;
    BOOST_TEST(drawn.size() <= 99u, drawn);
    cut += drawn.size() == 99u && drawn.substr(96) == "...";
  }
  BOOST_TEST(redraws >= 2u);
  BOOST_TEST(cut >= 1u);  // the halfway line is longer than the width: cut, marked
  BOOST_TEST(has(text, "0/2 done, 1 running: verification/wheelset/a-case"));
  // The halfway report fills a quarter of the bar: 0.5 of the first of two cases.
  BOOST_TEST(has(text, "[=====               ] 0/2 done"));
}

BOOST_AUTO_TEST_CASE(quiet_writes_nothing) {
  Captured out;
  {
    ProgressOptions o = out.options(false);
    o.quiet = true;
    Progress p(1, o);
    p.started("a");
    p.advanced("a", 0.5);
    p.finished("a", "PASS");
  }
  BOOST_TEST(out.text().empty());
}

BOOST_AUTO_TEST_CASE(cases_on_several_threads_each_get_their_lines) {
  Captured out;
  constexpr int kCases = 40;
  {
    Progress p(kCases, out.options(false));
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&, t] {
        for (int i = t; i < kCases; i += 4) {
          const std::string id = "case/" + std::to_string(i);
          p.started(id);
          p.advanced(id, 0.5);
          p.finished(id, "PASS");
        }
      });
    }
    for (auto& t : threads) t.join();
  }
  int starts = 0, ends = 0;
  for (const auto& line : out.lines()) {
    starts += has(line, " start case/");
    ends += has(line, " PASS  case/");
  }
  BOOST_TEST(starts == kCases);
  BOOST_TEST(ends == kCases);
  BOOST_TEST(has(out.text(), "[40/40] PASS"));
}

BOOST_AUTO_TEST_SUITE_END()
