#include "model/simulation/agreement.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace railvv::simulation {

std::string ChannelAgreement::summary() const {
  std::ostringstream s;
  s << channel << ": peaks " << reference_peak << " (reference) / " << other_peak << " (" << 100.0 * peak_relative
    << " %), RMS difference " << rms_difference << " (" << 100.0 * rms_relative << " % of the reference's dynamic RMS "
    << reference_dynamic_rms << ")";
  return s.str();
}

ChannelAgreement agreement(const Signals& reference, const Signals& other, const std::string& channel) {
  const auto &a = reference[channel], &b = other[channel];
  const auto &ta = reference.time_s(), &tb = other.time_s();
  if (a.size() != b.size() || a.empty()) {
    throw std::invalid_argument("agreement of '" + channel + "': the runs have " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " samples");
  }
  for (std::size_t i = 0; i < ta.size(); ++i) {
    if (std::abs(ta[i] - tb[i]) > 1e-9) {
      throw std::invalid_argument("agreement of '" + channel + "': sample " + std::to_string(i) + " is at t = " +
                                  std::to_string(ta[i]) + " s and " + std::to_string(tb[i]) + " s");
    }
  }
  ChannelAgreement r;
  r.channel = channel;
  // The peak is the sample of largest magnitude, with its sign: a channel that is negative
  // throughout (a longitudinal creep force) peaks at its most negative value.
  const auto by_magnitude = [](double x, double y) { return std::abs(x) < std::abs(y); };
  r.reference_peak = *std::max_element(a.begin(), a.end(), by_magnitude);
  r.other_peak = *std::max_element(b.begin(), b.end(), by_magnitude);
  r.peak_relative = std::abs(r.other_peak - r.reference_peak) / std::abs(r.reference_peak);
  double mean = 0.0;
  for (double v : a) mean += v;
  mean /= a.size();
  double d2 = 0.0, a2 = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d2 += (b[i] - a[i]) * (b[i] - a[i]), a2 += (a[i] - mean) * (a[i] - mean);
  r.rms_difference = std::sqrt(d2 / a.size());
  r.reference_dynamic_rms = std::sqrt(a2 / a.size());
  r.rms_relative = r.rms_difference / r.reference_dynamic_rms;
  return r;
}

}  // namespace railvv::simulation
