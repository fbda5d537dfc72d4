// Time histories of a run: named channels, each with its unit, sampled on one time base.
//
//   simulation::Signals s;
//   s.append_time(t);
//   s.append("outer_vertical_N", value);        // the unit is the name's suffix: N
//   s.write_csv("out/forces.csv");               // header t_s,outer_vertical_N,...; SI values
//
// Names follow docs/conventions.md#units-and-names: the unit is the last '_' suffix (t_s, f_Hz,
// outer_vertical_N, penetration_m; 1 for a ratio). A non-finite sample is refused where it is
// appended, with the channel and time named, so a diverging run never reaches a CSV as NaN.
#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/io/input_error.hpp"

namespace railvv::simulation {

class NonFiniteSample : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SignalsFileError : public InputError {
 public:
  using InputError::InputError;
};

class Signals {
 public:
  // A channel resolved once: what a run appends to at every output sample without building or
  // looking up its name. It points into this Signals' storage, so it stays valid while the Signals
  // lives, a move included (not in a copy).
  class Channel {
   public:
    Channel() = default;

   private:
    friend class Signals;
    Channel(const std::string* name, std::vector<double>* values) : name_(name), values_(values) {}
    const std::string* name_ = nullptr;
    std::vector<double>* values_ = nullptr;
  };

  void append_time(double t_s);
  // Appends to a channel (created on first use, kept in creation order); throws NonFiniteSample.
  void append(const std::string& name, double value);
  void append(Channel channel, double value);
  // The channel of that name, created (empty) on first use.
  Channel channel(const std::string& name);
  // Room for this many samples in the time base and every channel, those created later included,
  // so that appending them allocates nothing.
  void reserve(std::size_t samples);

  const std::vector<double>& time_s() const { return time_s_; }
  const std::vector<double>& operator[](const std::string& name) const;
  bool has(const std::string& name) const;
  const std::vector<std::string>& names() const { return order_; }
  std::size_t samples() const { return time_s_.size(); }
  // Of the uniform time base (what a spectrum needs; the run's output step may have been
  // rounded to a multiple of its time step). Throws std::logic_error with fewer than 2 samples.
  double sample_rate_Hz() const;
  // Every k-th sample from the first (a coarser output of the same run); k >= 1.
  Signals every(int k) const;

  // Throws std::logic_error when a channel is out of step with time.
  void write_csv(const std::filesystem::path& file) const;
  // A file write_csv wrote (or any CSV with a t_s column first and numeric cells); a missing file,
  // a short row or a cell that is not a finite number throws SignalsFileError naming file:line and
  // the column.
  static Signals read_csv(const std::filesystem::path& file);

 private:
  std::vector<double> time_s_;
  std::map<std::string, std::vector<double>> channels_;  // map nodes: stable for Channel
  std::vector<std::string> order_;
  std::size_t reserved_ = 0;
};

}  // namespace railvv::simulation
