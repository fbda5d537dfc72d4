#include "model/simulation/work_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "model/io/input_error.hpp"
#include "model/track/cyclic_rail.hpp"

namespace railvv::simulation {

namespace {

// A ring of at most this many modes is counted whole; a longer one from a ring this size.
constexpr double kProbeModes = 1e5;
// The paper's ring (42 m to 8 kHz) holds 1662 modes; the first probe is shortened in proportion
// to a higher cut-off, so that it holds no more than a few thousand modes whatever the deck asks.
constexpr double kFirstProbeLength_m = 42.0;
constexpr double kPaperCutoff_Hz = 8000.0;

// The per-unit costs of the header's table.
constexpr double kReceptanceSecondsPerMode = 8e-9;
constexpr double kReceptanceSecondsPerSleeper = 0.55e-6;
constexpr double kResidualSecondsPerTerm = 55e-9;
constexpr double kReceptanceBytesPerMode = 80.0;
constexpr double kRunSecondsPerMode = 2.5e-9;
constexpr double kRunSecondsPerSleeper = 0.16e-6;
constexpr double kRunSecondsFixed = 3e-6;
constexpr double kReferenceIntegratorFactor = 13.0;
constexpr double kRunBytesPerMode = 256.0;
constexpr double kRunBytesPerSleeper = 1024.0;
constexpr double kSignalChannels = 29.0;  // the columns of signals.csv
// The paper's run: 0.2 s at the 0.1 ms output step; the default steps on the paper's model
// (simulation.hpp: an eighth of the stability limit, and three times that for the fast path).
constexpr double kPaperDuration_s = 0.2;
constexpr double kPaperReferenceStep_s = 4.6e-6;
constexpr double kPaperFastStep_s = 13.9e-6;

struct RailCount {
  double modes = 0.0;
  double max_wavenumber_index = 0.0;  // of any family: the residual flexibility's terms follow it
};

double outer_rail_length_m(const track::TrackOptions& o, const track::Curve& curve) {
  return o.sleepers * o.sleeper_spacing_m * curve.rail_length_factor(track::Side::outer, o.rail_half_distance_m);
}

RailCount count_on_ring(const track::RailSection& section, double length_m, double max_frequency_Hz) {
  const track::CyclicRail rail(section, length_m, max_frequency_Hz, 0.0);
  int n = 0;
  for (track::Family f : track::kFamilies) n = std::max(n, rail.max_wavenumber_index(f));
  return {static_cast<double>(rail.mode_count()), static_cast<double>(n)};
}

// The model's count on the deck's ring, or on a probe ring scaled to it (header).
RailCount count_rail(const track::TrackOptions& o, const track::Curve& curve, const track::RailSection& section) {
  const double length = outer_rail_length_m(o, curve);
  const double first = std::min(length, kFirstProbeLength_m * std::min(1.0, kPaperCutoff_Hz / o.max_frequency_Hz));
  const RailCount probe = count_on_ring(section, first, o.max_frequency_Hz);
  if (first == length) return probe;
  const double second = std::min(length, first * kProbeModes / probe.modes);
  const RailCount c = second > first ? count_on_ring(section, second, o.max_frequency_Hz) : probe;
  const double used = second > first ? second : first;
  if (used == length) return c;
  return {std::round(c.modes * length / used), std::round(c.max_wavenumber_index * length / used)};
}

std::string times_paper(double count, double paper) {
  std::ostringstream s;
  s.precision(3);
  s << count / paper << " times the paper's";
  return s.str();
}

// The counts of the track that are far beyond the paper's, each naming its key.
void warn_track(WorkEstimate& e, const track::TrackOptions& o) {
  const track::TrackOptions paper;
  if (e.sleepers > kFarBeyondPaper * paper.sleepers) {
    std::ostringstream ring;
    ring.precision(3);
    ring << e.sleepers * o.sleeper_spacing_m / 1e3 << " km";
    e.beyond_paper.push_back({"track.sleepers", std::to_string(e.sleepers) + " sleepers (a ring of " + ring.str() + "), " +
                                                    times_paper(e.sleepers, paper.sleepers) + " " +
                                                    std::to_string(paper.sleepers) + ": the work grows with them"});
  }
  if (e.rail_modes_per_rail > kFarBeyondPaper * e.paper_rail_modes_per_rail) {
    const bool sleepers = e.sleepers > kFarBeyondPaper * paper.sleepers;
    e.beyond_paper.push_back({sleepers ? "track.sleepers" : "track.max_frequency_Hz",
                              std::to_string(e.rail_modes_per_rail) + " rail modes per rail, " +
                                  times_paper(e.rail_modes_per_rail, e.paper_rail_modes_per_rail) + " " +
                                  std::to_string(e.paper_rail_modes_per_rail) +
                                  " (the modes grow with track.sleepers and track.max_frequency_Hz)"});
  }
}

// Fills the track's counts, keys and warnings into `e`; returns the rails' count for the costs.
RailCount start_track(WorkEstimate& e, const track::TrackOptions& o, const track::Curve& curve) {
  const track::RailSection section = o.load_rail_section();
  const RailCount rail = count_rail(o, curve, section);
  track::TrackOptions paper;
  paper.rail = o.rail;
  paper.rail_file = o.rail_file;
  e.rail_modes_per_rail = static_cast<long>(rail.modes);
  e.paper_rail_modes_per_rail = static_cast<long>(count_rail(paper, track::Curve{}, section).modes);
  e.sleepers = o.sleepers;
  // The rails' modes dominate the memory of both works; they grow with either key.
  e.memory_key = o.sleepers > track::TrackOptions{}.sleepers ? "track.sleepers" : "track.max_frequency_Hz";
  e.memory_remedy = "fewer track.sleepers or a lower track.max_frequency_Hz";
  warn_track(e, o);
  return rail;
}

std::string bytes_text(double bytes) {
  std::ostringstream s;
  s.precision(3);
  if (bytes >= 1e9) s << bytes / 1e9 << " GB";
  else s << bytes / 1e6 << " MB";
  return s.str();
}

std::string seconds_text(double seconds) {
  std::ostringstream s;
  s.precision(2);
  if (seconds >= 3600.0) s << seconds / 3600.0 << " h";
  else if (seconds >= 60.0) s << seconds / 60.0 << " min";
  else s << seconds << " s";
  return s.str();
}

}  // namespace

long rail_modes_per_rail(const track::TrackOptions& options, const track::Curve& curve, const track::RailSection& section) {
  return static_cast<long>(count_rail(options, curve, section).modes);
}

WorkEstimate estimate_track_receptance(const track::TrackOptions& options, const track::Curve& curve,
                                       const track::ReceptanceOptions& r) {
  WorkEstimate e;
  const RailCount rail = start_track(e, options, curve);
  const long positions = r.position == track::ReceptancePosition::both ? 2 : 1;
  const long directions = r.direction == geometry::Direction::both ? 2 : 1;
  e.frequencies = static_cast<long>(r.points) * positions * directions;
  e.output_rows = e.frequencies;
  const double modes = 2.0 * rail.modes;  // both rails
  // The residual flexibility's terms: per rail, family and order, kResidualWavenumberFactor per n kept.
  const double residual_terms = options.residual_flexibility
                                    ? 2.0 * 3.0 * 2.0 * track::CyclicRail::kResidualWavenumberFactor * (rail.max_wavenumber_index + 1.0)
                                    : 0.0;
  e.seconds = e.frequencies * (kReceptanceSecondsPerMode * modes + kReceptanceSecondsPerSleeper * e.sleepers) +
              positions * directions * kResidualSecondsPerTerm * residual_terms;
  e.memory_bytes = modes * (sizeof(track::RailMode) + kReceptanceBytesPerMode) +
                   sizeof(double) * track::CyclicRail::kResidualWavenumberFactor * (rail.max_wavenumber_index + 1.0) +
                   e.output_rows * sizeof(track::ReceptanceRow);
  return e;
}

WorkEstimate estimate_run(const Scenario& s) {
  WorkEstimate e;
  const RailCount rail = start_track(e, s.track, s.curve);
  const double paper_step = s.run.integrator == Integrator::reference ? kPaperReferenceStep_s : kPaperFastStep_s;
  e.steps = static_cast<long>(std::ceil(s.run.duration_s / s.run.time_step_s.value_or(paper_step)));
  e.output_rows = static_cast<long>(std::floor(s.run.duration_s / s.run.output_step_s)) + 1;
  const double modes = 2.0 * rail.modes;
  const double per_step = kRunSecondsFixed + kRunSecondsPerMode * modes + kRunSecondsPerSleeper * e.sleepers;
  e.seconds = e.steps * per_step * (s.run.integrator == Integrator::reference ? kReferenceIntegratorFactor : 1.0);
  const double track_bytes = modes * (sizeof(track::RailMode) + kRunBytesPerMode) + e.sleepers * kRunBytesPerSleeper;
  const double signal_bytes = e.output_rows * kSignalChannels * sizeof(double);
  e.memory_bytes = track_bytes + signal_bytes;
  if (signal_bytes > track_bytes) {
    e.memory_key = "run.duration_s";
    e.memory_remedy = "a shorter run.duration_s or a longer run.output_step_s";
  }
  const double paper_steps = kPaperDuration_s / paper_step;
  if (e.steps > kFarBeyondPaper * paper_steps) {
    e.beyond_paper.push_back({s.run.time_step_s ? "run.time_step_s" : "run.duration_s",
                              std::to_string(e.steps) + " steps, " + times_paper(e.steps, paper_steps) + " 0.2 s run"});
  }
  return e;
}

std::string WorkEstimate::summary() const {
  std::ostringstream s;
  s << "work: " << rail_modes_per_rail << " rail modes per rail (the paper's model " << paper_rail_modes_per_rail << "), "
    << sleepers << " sleepers";
  if (frequencies > 0) s << ", " << frequencies << " frequencies";
  if (steps > 0) s << ", " << steps << " steps";
  s << ", " << output_rows << " output rows; about " << bytes_text(memory_bytes) << " and " << seconds_text(seconds)
    << " (one core, an idle machine)";
  return s.str();
}

std::optional<double> available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string key;
    double kib = 0.0;
    if (fields >> key >> kib && key == "MemAvailable:") return kib * 1024.0;  // "MemAvailable:  1234 kB"
  }
  return std::nullopt;
}

void refuse_beyond_memory(const WorkEstimate& e, std::optional<double> available_bytes, const std::string& deck_file) {
  if (!available_bytes || e.memory_bytes <= *available_bytes) return;
  throw InputError(deck_file, e.memory_key,
                   "the work needs about " + bytes_text(e.memory_bytes) + ", more than the " + bytes_text(*available_bytes) +
                       " this machine has available (" + e.summary() + "); give " + e.memory_remedy);
}

}  // namespace railvv::simulation
