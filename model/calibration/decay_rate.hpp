// The track decay rate (EN 15461) computed from the track model: how fast rail vibration dies
// away along the rail, in dB/m, per frequency.
//
//   calibration::DecayRate tdr(track, geometry::Direction::vertical);
//   double dr = tdr.at(1000.0);                          // dB/m
//
// Definition (EN 15461:2008+A1:2010; Jones, Thompson & Diehl, J. Sound Vib. 293 (2006) 485):
//     DR = 10 log10(e^2) / (2 sum_n |A(x_n)|^2 / |A(x_0)|^2 dx_n) = 4.343 / sum_n (...) dx_n
// with A(x_n) the transfer receptance (or mobility, accelerance: the ratio is the same) from a
// force at x_0 to the response at x_n on the same rail. For a single wave |A| ~ exp(-beta x) the
// sum is the integral of exp(-2 beta x) = 1/(2 beta), so DR = 20 log10(e) beta, the wave's decay.
//
// Method. The excitation is a hammer on one rail (the outer one) at mid-span, vertical at the top
// of the head or lateral at the gauge point, as the standard measures it; the responses are the
// model's transfer receptances (CoupledReceptance, all probes solved together) on the same rail at
// x_n = x_0 + n d / points_per_bay, from n = 0 to half the cyclic ring, summed with trapezoidal
// weights dx_n. The standard's sparser grid (denser near the load, one bay and more further away)
// approximates the same integral; the dense grid resolves the sleeper-periodic ripple.
// Limitation of the cyclic track: beyond half the ring the wave travelling the other way round is
// as strong as the direct one, so a decay rate is resolved only where the vibration has died by
// far more than the noise floor over half the ring: DR >> 20 dB / (N d / 2) (about 1 dB/m for
// Table 1's 42 m ring). Below that the sum includes the returning wave and DR reads low;
// `resolvable_dB_per_m()` states the figure for the track in hand.
#pragma once

#include <memory>

#include "model/geometry/direction.hpp"
#include "model/track/coupled_receptance.hpp"
#include "model/track/receptance_curve.hpp"

namespace railvv::calibration {

class DecayRate {
 public:
  static constexpr int kDefaultPointsPerBay = 4;

  DecayRate(const track::Track& track, geometry::Direction direction,
            int points_per_bay = kDefaultPointsPerBay);
  double at(double f_Hz) const;  // dB/m
  // The same rails on other support stations (CoupledReceptance::solve(f, station)).
  double at(double f_Hz, const track::SupportStation& station) const;
  // 20 dB of decay over half the ring: the lowest decay rate the cyclic track resolves.
  double resolvable_dB_per_m() const;

 private:
  double decay(const std::vector<std::complex<double>>& responses, double f_Hz) const;

  std::unique_ptr<track::CoupledReceptance> receptance_;
  std::vector<double> weights_m_;  // trapezoidal dx_n of each probe
  double half_ring_m_ = 0.0;
};

}  // namespace railvv::calibration
