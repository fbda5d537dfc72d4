#include "verification/simulation_energy.hpp"

#include <cmath>
#include <sstream>

#include "model/deck/scenario_deck.hpp"

namespace railvv::verification {

simulation::Scenario undamped_standing_scenario(const harness::CaseContext& ctx, bool rigid, int sleepers,
                                                std::optional<double> max_frequency_Hz) {
  std::ostringstream deck;
  deck << (rigid ? "[wheelset]\nmodel = \"rigid\"\n" : "[wheelset]\nmodal_damping = 0.0\n") << R"(
[primary_suspension]
longitudinal_damping_Ns_per_m = 0.0
lateral_damping_Ns_per_m = 0.0
vertical_damping_Ns_per_m = 0.0
[track]
pad_damping_Ns_per_m = 0.0
ballast_damping_Ns_per_m = 0.0
rail_modal_damping = 0.0
# The budget's potential is the kept modes' and the supports' (simulation_energy.hpp): the rails'
# residual flexibility, a lagged quasi-static correction, has no energy of its own there.
residual_flexibility = false
)" << "sleepers = " << sleepers << "\n";
  if (max_frequency_Hz) deck << "max_frequency_Hz = " << *max_frequency_Hz << "\n";
  deck << R"(
[track.lateral]
pad_damping_Ns_per_m = 0.0
ballast_damping_Ns_per_m = 0.0
pad_roll_damping_Nms_per_rad = 0.0
[boundary]
# At rest (speed 0, below) no vehicle rolls: the seat forces are the default ones.
source = "explicit"
)";
  simulation::Scenario s = deck::read_scenario(ctx.parse_deck(deck.str(), "verification/simulation/energy"));
  s.run.speed_m_s = 0.0;
  s.contact.friction = 0.0;
  return s;
}


double EnergyBudget::total_J() const {
  return wheelset_kinetic_J + wheelset_strain_J + rail_kinetic_J + rail_strain_J + sleeper_kinetic_J + support_J +
         suspension_J + hertz_J + load_J;
}

double EnergyBudget::magnitude_J() const {
  return std::abs(wheelset_kinetic_J) + std::abs(wheelset_strain_J) + std::abs(rail_kinetic_J) +
         std::abs(rail_strain_J) + std::abs(sleeper_kinetic_J) + std::abs(support_J) + std::abs(suspension_J) +
         std::abs(hertz_J) + std::abs(load_J);
}

EnergyBudget EnergyBudget::operator-(const EnergyBudget& o) const {
  EnergyBudget d;
  d.wheelset_kinetic_J = wheelset_kinetic_J - o.wheelset_kinetic_J;
  d.wheelset_strain_J = wheelset_strain_J - o.wheelset_strain_J;
  d.rail_kinetic_J = rail_kinetic_J - o.rail_kinetic_J;
  d.rail_strain_J = rail_strain_J - o.rail_strain_J;
  d.sleeper_kinetic_J = sleeper_kinetic_J - o.sleeper_kinetic_J;
  d.support_J = support_J - o.support_J;
  d.suspension_J = suspension_J - o.suspension_J;
  d.hertz_J = hertz_J - o.hertz_J;
  d.load_J = load_J - o.load_J;
  return d;
}

std::string EnergyBudget::summary() const {
  std::ostringstream s;
  s << "wheelset kinetic " << wheelset_kinetic_J << " J, strain " << wheelset_strain_J << " J; rails kinetic "
    << rail_kinetic_J << " J, strain " << rail_strain_J << " J; sleepers kinetic " << sleeper_kinetic_J
    << " J; supports " << support_J << " J; suspension " << suspension_J << " J; Hertz " << hertz_J
    << " J; constant loads " << load_J << " J; total " << total_J() << " J";
  return s.str();
}

EnergyBudget energy_budget(const simulation::CoupledModel& model, const simulation::CoupledState& state,
                           const simulation::Evaluation& evaluation) {
  EnergyBudget e;
  e.wheelset_kinetic_J = 0.5 * state.qd.squaredNorm();
  e.wheelset_strain_J = 0.5 * state.q.dot(model.stiffness() * state.q);

  const track::Track& track = model.track();
  const track::TrackDynamics& dynamics = model.track_dynamics();
  const int N = track.sleepers();
  Eigen::MatrixXd U(9, N);  // SupportStation coordinates at every sleeper
  for (track::Side side : track::kSides) {
    const int j = geometry::index(side);
    const track::CyclicRail& rail = track.rail(side);
    e.rail_kinetic_J += 0.5 * state.track.qdot[j].squaredNorm();
    for (int r = 0; r < rail.mode_count(); ++r) {
      const double w = rail.mode(r).omega_rad_s;
      e.rail_strain_J += 0.5 * w * w * state.track.q[j](r) * state.track.q[j](r);
    }
    U.middleRows(3 * j, 3) = dynamics.support_displacements(side, state.track.q[j]);
  }
  U.bottomRows(3) = state.track.sleeper;
  const Eigen::Vector3d& inertia = track.station().sleeper_inertia();
  e.sleeper_kinetic_J = 0.5 * (inertia.asDiagonal() * state.track.sleeper_rate.cwiseAbs2()).sum();
  for (const track::SupportElement& el : track.station().elements()) {
    e.support_J += 0.5 * el.stiffness * (el.b.transpose() * U).squaredNorm();
  }

  const simulation::PrimarySuspension& ps = model.scenario().suspension;
  const simulation::BoundaryConditions& bc = model.boundary();
  e.load_J = -model.inertial_force().dot(state.q);
  for (geometry::Side w : geometry::kSides) {
    const int j = geometry::index(w);
    const bool outer = w == geometry::Side::outer;
    const Eigen::Vector3d u = model.seat_displacement_m(w, state.q);
    const Eigen::Vector3d du = u - state.seat_reference[j];
    const double offset = outer ? bc.outer_longitudinal_offset_m : bc.inner_longitudinal_offset_m;
    e.suspension_J += 0.5 * ps.longitudinal_stiffness_N_per_m * (u.x() - offset) * (u.x() - offset) +
                      0.5 * ps.lateral_stiffness_N_per_m * du.y() * du.y() +
                      0.5 * ps.vertical_stiffness_N_per_m * du.z() * du.z();
    const Eigen::Vector3d prescribed(0.0, 0.5 * bc.lateral_N, -(outer ? *bc.outer_vertical_N : *bc.inner_vertical_N));
    e.load_J -= prescribed.dot(u);

    const simulation::WheelRail& wr = evaluation.wheels[j];
    for (int i = 0; i < contact::kMaxContactPoints; ++i) {
      if (!wr.forces.points[i].in_contact) continue;
      const double p = wr.penetration_m[i];
      e.hertz_J += 0.4 * wr.geometry.points[i].hertz_C * p * p * std::sqrt(p);
    }
  }
  return e;
}

double table_geometry_energy_J(const simulation::Evaluation& before, const simulation::Evaluation& after,
                               bool slopes_balanced) {
  double source = 0.0;
  for (int j = 0; j < 2; ++j) {
    const simulation::WheelRail& b = before.wheels[j];
    const simulation::WheelRail& a = after.wheels[j];
    for (int i = 0; i < contact::kMaxContactPoints; ++i) {
      const bool in_b = b.forces.points[i].in_contact, in_a = a.forces.points[i].in_contact;
      auto hertz = [](const simulation::WheelRail& w, int k) {
        const double p = w.penetration_m[k];
        return 0.4 * w.geometry.points[k].hertz_C * p * p * std::sqrt(p);
      };
      if (in_b && in_a) {
        if (slopes_balanced) continue;
        const double N = 0.5 * (b.forces.points[i].normal_N + a.forces.points[i].normal_N);
        const double H_per_C = 0.5 * (hertz(b, i) / b.geometry.points[i].hertz_C + hertz(a, i) / a.geometry.points[i].hertz_C);
        source += -N * (a.geometry.points[i].delta_m - b.geometry.points[i].delta_m) +
                  H_per_C * (a.geometry.points[i].hertz_C - b.geometry.points[i].hertz_C);
      } else if (in_a && !b.geometry.points[i].active) {
        source += hertz(a, i);  // born in contact
      } else if (in_b && !a.geometry.points[i].active) {
        source -= hertz(b, i);  // left the list while in contact
      }
    }
  }
  return source;
}

ContactPointMotion::ContactPointMotion(const simulation::CoupledModel& model)
    : model_(model), surface_{model.wheelset().surface_table(geometry::Side::outer), model.wheelset().surface_table(geometry::Side::inner)} {}

Eigen::Vector3d ContactPointMotion::relative_m(geometry::Side w, const contact::ContactPoint& p, const Eigen::VectorXd& q,
                                               const track::TrackState& track, double t_s) const {
  const int j = geometry::index(w);
  const double sigma = geometry::side_sign(w);
  const int n = model_.wheelset_modes();
  Eigen::Matrix3Xd phi(3, n), L_phi(3, n);
  surface_[j].evaluate(sigma * (model_.scenario().contact.layout.taping_half_distance_m() + p.y_wheel_m), phi, L_phi);
  const track::Side side = w;
  const int r = geometry::index(side);
  const track::RailPoint rp = model_.track().point(side, model_.rail_position_m(w, t_s), model_.rail_offset_m(w, p.eta_m),
                                                   track.q[r], track.qdot[r], model_.rail_speed_m_s(w));
  return phi * q - rp.displacement_m;
}

double ContactPointMotion::energy_J(const simulation::CoupledState& before, const simulation::Evaluation& eb,
                                    const simulation::CoupledState& after, const simulation::Evaluation& ea) const {
  const Eigen::VectorXd q = 0.5 * (before.q + after.q);
  track::TrackState mid = after.track;
  for (int k = 0; k < 2; ++k) mid.q[k] = 0.5 * (before.track.q[k] + after.track.q[k]);
  const double t = 0.5 * (before.t_s + after.t_s);
  double source = 0.0;
  for (geometry::Side w : geometry::kSides) {
    const int j = geometry::index(w);
    for (int i = 0; i < contact::kMaxContactPoints; ++i) {
      if (!eb.wheels[j].forces.points[i].in_contact || !ea.wheels[j].forces.points[i].in_contact) continue;
      const contact::ContactPoint& pb = eb.wheels[j].geometry.points[i];
      const contact::ContactPoint& pa = ea.wheels[j].geometry.points[i];
      const Eigen::Vector3d n = contact::normal_into_rail(w, 0.5 * (pa.gamma_rad + pb.gamma_rad));
      const double slide = n.dot(relative_m(w, pa, q, mid, t) - relative_m(w, pb, q, mid, t));
      source += 0.5 * (eb.wheels[j].forces.points[i].normal_N + ea.wheels[j].forces.points[i].normal_N) * slide;
    }
  }
  return source;
}

}  // namespace railvv::verification
