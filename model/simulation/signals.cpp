#include "model/simulation/signals.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/io/atomic_file.hpp"
#include "model/parsing/parse_number.hpp"

namespace railvv::simulation {

void Signals::append_time(double t_s) {
  if (!std::isfinite(t_s)) {
    throw NonFiniteSample("non-finite time after t = " +
                          (time_s_.empty() ? std::string("start") : std::to_string(time_s_.back()) + " s"));
  }
  time_s_.push_back(t_s);
}

Signals::Channel Signals::channel(const std::string& name) {
  auto [it, created] = channels_.try_emplace(name);
  if (created) {
    order_.push_back(name);
    it->second.reserve(reserved_);
  }
  return Channel(&it->first, &it->second);
}

void Signals::append(Channel channel, double value) {
  if (!std::isfinite(value)) {
    std::ostringstream s;
    s << "channel '" << *channel.name_ << "' is not finite (" << value << ") at t = "
      << (time_s_.empty() ? 0.0 : time_s_.back()) << " s";
    throw NonFiniteSample(s.str());
  }
  channel.values_->push_back(value);
}

void Signals::append(const std::string& name, double value) { append(channel(name), value); }

void Signals::reserve(std::size_t samples) {
  reserved_ = samples;
  time_s_.reserve(samples);
  for (auto& [name, values] : channels_) values.reserve(samples);
}

const std::vector<double>& Signals::operator[](const std::string& name) const {
  const auto it = channels_.find(name);
  if (it == channels_.end()) throw std::out_of_range("no channel '" + name + "'");
  return it->second;
}

bool Signals::has(const std::string& name) const { return channels_.count(name) != 0; }

void Signals::write_csv(const std::filesystem::path& file) const {
  for (const auto& name : order_) {
    if (channels_.at(name).size() != time_s_.size()) {
      throw std::logic_error("channel '" + name + "' has " + std::to_string(channels_.at(name).size()) + " samples for " +
                             std::to_string(time_s_.size()) + " times");
    }
  }
  if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
  io::AtomicFile csv(file);
  std::ostream& out = csv.stream();
  out << "t_s";
  for (const auto& name : order_) out << "," << name;
  out << "\n";
  // Ten significant digits, as printf's %.10g (std::to_chars' general format at a precision is
  // that by definition); a row formatted in a buffer and the channels looked up once, so that a
  // long run's file (10^5..10^6 rows of 28 channels) writes in a fraction of its stream formatting.
  std::vector<const std::vector<double>*> columns;
  for (const auto& name : order_) columns.push_back(&channels_.at(name));
  std::string row;
  char number[32];
  auto append = [&](double v) {
    const std::to_chars_result r = std::to_chars(number, number + sizeof number, v, std::chars_format::general, 10);
    row.append(number, r.ptr);
  };
  for (std::size_t i = 0; i < time_s_.size(); ++i) {
    row.clear();
    append(time_s_[i]);
    for (const std::vector<double>* c : columns) {
      row += ',';
      append((*c)[i]);
    }
    row += '\n';
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
  csv.commit();
}

Signals Signals::read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw SignalsFileError(file.string() + ": cannot open the signals file");
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    return cells;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  if (header.empty() || header.front() != "t_s") {
    throw SignalsFileError(file.string() + ":1: the header must start with t_s (a signals.csv of railvv simulate)");
  }
  Signals s;
  for (long number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) {
      throw SignalsFileError(file.string() + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) +
                             " cells for the header's " + std::to_string(header.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::optional<double> v = parsing::parse_finite(cells[c]);
      if (!v) {
        throw SignalsFileError(file.string() + ":" + std::to_string(number) + ": column '" + header[c] +
                               "': expected a finite number, got '" + cells[c] + "'");
      }
      if (c == 0) {
        s.append_time(*v);
      } else {
        s.append(header[c], *v);
      }
    }
  }
  if (s.samples() == 0) throw SignalsFileError(file.string() + ": no data rows");
  return s;
}

double Signals::sample_rate_Hz() const {
  if (time_s_.size() < 2) throw std::logic_error("Signals::sample_rate_Hz: fewer than two samples");
  return static_cast<double>(time_s_.size() - 1) / (time_s_.back() - time_s_.front());
}

Signals Signals::every(int k) const {
  if (k < 1) throw std::invalid_argument("Signals::every: k = " + std::to_string(k) + ", expected >= 1");
  Signals out;
  for (std::size_t i = 0; i < time_s_.size(); i += k) {
    out.append_time(time_s_[i]);
    for (const std::string& name : order_) out.append(name, (*this)[name][i]);
  }
  return out;
}

}  // namespace railvv::simulation
