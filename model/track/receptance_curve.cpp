#include "model/track/receptance_curve.hpp"

#include <cmath>
#include <stdexcept>

#include "model/track/coupled_receptance.hpp"

namespace railvv::track {

const char* to_string(ReceptancePosition p) {
  return p == ReceptancePosition::mid_span ? "mid_span"
         : p == ReceptancePosition::over_sleeper ? "over_sleeper"
                                                 : "both";
}

void ReceptanceOptions::validate() const {
  if (!(f_min_Hz >= 0.0) || !std::isfinite(f_min_Hz))
    throw std::invalid_argument("receptance.f_min_Hz must be >= 0");
  if (!(f_max_Hz > f_min_Hz) || !std::isfinite(f_max_Hz))
    throw std::invalid_argument("receptance.f_max_Hz must be > receptance.f_min_Hz");
  if (points < 2) throw std::invalid_argument("receptance.points must be >= 2");
  if (!(transfer_distance_m >= 0.0) || !std::isfinite(transfer_distance_m))
    throw std::invalid_argument("receptance.transfer_distance_m must be >= 0");
}

std::vector<double> log_frequencies(double f_min, double f_max, int points) {
  std::vector<double> f(points);
  const bool log = f_min > 0.0;
  for (int i = 0; i < points; ++i) {
    const double t = static_cast<double>(i) / (points - 1);
    f[i] = log ? f_min * std::pow(f_max / f_min, t) : f_min + t * (f_max - f_min);
  }
  return f;
}

ReceptanceSetup receptance_setup(const Track& track, const ReceptanceOptions& o,
                                 ReceptancePosition position, geometry::Direction direction) {
  const RailSection& sec = track.section();
  const bool vertical = direction == geometry::Direction::vertical;
  const Eigen::Vector2d offset{0.0, vertical ? sec.head_top_offset_m() : sec.gauge_point_offset_m()};
  const Eigen::Vector3d dir = geometry::unit_vector(direction);
  auto load_x = [&](Side s) {
    return position == ReceptancePosition::mid_span ? 0.5 * track.bay_length_m(s) : 0.0;
  };
  ReceptanceSetup setup;
  for (Side s : kSides) {
    if (o.loading == ReceptanceLoading::one_rail && s != o.rail) continue;
    setup.loads.push_back(AxisLoad::force(s, load_x(s), offset, dir));
  }
  Side probe_side = o.rail;
  double probe_x = load_x(o.rail);
  if (o.response == RailReceptanceResponse::transfer) probe_x += o.transfer_distance_m;
  if (o.response == RailReceptanceResponse::cross_rail) {
    probe_side = geometry::opposite(o.rail);
    probe_x = load_x(probe_side);
  }
  setup.probe = AxisProbe::displacement(probe_side, probe_x, offset, dir);
  return setup;
}

std::vector<ReceptanceRow> receptance_curve(const Track& track, const ReceptanceOptions& o,
                                            const std::function<void(double)>& progress) {
  o.validate();
  std::vector<ReceptancePosition> positions;
  if (o.position != ReceptancePosition::over_sleeper) positions.push_back(ReceptancePosition::mid_span);
  if (o.position != ReceptancePosition::mid_span) positions.push_back(ReceptancePosition::over_sleeper);
  const std::vector<geometry::Direction> directions = geometry::directions_of(o.direction);
  const std::vector<double> freqs = log_frequencies(o.f_min_Hz, o.f_max_Hz, o.points);
  const double solves = static_cast<double>(positions.size() * directions.size() * freqs.size());
  std::vector<ReceptanceRow> rows;
  for (auto pos : positions) {
    for (auto dir : directions) {
      ReceptanceSetup s = receptance_setup(track, o, pos, dir);
      CoupledReceptance rec(track, s.loads, {s.probe});
      for (double f : freqs) {
        rows.push_back({f, to_string(pos), geometry::name(dir), rec.solve(f)[0]});
        if (progress) progress(static_cast<double>(rows.size()) / solves);
      }
    }
  }
  return rows;
}

}  // namespace railvv::track
