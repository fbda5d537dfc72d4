#include "model/calibration/decay_rate.hpp"

#include <cmath>
#include <stdexcept>

namespace railvv::calibration {

DecayRate::DecayRate(const track::Track& track, geometry::Direction direction,
                     int points_per_bay) {
  if (direction == geometry::Direction::both)
    throw std::invalid_argument("DecayRate: one direction at a time (vertical or lateral)");
  if (points_per_bay < 1) throw std::invalid_argument("DecayRate: points_per_bay must be >= 1");
  track::ReceptanceOptions hammer;
  hammer.loading = track::ReceptanceLoading::one_rail;
  hammer.rail = track::Side::outer;
  const track::ReceptanceSetup setup =
      track::receptance_setup(track, hammer, track::ReceptancePosition::mid_span, direction);
  const double bay = track.bay_length_m(hammer.rail);
  const int intervals = points_per_bay * track.sleepers() / 2;
  const double dx = bay / points_per_bay;
  half_ring_m_ = intervals * dx;
  std::vector<track::AxisProbe> probes;
  for (int n = 0; n <= intervals; ++n) {
    track::AxisProbe p = setup.probe;
    p.x_m += n * dx;
    probes.push_back(p);
    weights_m_.push_back(n == 0 || n == intervals ? 0.5 * dx : dx);
  }
  receptance_ = std::make_unique<track::CoupledReceptance>(track, setup.loads, std::move(probes));
}

double DecayRate::at(double f_Hz) const { return decay(receptance_->solve(f_Hz), f_Hz); }

double DecayRate::at(double f_Hz, const track::SupportStation& station) const {
  return decay(receptance_->solve(f_Hz, station), f_Hz);
}

double DecayRate::decay(const std::vector<std::complex<double>>& a, double f_Hz) const {
  const double a0 = std::norm(a[0]);
  if (!(a0 > 0.0) || !std::isfinite(a0))
    throw std::runtime_error("DecayRate: no point response at " + std::to_string(f_Hz) + " Hz");
  double sum = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n) sum += std::norm(a[n]) / a0 * weights_m_[n];
  return 10.0 * std::log10(std::exp(2.0)) / (2.0 * sum);
}

double DecayRate::resolvable_dB_per_m() const { return 20.0 / half_ring_m_; }

}  // namespace railvv::calibration
