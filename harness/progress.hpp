// Progress of a long run on stderr: which cases are running and how many remain. Thread-safe:
// cases running on several threads report into one Progress.
//
// On a terminal, one line redrawn in place (a bar, done / total, how many run and which, with
// their fractions, cut to the terminal's width) below the lines of the finished cases. Otherwise (a CI
// log, a pipe) plain lines only, never a redrawn one: a line when a case starts, a line when it
// ends (verdict, its time, how many remain) and, when a case reports progress after nothing was
// written for `plain_interval`, one line with the running cases' fractions and times; so a log
// grows with the cases and the run's length, not with the reports of progress.
//
//   Progress progress(cases.size(), ProgressOptions::for_stderr());
//   progress.started(id);  progress.advanced(id, 0.4);  progress.finished(id, "PASS");
#pragma once

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace railvv::harness {

struct ProgressOptions {
  // Terminal or not; by default whether stderr is a terminal.
  bool terminal = false;
  bool quiet = false;                                 // print nothing
  std::chrono::seconds plain_interval{10};            // plain mode: the quiet time before a running line
  std::size_t width = 80;                             // terminal mode: the redrawn line's columns
  std::FILE* out = stderr;
  // Terminal or not and, on a terminal, its width, from stderr.
  static ProgressOptions for_stderr();
};

class Progress {
 public:
  Progress(std::size_t total, ProgressOptions options);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void started(const std::string& id);
  void advanced(const std::string& id, double fraction);
  void finished(const std::string& id, const std::string& verdict);

 private:
  using Clock = std::chrono::steady_clock;
  struct Running {
    double fraction = 0.0;
    Clock::time_point since;
  };
  std::string counter_locked() const;
  std::string running_locked(std::optional<Clock::time_point> now) const;
  void redraw_locked();
  void line_locked(const std::string& text);

  std::mutex mutex_;
  std::size_t total_;
  std::size_t done_ = 0;
  ProgressOptions options_;
  std::map<std::string, Running> running_;
  Clock::time_point last_plain_;
};

}  // namespace railvv::harness
