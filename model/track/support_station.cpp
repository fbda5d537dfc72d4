#include "model/track/support_station.hpp"

#include "model/track/curve.hpp"

namespace railvv::track {

SupportStation::SupportStation(const TrackOptions& o, const RailSection& section) {
  constexpr int sy = 6, sz = 7, sphi = 8;
  const double foot_z = section.foot_offset_m();
  const double s = o.rail_half_distance_m;
  for (Side side : kSides) {
    const int j = geometry::index(side);
    const double seat_y = side_sign(side) * s;
    const std::string name = geometry::name(side);
    SupportElement pad_v{name + " pad vertical", o.per_rail_seat(o.pad_stiffness_N_per_m),
                         o.per_rail_seat(o.pad_damping_Ns_per_m)};
    pad_v.b(rail_dof(j, 1)) = 1.0;  // w_z
    pad_v.b(sz) = -1.0;
    pad_v.b(sphi) = -seat_y;  // seat moves z = z_s + phi * y
    SupportElement pad_l{name + " pad lateral", o.lateral.pad_stiffness_N_per_m,
                         o.lateral.pad_damping_Ns_per_m};
    pad_l.b(rail_dof(j, 0)) = 1.0;      // w_y
    pad_l.b(rail_dof(j, 2)) = -foot_z;  // foot: y = w_y - psi_x z_foot
    pad_l.b(sy) = -1.0;
    SupportElement pad_r{name + " pad roll", o.lateral.pad_roll_stiffness_Nm_per_rad,
                         o.lateral.pad_roll_damping_Nms_per_rad};
    pad_r.b(rail_dof(j, 2)) = 1.0;
    pad_r.b(sphi) = -1.0;
    SupportElement bal_v{name + " ballast vertical", o.per_rail_seat(o.ballast_stiffness_N_per_m),
                         o.per_rail_seat(o.ballast_damping_Ns_per_m)};
    bal_v.b(sz) = 1.0;
    bal_v.b(sphi) = seat_y;
    SupportElement bal_l{name + " ballast lateral", o.lateral.ballast_stiffness_N_per_m,
                         o.lateral.ballast_damping_Ns_per_m};
    bal_l.b(sy) = 1.0;
    for (auto* e : {&pad_v, &pad_l, &pad_r, &bal_v, &bal_l}) elements_.push_back(*e);
  }
  sleeper_inertia_ << o.sleeper_mass_kg, o.sleeper_mass_kg, o.sleeper_roll_inertia_kg_m2;
}

Matrix9d SupportStation::stiffness() const {
  Matrix9d K = Matrix9d::Zero();
  for (const auto& e : elements_) K += e.stiffness * e.b * e.b.transpose();
  return K;
}

Matrix9d SupportStation::damping() const {
  Matrix9d C = Matrix9d::Zero();
  for (const auto& e : elements_) C += e.damping * e.b * e.b.transpose();
  return C;
}

Matrix6c SupportStation::condensed_dynamic_stiffness(double omega) const {
  using cd = std::complex<double>;
  Eigen::Matrix<cd, 9, 9> D = stiffness().cast<cd>() + cd(0.0, omega) * damping().cast<cd>();
  for (int i = 0; i < 3; ++i) D(6 + i, 6 + i) -= omega * omega * sleeper_inertia_(i);
  const Eigen::Matrix<cd, 3, 3> Dss = D.bottomRightCorner<3, 3>();
  const Eigen::Matrix<cd, 3, 6> Dsr = D.bottomLeftCorner<3, 6>();
  return D.topLeftCorner<6, 6>() - D.topRightCorner<6, 3>() * Dss.partialPivLu().solve(Dsr);
}

}  // namespace railvv::track
