#include "verification/simulation_receptance.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/contact/contact_forces.hpp"

namespace railvv::verification {

namespace {
constexpr double kPi = 3.14159265358979323846;
track::Side side_of(geometry::Wheel w) { return w == geometry::Wheel::outer ? track::Side::outer : track::Side::inner; }
}  // namespace

std::complex<double> ContactReceptances::vertical_force_per_m() const {
  const double c = std::cos(gamma_rad);
  return c * c / (wheel_m_per_N + contact_m_per_N + rail_m_per_N);
}

std::string ContactReceptances::summary() const {
  std::ostringstream s;
  s << f_Hz << " Hz: alpha_wheel " << wheel_m_per_N << " m/N, alpha_contact " << contact_m_per_N.real()
    << " m/N, alpha_rail " << rail_m_per_N << " m/N; |F/z| " << std::abs(vertical_force_per_m()) << " N/m";
  return s.str();
}

LinearContactCoupling::LinearContactCoupling(const simulation::CoupledModel& model, const simulation::Evaluation& steady,
                                             double t_s)
    : K_(model.stiffness()), C_(model.damping()) {
  const simulation::Scenario& s = model.scenario();
  const int n = model.wheelset_modes();
  // The primary suspension's springs and dampers act on the wheelset's seats (CoupledModel::evaluate).
  const simulation::PrimarySuspension& ps = s.suspension;
  const Eigen::Vector3d k(ps.longitudinal_stiffness_N_per_m, ps.lateral_stiffness_N_per_m, ps.vertical_stiffness_N_per_m);
  const Eigen::Vector3d c(ps.longitudinal_damping_Ns_per_m, ps.lateral_damping_Ns_per_m, ps.vertical_damping_Ns_per_m);
  const double s_w = s.contact.layout.taping_half_distance_m();
  load_ = Eigen::VectorXd::Zero(n);
  std::vector<track::AxisLoad> loads;
  for (geometry::Wheel w : geometry::kWheels) {
    const int j = geometry::index(w);
    const double sigma = geometry::side_sign(w);
    const wheelset::PointModes seat = model.wheelset().sampler().axle_box(sigma * s.wheelset.axle_box_y_m);
    K_.noalias() += seat.phi.transpose() * k.asDiagonal() * seat.phi;
    C_.noalias() += seat.phi.transpose() * c.asDiagonal() * seat.phi;

    const simulation::WheelRail& wr = steady.wheels[j];
    int in_contact = 0;
    for (const auto& f : wr.forces.points) in_contact += f.in_contact ? 1 : 0;
    if (in_contact != 1) {
      throw std::invalid_argument("linear contact coupling: the " + std::string(geometry::name(w)) + " wheel has " +
                                  std::to_string(in_contact) + " contact points in contact, the closed form needs one");
    }
    const contact::ContactPoint& p = wr.geometry.points[wr.primary];
    const contact::PointForce& f = wr.forces.points[wr.primary];
    if (!f.in_contact) throw std::invalid_argument("linear contact coupling: the primary point is not in contact");
    if (j == 0) {
      gamma_ = p.gamma_rad;
      k_hertz_ = 1.5 * std::pow(p.hertz_C, 2.0 / 3.0) * std::cbrt(f.normal_N);
    }
    normal_[j] = contact::normal_into_rail(w, p.gamma_rad);
    offset_[j] = model.rail_offset_m(w, p.eta_m);
    const wheelset::SurfaceModeTable surface = model.wheelset().surface_table(static_cast<int>(sigma));
    Eigen::Matrix3Xd phi(3, n), L_phi(3, n);
    surface.evaluate(sigma * (s_w + p.y_wheel_m), phi, L_phi);
    load_.noalias() += phi.transpose() * normal_[j];
    if (j == 0) probe_ = normal_[j].transpose() * phi;
    loads.push_back(track::AxisLoad::force(side_of(w), model.rail_position_m(w, t_s), offset_[j], normal_[j]));
  }
  std::vector<track::AxisProbe> probes{track::AxisProbe::displacement(
      track::Side::outer, model.rail_position_m(geometry::Wheel::outer, t_s), offset_[0], normal_[0])};
  track_ = std::make_shared<const track::CoupledReceptance>(model.track(), std::move(loads), std::move(probes));
}

ContactReceptances LinearContactCoupling::at(double f_Hz) const {
  using cd = std::complex<double>;
  const double w = 2.0 * kPi * f_Hz;
  Eigen::MatrixXcd D = K_.cast<cd>() + cd(0.0, w) * C_.cast<cd>();
  D.diagonal().array() -= w * w;
  const Eigen::VectorXcd x = D.partialPivLu().solve(load_.cast<cd>());
  ContactReceptances r;
  r.f_Hz = f_Hz;
  r.gamma_rad = gamma_;
  r.wheel_m_per_N = (probe_.cast<cd>() * x)(0);
  r.contact_m_per_N = 1.0 / k_hertz_;
  r.rail_m_per_N = track_->solve(f_Hz)[0];
  return r;
}

}  // namespace railvv::verification
