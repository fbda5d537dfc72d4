#include "harness/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace railvv::harness {

namespace {

// "4.2 s" below a minute, "3 min 07 s" above.
std::string duration_text(std::chrono::steady_clock::duration d) {
  const double s = std::chrono::duration<double>(d).count();
  char text[32];
  if (s < 59.95) {
    std::snprintf(text, sizeof text, "%.1f s", s);
  } else {
    const long whole = std::lround(s);
    std::snprintf(text, sizeof text, "%ld min %02ld s", whole / 60, whole % 60);
  }
  return text;
}

}  // namespace

ProgressOptions ProgressOptions::for_stderr() {
  ProgressOptions o;
  o.terminal = isatty(fileno(stderr)) != 0;
  winsize size{};
  if (o.terminal && ioctl(fileno(stderr), TIOCGWINSZ, &size) == 0 && size.ws_col > 0) o.width = size.ws_col;
  return o;
}

Progress::Progress(std::size_t total, ProgressOptions options)
    : total_(total), options_(options), last_plain_(Clock::now()) {}

Progress::~Progress() {
  if (options_.terminal && !options_.quiet) {
    std::fputs("\r\033[K", options_.out);
    std::fflush(options_.out);
  }
}

void Progress::started(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto now = Clock::now();
  running_[id] = {0.0, now};
  if (options_.terminal) {
    redraw_locked();
  } else {
    line_locked(counter_locked() + " start " + id);
  }
}

void Progress::advanced(const std::string& id, double fraction) {
  std::lock_guard lock(mutex_);
  const auto now = Clock::now();
  Running& r = running_.try_emplace(id, Running{0.0, now}).first->second;
  r.fraction = std::clamp(fraction, 0.0, 1.0);  // display only: a bar cannot pass its end
  if (options_.terminal) {
    redraw_locked();
  } else if (now - last_plain_ >= options_.plain_interval) {
    line_locked(counter_locked() + " running: " + running_locked(now));
  }
}

void Progress::finished(const std::string& id, const std::string& verdict) {
  std::lock_guard lock(mutex_);
  const auto now = Clock::now();
  std::string took;
  if (const auto it = running_.find(id); it != running_.end()) {
    took = "  " + duration_text(now - it->second.since);
    running_.erase(it);
  }
  ++done_;
  const std::size_t remain = total_ - std::min(done_, total_);
  std::string padded = verdict;
  padded.resize(std::max<std::size_t>(padded.size(), 5), ' ');
  line_locked(counter_locked() + " " + padded + " " + id + took +
              (remain > 0 ? ", " + std::to_string(remain) + " remain" : ""));
  redraw_locked();
}

// "[ 3/29]": done of the total, the count padded to the total's digits so that the ids line up.
std::string Progress::counter_locked() const {
  const int digits = static_cast<int>(std::to_string(total_).size());
  char text[64];
  std::snprintf(text, sizeof text, "[%*zu/%zu]", digits, done_, total_);
  return text;
}

// "a (40 %, 1 min 12 s), b (3.0 s)": every running case, its fraction once it has reported one,
// and with `now` how long it has run.
std::string Progress::running_locked(std::optional<Clock::time_point> now) const {
  std::string text;
  for (const auto& [id, r] : running_) {
    std::vector<std::string> about;
    if (r.fraction > 0.0) about.push_back(std::to_string(std::lround(100.0 * r.fraction)) + " %");
    if (now) about.push_back(duration_text(*now - r.since));
    if (!text.empty()) text += ", ";
    text += id;
    for (std::size_t i = 0; i < about.size(); ++i) text += (i == 0 ? " (" : ", ") + about[i];
    if (!about.empty()) text += ")";
  }
  return text;
}

void Progress::redraw_locked() {
  if (!options_.terminal || options_.quiet) return;
  double work = static_cast<double>(done_);
  for (const auto& [id, r] : running_) work += r.fraction;
  const double fraction = total_ ? std::min(work / static_cast<double>(total_), 1.0) : 1.0;
  constexpr int kBar = 20;
  const auto filled = static_cast<std::size_t>(std::lround(fraction * kBar));
  std::string line(kBar + 2, ' ');
  line.front() = '[';
  line.back() = ']';
  line.replace(1, filled, filled, '=');
  char counts[64];
  std::snprintf(counts, sizeof counts, " %zu/%zu done", done_, total_);
  line += counts;
  // Without times: the line is redrawn when a case reports, so a time on it would stand still.
  if (!running_.empty()) line += ", " + std::to_string(running_.size()) + " running: " + running_locked(std::nullopt);
  // One column short of the width: a line that fills it wraps on some terminals, and a wrapped
  // line is not redrawn in place.
  const std::size_t columns = std::max<std::size_t>(options_.width, 2) - 1;
  if (line.size() > columns) line = columns > 3 ? line.substr(0, columns - 3) + "..." : line.substr(0, columns);
  std::fprintf(options_.out, "\r\033[K%s", line.c_str());
  std::fflush(options_.out);
}

// A line that stays: on a terminal it replaces the redrawn line, which the next redraw puts below it.
void Progress::line_locked(const std::string& text) {
  if (options_.quiet) return;
  if (options_.terminal) std::fputs("\r\033[K", options_.out);
  std::fprintf(options_.out, "%s\n", text.c_str());
  std::fflush(options_.out);
  last_plain_ = Clock::now();
}

}  // namespace railvv::harness
