#include "model/simulation/coupled_model.hpp"

#include "model/track/rail_residual.hpp"

#include "model/simulation/contact_patches.hpp"
#include "model/simulation/vehicle_boundary.hpp"
#include "model/wheelset/modal_receptance.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace railvv::simulation {

namespace {

// The spin uses the rolling radius of the centred wheelset on these profiles, the reference of
// the contact table's dR, so that a centred wheelset on tangent track has no longitudinal creepage.
wheelset::FrameMotion frame_motion(const Scenario& s, double rolling_radius_m) {
  const double radius = s.curve.tangent() ? std::numeric_limits<double>::infinity() : *s.curve.radius_m;
  return wheelset::FrameMotion::steady_curve(s.run.speed_m_s, radius, s.cant_angle_rad(), rolling_radius_m);
}

}  // namespace

CoupledModel CoupledModel::build(const Scenario& scenario, const std::filesystem::path& cache_dir, const Warn& warn) {
  CoupledModel m;
  m.scenario_ = std::make_shared<const Scenario>(scenario);
  const Scenario& s = *m.scenario_;
  if (std::abs(s.wheelset.nominal_radius_m - s.contact.layout.taping_radius_m) > 1e-9) {
    throw std::invalid_argument("wheelset.nominal_radius_m (" + std::to_string(s.wheelset.nominal_radius_m) +
                                " m) and the contact's taping radius (" +
                                std::to_string(s.contact.layout.taping_radius_m) + " m) differ");
  }
  m.table_ = std::make_shared<const contact::ContactTable>(contact::ContactTable::build(s.contact));
  m.forces_ = std::make_shared<const contact::ContactForceModel>(s.contact);
  m.wheelset_ = std::make_shared<const wheelset::WheelsetModel>(wheelset::WheelsetModel::build(s.wheelset, cache_dir, warn));
  const wheelset::FrameMotion motion = frame_motion(s, m.table_->centred_rolling_radius_m());
  wheelset::ModalDynamics dynamics = wheelset::ModalDynamics::of(*m.wheelset_, motion);
  m.spin_rad_s_ = dynamics.spin_rad_s;
  m.damping_ = std::move(dynamics.damping);
  m.stiffness_ = std::move(dynamics.stiffness);
  m.spin_mode_ = dynamics.spin_mode;
  m.inertial_force_ = m.wheelset_->equations(motion).inertial_force();

  m.track_ = std::make_shared<const track::Track>(track::Track::build(s.track, s.curve));
  m.dynamics_ = std::make_shared<const track::TrackDynamics>(*m.track_);
  m.excitation_ = excitation::build_excitation(s.excitation, s.wheelset.nominal_radius_m);
  if (s.boundary.source == BoundarySource::vehicle) {
    VehicleBoundary v = vehicle_boundary(s, *m.table_, *m.forces_);
    m.boundary_ = v.boundary;
    m.curving_ = std::make_shared<const vehicle::SteadyCurving>(std::move(v.curving));
  } else {
    m.boundary_ = s.resolved_boundary(m.wheelset_->section().integrals(s.wheelset.material.density_kg_per_m3).mass_kg);
  }

  const double s_w = s.contact.layout.taping_half_distance_m();
  m.seat_y_m_ = s.wheelset.axle_box_y_m;
  for (Side w : geometry::kSides) {
    const int j = geometry::index(w);
    const double sigma = geometry::side_sign(w);
    wheelset::PatchAt patch_at;
    if (s.wheelset.contact_shape == wheelset::ContactShape::patch)
      patch_at = NominalContactPatches(*m.table_, w, 0.5 * s.wheelset.axle_load_N).by_surface_y(w, s_w);
    m.surface_[j] = std::make_shared<const wheelset::SurfaceModeTable>(
        m.wheelset_->surface_table(w, 0.5e-3, patch_at));
    m.seat_phi_[j] = m.wheelset_->sampler().axle_box(sigma * m.seat_y_m_).phi;
    m.taping_phi_[j] = m.wheelset_->sampler().at(Eigen::Vector3d(0.0, sigma * s_w, -s.wheelset.nominal_radius_m)).phi;
  }
  m.running_.speed_m_s = s.run.speed_m_s;
  m.running_.rolling_radius_m = m.table_->centred_rolling_radius_m();
  m.running_.curvature_1_per_m = s.curve.tangent() ? 0.0 : 1.0 / *s.curve.radius_m;
  m.running_.half_running_distance_m = s_w;
  return m;
}

CoupledModel CoupledModel::with_boundary(const BoundaryConditions& boundary) const {
  CoupledModel m = *this;
  auto scenario = std::make_shared<Scenario>(*scenario_);
  scenario->boundary = boundary;
  m.scenario_ = scenario;
  m.boundary_ = scenario->resolved_boundary(wheelset_->section().integrals(scenario->wheelset.material.density_kg_per_m3).mass_kg);
  m.curving_ = nullptr;
  return m;
}

Eigen::Vector2d CoupledModel::rail_offset_m(Side wheel, double eta_m) const {
  const double sigma = geometry::side_sign(wheel);
  return {sigma * (eta_m - track_->options().rail_half_distance_m), track_->section().head_top_offset_m()};
}

double CoupledModel::rail_position_m(Side wheel, double t_s) const {
  return track_->rail_position_m(wheel, scenario_->run.start_position_m + scenario_->run.speed_m_s * t_s);
}

double CoupledModel::rail_speed_m_s(Side wheel) const {
  return scenario_->run.speed_m_s * track_->rail_length_factor(wheel);
}

Eigen::VectorXd CoupledModel::configuration(const Eigen::VectorXd& q) const {
  Eigen::VectorXd c;
  configuration(q, c);
  return c;
}

void CoupledModel::configuration(const Eigen::VectorXd& q, Eigen::VectorXd& out) const {
  out = q;
  out(spin_mode_) = 0.0;
}

double CoupledModel::lateral_displacement_m(Side wheel, const Eigen::VectorXd& q) const {
  return taping_phi_[geometry::index(wheel)].row(1).dot(q);
}

double CoupledModel::yaw_rad(const Eigen::VectorXd& q) const {
  // A yaw psi about +Z_T moves the seat at +y by -psi y along X_T.
  const double ux_outer = seat_phi_[0].row(0).dot(q), ux_inner = seat_phi_[1].row(0).dot(q);
  return -(ux_outer - ux_inner) / (2.0 * seat_y_m_);
}

CoupledState CoupledModel::initial_state() const {
  CoupledState s;
  s.q = Eigen::VectorXd::Zero(wheelset_modes());
  s.qd = Eigen::VectorXd::Zero(wheelset_modes());
  s.track = dynamics_->rest_state();
  return s;
}

void CoupledModel::evaluate_wheel(Side wheel, CoupledState& state, WheelRail& out, EvaluationWorkspace& ws) const {
  const track::Side side = wheel;
  const int j = geometry::index(side);
  // Every point of this wheel sits at the same x on its rail: the rail's shapes once.
  track::ModeShapes& shapes = ws.rail_shapes[j];
  const int modes = track_->rail(side).mode_count();
  shapes.value.resize(5, modes);
  shapes.slope.resize(5, modes);
  track_->rail(side).shapes(rail_position_m(wheel, state.t_s), shapes);
  const track::RailMotion rail = track::motion(shapes, state.track.q[j], state.track.qdot[j]);
  ws.rail_load[j] = evaluate_contact(wheel, state, rail, out, ws.generalised_force, ws);
  ws.rail_force[j].noalias() += shapes.value.transpose() * ws.rail_load[j];
}

track::AxisVector CoupledModel::evaluate_contact(Side wheel, CoupledState& state, const track::RailMotion& modal_rail,
                                                 WheelRail& out, Eigen::VectorXd& Q_wheelset, EvaluationWorkspace& ws,
                                                 ContactInputs* inputs) const {
  const int j = geometry::index(wheel);
  const double x = rail_position_m(wheel, state.t_s);
  const double v_rail = rail_speed_m_s(wheel);
  out.rail_position_m = x;
  out.yaw_rad = yaw_rad(state.q);
  // The rail's modes plus the residual flexibility of the dropped ones under the last evaluation's
  // loads (quasi-static: the displacement only; docs/modelling.md#the-rails-residual-flexibility).
  track::RailMotion rail = modal_rail;
  if (const track::RailResidual* residual = dynamics_->residual(); residual && state.track.residual_loads[j].station.size() != 0)
    rail.axis.head<3>() += residual->at_contact(wheel, x, state.track.residual_loads[j]);

  // The table's input: the wheel's lateral displacement at its taping line relative to the rail head.
  const double s_w = scenario_->contact.layout.taping_half_distance_m();
  const Eigen::Vector2d nominal = rail_offset_m(wheel, s_w);
  const double rail_lateral = track::point(rail, nominal, v_rail).displacement_m.y();
  const double y_rel = lateral_displacement_m(wheel, state.q) - rail_lateral;
  out.lateral_relative_m = y_rel;
  if (!(y_rel >= table_->lateral_min_m() && y_rel <= table_->lateral_max_m())) {
    std::ostringstream s;
    s << "t = " << state.t_s << " s: the " << geometry::name(wheel) << " wheel's lateral displacement relative to its rail, "
      << y_rel * 1e3 << " mm, leaves the contact table's range [" << table_->lateral_min_m() * 1e3 << ", "
      << table_->lateral_max_m() * 1e3 << "] mm (flange climb or a diverging run)";
    throw std::runtime_error(s.str());
  }
  table_->interpolate(wheel, y_rel, out.geometry);

  const int n = wheelset_modes();
  Eigen::VectorXd& q = ws.configuration;
  configuration(state.q, q);
  const double sigma = geometry::side_sign(wheel);
  // The wheel's own rolled distance since t = 0, not its track position: flat_angle_rad is counted
  // from the contact at the start (docs/conventions.md#excitation), wherever the run starts.
  const double rolled = scenario_->run.speed_m_s * state.t_s;
  const double wheel_deviation = excitation_.wheel_radial_deviation_m(rolled);
  const double rail_height = excitation_.rail_height_m(wheel, x);
  contact::PenetrationState::Displacements rel{};
  std::array<Eigen::Vector3d, contact::kMaxContactPoints> velocity{};
  std::array<double, contact::kMaxContactPoints> y_surface{};  // on the wheel's surface table
  std::array<Eigen::Vector2d, contact::kMaxContactPoints> offset{};
  std::array<double, contact::kMaxContactPoints> wheel_z{}, rail_z{};
  const int primary = contact::primary_point(out.geometry);
  for (int i = 0; i < contact::kMaxContactPoints; ++i) {
    const contact::ContactPoint& p = out.geometry.points[i];
    if (!p.active) continue;
    y_surface[i] = sigma * (s_w + p.y_wheel_m);
    const wheelset::SurfaceModeTable::Motion surface = surface_[j]->motion(y_surface[i], q, state.qd);
    // eq. (34): the wheel's displacement, with its out-of-roundness along the outward radius
    // (-Z_T at the bottom); eq. (35): its material velocity.
    const Eigen::Vector3d r_w = surface.displacement + Eigen::Vector3d(0.0, 0.0, -wheel_deviation);
    const Eigen::Vector3d v_w = surface.rate + spin_rad_s_ * surface.convective;
    // eqs. (33), (36), (37): the rail's, with its irregularity along +Z_T.
    offset[i] = rail_offset_m(wheel, p.eta_m);
    const track::RailPoint rp = track::point(rail, offset[i], v_rail);
    rel[i] = r_w - (rp.displacement_m + Eigen::Vector3d(0.0, 0.0, rail_height));
    velocity[i] = v_w - rp.material_velocity_m_s;
    wheel_z[i] = r_w.z();
    rail_z[i] = rp.displacement_m.z() + rail_height;
  }
  if (primary < 0) throw std::logic_error("contact table: no active contact point");
  out.primary = primary;
  out.wheel_vertical_m = wheel_z[primary];
  out.rail_vertical_m = rail_z[primary];
  if (!state.penetration_started) {
    // The penetration in total form: the normal approach of the primary point beyond the rigid
    // kinematics of the table at y_rel (lateral shift, rise and roll that keep the wheels
    // touching). Modal coordinates q = 0 put the axle at the centred wheelset's contact height.
    const contact::ContactPoint& pp = out.geometry.points[primary];
    const double Y = sigma * (s_w + pp.y_wheel_m);
    const Eigen::Vector3d kinematic = Eigen::Vector3d(0.0, y_rel, table_->centre_height(y_rel) - table_->centre_height(0.0)) +
                                      table_->roll(y_rel) * Eigen::Vector3d(0.0, pp.rolling_radius_m, Y);
    const double approach = contact::normal_into_rail(wheel, out.geometry, primary).dot(rel[primary] - kinematic);
    state.penetration[j].reset(wheel, out.geometry, rel, approach);
  } else if (scenario_->contact.penetration == contact::PenetrationIncrement::material_points) {
    // The previous step's deformation at this step's points (contact::PenetrationIncrement).
    const CoupledState::PreviousConfiguration& before = state.previous_configuration[j];
    if (before.q.size() != q.size()) {
      throw std::logic_error("penetration = \"material_points\": the state's last evaluation was not this model's");
    }
    contact::PenetrationState::Displacements rel_before{};
    for (int i = 0; i < contact::kMaxContactPoints; ++i) {
      if (!out.geometry.points[i].active) continue;
      rel_before[i] = surface_[j]->motion(y_surface[i], before.q, before.q).displacement -
                      track::offset_matrix(offset[i]) * before.rail_axis - Eigen::Vector3d(0.0, 0.0, before.irregularity_m);
    }
    state.penetration[j].update(wheel, out.geometry, rel, &rel_before);
  } else {
    state.penetration[j].update(wheel, out.geometry, rel);
  }
  if (scenario_->contact.penetration == contact::PenetrationIncrement::material_points) {
    CoupledState::PreviousConfiguration& now = state.previous_configuration[j];
    now.q = q;
    now.rail_axis = rail.axis;
    now.irregularity_m = wheel_deviation + rail_height;
  }
  contact::WheelInput in;
  // The yaw's lateral creepage is already in the relative velocity: the convective term
  // Omega (L Phi) q of eq. (35) of the rigid yaw mode is (0, -V psi, 0) at the contact, the
  // kinematics of a yawed rolling wheel. Eq. (41)'s -sigma cos(gamma) would count it twice.
  in.angle_of_attack_rad = 0.0;
  for (int i = 0; i < contact::kMaxContactPoints; ++i) {
    out.penetration_m[i] = state.penetration[j].penetration(i);
    in.points[i].penetration_m = out.penetration_m[i];
    in.points[i].relative_velocity_m_s = velocity[i];
  }
  forces_->evaluate(wheel, out.geometry, in, running_, out.forces);
  track::AxisVector rail_load = track::AxisVector::Zero();  // on the rail axis at x (eq. 33's E^T F)
  if (scenario_->contact.penetration == contact::PenetrationIncrement::material_points) {
    // The table's slope force, work-conjugate to y_rel: on the wheel's taping line and the rail
    // head's nominal point, as y_rel is measured (contact::table_slope_force_N).
    const double F = contact::table_slope_force_N(out.geometry, in, out.forces);
    out.forces.on_wheel_N.y() += F;
    out.forces.lateral_N = -out.forces.on_wheel_N.y();
    Q_wheelset.noalias() += F * taping_phi_[j].row(1).transpose();
    rail_load.noalias() -= F * track::offset_matrix(nominal).row(1).transpose();
  }
  if (inputs) {
    inputs->input = in;
    inputs->primary_surface_y_m = y_surface[primary];
    inputs->phi.resize(n, 3);
    surface_[j]->shapes(y_surface[primary], inputs->phi);
    inputs->rail_offset_m = offset;
  }
  for (int i = 0; i < contact::kMaxContactPoints; ++i) {
    const contact::PointForce& f = out.forces.points[i];
    if (!out.geometry.points[i].active || !f.in_contact) continue;
    surface_[j]->add_generalised_force(y_surface[i], f.on_wheel_N, Q_wheelset);
    rail_load.noalias() -= track::offset_matrix(offset[i]).transpose() * f.on_wheel_N;
  }
  return rail_load;
}

void CoupledModel::evaluate(CoupledState& state, Evaluation& out) const {
  EvaluationWorkspace& ws = out.workspace;
  ws.generalised_force = inertial_force_;
  for (track::Side side : track::kSides) ws.rail_force[geometry::index(side)].setZero(track_->rail(side).mode_count());
  for (Side w : geometry::kSides) evaluate_wheel(w, state, out.wheels[geometry::index(w)], ws);
  state.penetration_started = true;
  add_seat_forces(state, out, ws.generalised_force);
  // noalias: Eigen then assigns Q and subtracts each product in place; without it, it evaluates
  // the expression into a temporary first (the same arithmetic).
  out.qdd.noalias() = ws.generalised_force - damping_ * state.qd - stiffness_ * state.q;
  const bool residual = dynamics_->residual() != nullptr;
  if (residual) {
    for (Side w : geometry::kSides) record_contact_load(w, out.wheels[geometry::index(w)].rail_position_m, ws.rail_load[geometry::index(w)], state);
  }
  dynamics_->rates(state.track, ws.rail_force, out.track);
  if (residual) {
    for (Side w : geometry::kSides) record_support_loads(w, out.track.support_harmonics[geometry::index(w)], state);
  }
}

void CoupledModel::record_contact_load(Side wheel, double contact_x_m, const track::AxisVector& rail_load, CoupledState& state) const {
  track::RailLoads& loads = state.track.residual_loads[geometry::index(wheel)];
  loads.contact_x_m = contact_x_m;
  loads.contact = rail_load.head<3>();
}

void CoupledModel::record_support_loads(Side wheel, const Eigen::Ref<const Eigen::MatrixXd>& support_harmonics,
                                        CoupledState& state) const {
  state.track.residual_loads[geometry::index(wheel)].station = support_harmonics;
}

void CoupledModel::add_seat_forces(const CoupledState& state, Evaluation& out, Eigen::VectorXd& Q) const {
  // Section 2.2: prescribed vertical and lateral seat forces; longitudinal spring-dampers to the
  // bogie's prescribed displacements. The lateral and vertical spring-dampers of Table 1 act
  // about the steady state's seat positions: the bogie above is quasi-static at these
  // frequencies, so they leave the prescribed steady forces and restrain the motion about them.
  const PrimarySuspension& ps = scenario_->suspension;
  for (Side w : geometry::kSides) {
    const int j = geometry::index(w);
    const bool outer = w == Side::outer;
    const Eigen::Vector3d u = seat_phi_[j] * state.q, v = seat_phi_[j] * state.qd;
    const Eigen::Vector3d du = u - state.seat_reference[j];
    const double offset = outer ? boundary_.outer_longitudinal_offset_m : boundary_.inner_longitudinal_offset_m;
    Eigen::Vector3d F;
    F.x() = -ps.longitudinal_stiffness_N_per_m * (u.x() - offset) - ps.longitudinal_damping_Ns_per_m * v.x();
    F.y() = 0.5 * boundary_.lateral_N - ps.lateral_stiffness_N_per_m * du.y() - ps.lateral_damping_Ns_per_m * v.y();
    F.z() = -(outer ? *boundary_.outer_vertical_N : *boundary_.inner_vertical_N) -
            ps.vertical_stiffness_N_per_m * du.z() - ps.vertical_damping_Ns_per_m * v.z();
    out.seat_displacement_m[j] = u;
    out.seat_force_N[j] = F;
    Q.noalias() += seat_phi_[j].transpose() * F;
  }
}

double CoupledModel::stable_time_step_s() const {
  const double omega_track = 1.0 / dynamics_->stable_time_step_s();
  const Eigen::MatrixXd sym = 0.5 * (stiffness_ + stiffness_.transpose());
  const double omega_wheelset = std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff()));
  // The contact: the linearised Hertz spring at the reference load between the wheel's and the
  // rail's modal point masses (sum of squared mass-normalised shapes at the contact).
  contact::WheelContactGeometry g;
  table_->interpolate(Side::outer, 0.0, g);
  double k_contact = 0.0;
  for (const auto& p : g.points) {
    if (p.active) k_contact = std::max(k_contact, 1.5 * std::pow(p.hertz_C, 2.0 / 3.0) * std::cbrt(scenario_->contact.reference_load_N));
  }
  const double inverse_mass_wheel = taping_phi_[0].row(2).squaredNorm();
  track::ModeShapes shapes(track_->rail(track::Side::outer).mode_count());
  track_->rail(track::Side::outer).shapes(0.5 * track_->bay_length_m(track::Side::outer), shapes);
  const double inverse_mass_rail = shapes.value.row(track::RailAxis::wz).squaredNorm();
  const double omega_contact = std::sqrt(k_contact * (inverse_mass_wheel + inverse_mass_rail));
  return 2.0 / std::max({omega_track, omega_wheelset, omega_contact});
}

std::string CoupledModel::summary() const {
  std::ostringstream s;
  s << "coupled model: " << wheelset_modes() << " wheelset modes (" << wheelset_->summary() << "); "
    << track_->summary() << "; " << table_->summary() << "; spin " << spin_rad_s_ << " rad/s; "
    << boundary_.summary();
  if (curving_) s << "\nfrom the vehicle's " << curving_->summary();
  return s.str();
}

}  // namespace railvv::simulation
