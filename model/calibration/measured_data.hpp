// Measured track data that a calibration fits, read from CSV files (fast-cpp-csv-parser):
//
//   receptance (hammer test, or `railvv receptance` output):
//     f_Hz,receptance_m_per_N[,phase_deg][,position][,direction]
//     position: mid_span | over_sleeper (default mid_span); direction: vertical | lateral
//     (default vertical). Rows of several positions/directions may be mixed; within each
//     (position, direction) the frequencies must increase strictly.
//   decay rate (EN 15461):
//     f_Hz,decay_dB_per_m[,direction]
//
//   calibration::FrequencyLimits lim{track_options.max_frequency_Hz};
//   calibration::ReceptanceData r = calibration::read_receptance_csv("hammer.csv", lim);
//   calibration::DecayData d = calibration::read_decay_csv("tdr.csv", lim);
//
// Lines starting with '#' are comments. Every error (missing column, a value that is not a finite
// number, a non-positive magnitude, a frequency that does not increase, a frequency outside the
// model's range (0, max_frequency_Hz]) is a MeasuredDataError naming the file and the line.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/geometry/direction.hpp"
#include "model/io/input_error.hpp"
#include "model/track/receptance_curve.hpp"

namespace railvv::calibration {

class MeasuredDataError : public InputError {
 public:
  using InputError::InputError;
};

// The frequencies the track model can be compared at: above 0 (a log-magnitude misfit and a
// decay rate need a dynamic response) and at most the highest rail mode kept.
struct FrequencyLimits {
  double max_Hz = 8000.0;
};

struct ReceptancePoint {
  double f_Hz = 0.0;
  double magnitude_m_per_N = 0.0;
  std::optional<double> phase_deg;
  int line = 0;  // in the file, for messages
};

// The rows of one (position, direction), in increasing frequency.
struct ReceptanceSeries {
  track::ReceptancePosition position = track::ReceptancePosition::mid_span;
  geometry::Direction direction = geometry::Direction::vertical;
  std::vector<ReceptancePoint> points;
  bool has_phase() const;
};

struct ReceptanceData {
  std::filesystem::path file;
  std::vector<ReceptanceSeries> series;  // in order of first appearance
  std::size_t size() const;
};

struct DecayPoint {
  double f_Hz = 0.0;
  double decay_dB_per_m = 0.0;
  int line = 0;
};

struct DecaySeries {
  geometry::Direction direction = geometry::Direction::vertical;
  std::vector<DecayPoint> points;
};

struct DecayData {
  std::filesystem::path file;
  std::vector<DecaySeries> series;
  std::size_t size() const;
};

ReceptanceData read_receptance_csv(const std::filesystem::path& file, const FrequencyLimits& limits);
DecayData read_decay_csv(const std::filesystem::path& file, const FrequencyLimits& limits);

// Which of the two a CSV holds.
enum class MeasuredDataKind { receptance, decay };

// The kind of a CSV, from its header (MeasuredDataError when it is neither).
MeasuredDataKind measured_data_kind(const std::filesystem::path& file);

}  // namespace railvv::calibration
