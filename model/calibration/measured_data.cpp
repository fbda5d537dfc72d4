#include "model/calibration/measured_data.hpp"

#include "model/parsing/name_table.hpp"
#include "model/parsing/parse_number.hpp"

#include <libfccp/csv.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace railvv::calibration {

namespace {

using Csv5 = io::CSVReader<5, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>,
                           io::throw_on_overflow, io::single_and_empty_line_comment<'#'>>;
using Csv3 = io::CSVReader<3, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>,
                           io::throw_on_overflow, io::single_and_empty_line_comment<'#'>>;

[[noreturn]] void fail(const std::filesystem::path& file, long line, const std::string& what) {
  throw MeasuredDataError(file.string() + ":" + std::to_string(line) + ": " + what);
}

double number(const std::string& text, const char* column, const std::filesystem::path& file,
              long line) {
  const std::optional<double> v = parsing::parse_finite(text);
  if (!v)
    fail(file, line, std::string("column '") + column + "': expected a finite number, got \"" +
                         text + "\"");
  return *v;
}

void require_file(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw MeasuredDataError(file.string() + ": file not found");
}

template <class Csv>
void require_column(const Csv& csv, const char* column, const std::filesystem::path& file,
                    const char* format) {
  if (!csv.has_column(column))
    fail(file, static_cast<long>(csv.get_file_line()),
         std::string("header: missing column '") + column + "' (expected " + format + ")");
}

// A cell naming a value of an enum's table; an empty cell is `absent`. `both` names a sweep's
// pair of values, never one row's, so it is refused like a misspelling.
template <class Enum, std::size_t N>
Enum parse_name(const std::string& text, const parsing::NameTable<Enum, N>& names, Enum absent, Enum both,
                const char* column, const std::filesystem::path& file, long line) {
  if (text.empty()) return absent;
  if (const std::optional<Enum> v = parsing::value_named(names, text); v && *v != both) return *v;
  std::string expected;
  for (const auto& [value, name] : names) {
    if (value != both) expected += (expected.empty() ? "" : " or ") + std::string(name);
  }
  fail(file, line, std::string("column '") + column + "': expected " + expected + ", got \"" + text + "\"");
}

geometry::Direction parse_direction(const std::string& text, const std::filesystem::path& file, long line) {
  return parse_name(text, geometry::kDirectionNames, geometry::Direction::vertical, geometry::Direction::both,
                    "direction", file, line);
}

track::ReceptancePosition parse_position(const std::string& text, const std::filesystem::path& file, long line) {
  return parse_name(text, track::kReceptancePositionNames, track::ReceptancePosition::mid_span,
                    track::ReceptancePosition::both, "position", file, line);
}

// Frequency checks shared by both readers: inside the model's range, increasing within a series.
void check_frequency(double f, const std::vector<double>& previous_in_series,
                     const std::string& series, const FrequencyLimits& limits,
                     const std::filesystem::path& file, long line) {
  std::ostringstream o;
  if (!(f > 0.0) || f > limits.max_Hz) {
    o << "f_Hz = " << f << " is outside the track model's range (0, " << limits.max_Hz
      << "] Hz (track.max_frequency_Hz)";
    fail(file, line, o.str());
  }
  if (!previous_in_series.empty() && !(f > previous_in_series.back())) {
    o << "f_Hz = " << f << " does not increase (previous " << series << " row: "
      << previous_in_series.back() << " Hz)";
    fail(file, line, o.str());
  }
}

}  // namespace

bool ReceptanceSeries::has_phase() const {
  for (const auto& p : points)
    if (!p.phase_deg) return false;
  return !points.empty();
}

std::size_t ReceptanceData::size() const {
  std::size_t n = 0;
  for (const auto& s : series) n += s.points.size();
  return n;
}

std::size_t DecayData::size() const {
  std::size_t n = 0;
  for (const auto& s : series) n += s.points.size();
  return n;
}

ReceptanceData read_receptance_csv(const std::filesystem::path& file, const FrequencyLimits& limits) {
  require_file(file);
  ReceptanceData data;
  data.file = file;
  constexpr const char* format = "f_Hz,receptance_m_per_N[,phase_deg][,position][,direction]";
  try {
    Csv5 csv(file.string());
    csv.read_header(io::ignore_missing_column | io::ignore_extra_column, "f_Hz",
                    "receptance_m_per_N", "phase_deg", "position", "direction");
    require_column(csv, "f_Hz", file, format);
    require_column(csv, "receptance_m_per_N", file, format);
    const bool has_phase = csv.has_column("phase_deg");
    std::string f, mag, phase, position, direction;
    std::vector<std::vector<double>> seen;  // frequencies per series, for the order check
    while (csv.read_row(f, mag, phase, position, direction)) {
      const long line = static_cast<long>(csv.get_file_line());
      ReceptancePoint p;
      p.line = static_cast<int>(line);
      p.f_Hz = number(f, "f_Hz", file, line);
      p.magnitude_m_per_N = number(mag, "receptance_m_per_N", file, line);
      if (!(p.magnitude_m_per_N > 0.0))
        fail(file, line, "column 'receptance_m_per_N': the magnitude must be > 0, got " + mag);
      if (has_phase) p.phase_deg = number(phase, "phase_deg", file, line);
      const auto pos = parse_position(csv.has_column("position") ? position : "", file, line);
      const auto dir = parse_direction(csv.has_column("direction") ? direction : "", file, line);
      std::size_t s = 0;
      while (s < data.series.size() &&
             !(data.series[s].position == pos && data.series[s].direction == dir))
        ++s;
      if (s == data.series.size()) {
        data.series.push_back({pos, dir, {}});
        seen.emplace_back();
      }
      check_frequency(p.f_Hz, seen[s],
                      std::string(track::to_string(pos)) + " " + geometry::name(dir), limits,
                      file, line);
      seen[s].push_back(p.f_Hz);
      data.series[s].points.push_back(p);
    }
  } catch (const io::error::base& e) {
    throw MeasuredDataError(file.string() + ": " + e.what());
  }
  if (data.series.empty()) throw MeasuredDataError(file.string() + ": no data rows");
  return data;
}

DecayData read_decay_csv(const std::filesystem::path& file, const FrequencyLimits& limits) {
  require_file(file);
  DecayData data;
  data.file = file;
  constexpr const char* format = "f_Hz,decay_dB_per_m[,direction]";
  try {
    Csv3 csv(file.string());
    csv.read_header(io::ignore_missing_column | io::ignore_extra_column, "f_Hz", "decay_dB_per_m",
                    "direction");
    require_column(csv, "f_Hz", file, format);
    require_column(csv, "decay_dB_per_m", file, format);
    std::string f, decay, direction;
    std::vector<std::vector<double>> seen;
    while (csv.read_row(f, decay, direction)) {
      const long line = static_cast<long>(csv.get_file_line());
      DecayPoint p;
      p.line = static_cast<int>(line);
      p.f_Hz = number(f, "f_Hz", file, line);
      p.decay_dB_per_m = number(decay, "decay_dB_per_m", file, line);
      if (!(p.decay_dB_per_m > 0.0))
        fail(file, line, "column 'decay_dB_per_m': a decay rate must be > 0, got " + decay);
      const auto dir = parse_direction(csv.has_column("direction") ? direction : "", file, line);
      std::size_t s = 0;
      while (s < data.series.size() && data.series[s].direction != dir) ++s;
      if (s == data.series.size()) {
        data.series.push_back({dir, {}});
        seen.emplace_back();
      }
      check_frequency(p.f_Hz, seen[s], geometry::name(dir), limits, file, line);
      seen[s].push_back(p.f_Hz);
      data.series[s].points.push_back(p);
    }
  } catch (const io::error::base& e) {
    throw MeasuredDataError(file.string() + ": " + e.what());
  }
  if (data.series.empty()) throw MeasuredDataError(file.string() + ": no data rows");
  return data;
}

MeasuredDataKind measured_data_kind(const std::filesystem::path& file) {
  require_file(file);
  std::ifstream in(file);
  std::string line;
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    if (line.find("receptance_m_per_N") != std::string::npos) return MeasuredDataKind::receptance;
    if (line.find("decay_dB_per_m") != std::string::npos) return MeasuredDataKind::decay;
    fail(file, n, "header: neither a receptance (f_Hz,receptance_m_per_N,...) nor a decay-rate "
                  "(f_Hz,decay_dB_per_m,...) file: \"" + line + "\"");
  }
  throw MeasuredDataError(file.string() + ": empty file (no header)");
}

}  // namespace railvv::calibration
