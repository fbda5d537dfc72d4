#include "verification/simulation_receptance.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/contact/contact_forces.hpp"

namespace railvv::verification {

std::complex<double> ContactReceptances::vertical_force_per_m() const {
  const Eigen::VectorXcd c = cos_gamma.cast<std::complex<double>>();
  const Eigen::VectorXcd N = (wheel_m_per_N + contact_m_per_N + rail_m_per_N).partialPivLu().solve(c);
  return (c.transpose() * N)(0);
}

std::string ContactReceptances::summary() const {
  std::ostringstream s;
  s << f_Hz << " Hz, " << cos_gamma.size() << " points; primary point: alpha_wheel " << wheel_m_per_N(0, 0)
    << " m/N, alpha_contact " << contact_m_per_N(0, 0).real() << " m/N, alpha_rail " << rail_m_per_N(0, 0)
    << " m/N; |F/z| " << std::abs(vertical_force_per_m()) << " N/m";
  return s.str();
}

LinearContactCoupling::LinearContactCoupling(const simulation::CoupledModel& model, const simulation::Evaluation& steady,
                                             double t_s) {
  Eigen::MatrixXd K = model.stiffness(), C = model.damping();
  const simulation::Scenario& s = model.scenario();
  const int n = model.wheelset_modes();
  // The primary suspension's springs and dampers act on the wheelset's seats (CoupledModel::evaluate).
  const simulation::PrimarySuspension& ps = s.suspension;
  const Eigen::Vector3d k(ps.longitudinal_stiffness_N_per_m, ps.lateral_stiffness_N_per_m, ps.vertical_stiffness_N_per_m);
  const Eigen::Vector3d c(ps.longitudinal_damping_Ns_per_m, ps.lateral_damping_Ns_per_m, ps.vertical_damping_Ns_per_m);
  const double s_w = s.contact.layout.taping_half_distance_m();
  // The slots in contact on the outer wheel; the inner wheel must mirror them.
  std::vector<int> slots;
  for (int i = 0; i < contact::kMaxContactPoints; ++i) {
    const bool outer = steady.wheels[0].forces.points[i].in_contact, inner = steady.wheels[1].forces.points[i].in_contact;
    if (outer != inner) throw std::invalid_argument("linear contact coupling: the wheels' contacts are not mirror images");
    if (outer) slots.push_back(i);
  }
  if (slots.empty()) throw std::invalid_argument("linear contact coupling: no point in contact");
  const int P = static_cast<int>(slots.size());
  load_ = Eigen::MatrixXd::Zero(n, P);
  probe_.resize(P, n);
  k_hertz_.resize(P);
  cos_gamma_.resize(P);
  std::vector<std::vector<track::AxisLoad>> loads(P);
  std::vector<track::AxisProbe> probes;
  for (geometry::Side w : geometry::kSides) {
    const int j = geometry::index(w);
    const double sigma = geometry::side_sign(w);
    const wheelset::PointModes seat = model.wheelset().sampler().axle_box(sigma * s.wheelset.axle_box_y_m);
    K.noalias() += seat.phi.transpose() * k.asDiagonal() * seat.phi;
    C.noalias() += seat.phi.transpose() * c.asDiagonal() * seat.phi;
    const wheelset::SurfaceModeTable surface = model.wheelset().surface_table(w);
    const simulation::WheelRail& wr = steady.wheels[j];
    const double x = model.rail_position_m(w, t_s);
    for (int a = 0; a < P; ++a) {
      const contact::ContactPoint& p = wr.geometry.points[slots[a]];
      const Eigen::Vector3d normal = contact::normal_into_rail(w, p.gamma_rad);
      const Eigen::Vector2d offset = model.rail_offset_m(w, p.eta_m);
      Eigen::Matrix3Xd phi(3, n), L_phi(3, n);
      surface.evaluate(sigma * (s_w + p.y_wheel_m), phi, L_phi);
      load_.col(a).noalias() += phi.transpose() * normal;
      loads[a].push_back(track::AxisLoad::force(w, x, offset, normal));
      if (j == 0) {
        probe_.row(a) = normal.transpose() * phi;
        probes.push_back(track::AxisProbe::displacement(w, x, offset, normal));
        k_hertz_(a) = 1.5 * std::pow(p.hertz_C, 2.0 / 3.0) * std::cbrt(wr.forces.points[slots[a]].normal_N);
        cos_gamma_(a) = std::cos(p.gamma_rad);
      }
    }
  }
  wheel_ = std::make_shared<const wheelset::ModalReceptance>(std::move(K), std::move(C));
  for (int a = 0; a < P; ++a) track_.push_back(std::make_shared<const track::CoupledReceptance>(model.track(), loads[a], probes));
}

ContactReceptances LinearContactCoupling::at(double f_Hz) const {
  using cd = std::complex<double>;
  const int P = points();
  ContactReceptances r;
  r.f_Hz = f_Hz;
  r.cos_gamma = cos_gamma_;
  r.wheel_m_per_N = wheel_->at(f_Hz, probe_, load_);
  r.contact_m_per_N = k_hertz_.cwiseInverse().cast<cd>().asDiagonal();
  r.rail_m_per_N.resize(P, P);
  for (int k = 0; k < P; ++k) {
    const std::vector<cd> response = track_[k]->solve(f_Hz);
    for (int i = 0; i < P; ++i) r.rail_m_per_N(i, k) = response[i];
  }
  return r;
}

}  // namespace railvv::verification
