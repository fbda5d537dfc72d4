// How closely one run follows another on the same time base: per channel, the peaks and the RMS
// of the difference. The fast integration path is checked against the reference path with it
// (verification/simulation/fast-path-agreement, `railvv perf --only 'fast-path/*'`).
//
//   ChannelAgreement a = agreement(reference.signals, fast.signals, "outer_vertical_N");
//   a.peak_relative;   // |peak(fast) - peak(ref)| / |peak(ref)|
//   a.rms_relative;    // RMS(fast - ref) / RMS(ref - mean(ref)): against the dynamic part
#pragma once

#include <string>

#include "model/simulation/signals.hpp"

namespace railvv::simulation {

struct ChannelAgreement {
  std::string channel;
  double reference_peak = 0.0, other_peak = 0.0;  // the samples of largest magnitude, signed
  double peak_relative = 0.0;
  double rms_difference = 0.0;   // in the channel's unit
  double reference_dynamic_rms = 0.0;
  double rms_relative = 0.0;
  std::string summary() const;
};

// Throws std::invalid_argument when the runs' time bases differ.
ChannelAgreement agreement(const Signals& reference, const Signals& other, const std::string& channel);

}  // namespace railvv::simulation
