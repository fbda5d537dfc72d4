#include "model/vehicle/vehicle_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "model/wheelset/eulerian_matrices.hpp"

namespace railvv::vehicle {

using geometry::Side;

namespace {

constexpr int kCarbody = 0;
constexpr double kScale = 1e-3;  // unknowns in mm and mrad (and e in 1e-3); residuals in kN and kN m
constexpr double kWallStiffness_N_per_m = 1e9;  // of the order of a wheel's Hertz contact

// Where body b's six unknowns start in x (the carbody has no x: its entries start at its y).
int offset(int body) { return body == kCarbody ? -1 : 6 * body - 1; }

double unknown(const double* x, int body, int k) {
  const int i = offset(body) + k;
  return i < 0 ? 0.0 : kScale * x[i];
}

// A point of a body given in its coordinates (from its centre of mass), in its trajectory frame.
Eigen::Vector3d lever(const BodyDisplacement& d, const Eigen::Vector3d& r) { return r + d.rotation_rad.cross(r); }

// A wheelset's axle, turned by its roll and yaw: the axis it spins about on its journals.
Eigen::Vector3d axle_direction(const BodyDisplacement& d) { return Eigen::Vector3d(-d.rotation_rad.z(), 1.0, d.rotation_rad.x()); }

// A point given in the trajectory frame at place s_from, in the one at s_from + d along the curve.
struct FrameChange {
  double angle = 0.0;  // d / R: the later frame is turned by -d/R about Z_T
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the later frame's origin in the earlier one
  FrameChange(double d, double curvature) : angle(d * curvature) {
    origin = curvature == 0.0 ? Eigen::Vector3d(d, 0.0, 0.0)
                              : Eigen::Vector3d(std::sin(angle) / curvature, -(1.0 - std::cos(angle)) / curvature, 0.0);
  }
  Eigen::Vector3d point(const Eigen::Vector3d& p) const { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * (p - origin); }
  Eigen::Vector3d vector_back(const Eigen::Vector3d& v) const { return Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitZ()) * v; }
};

}  // namespace

int wheelset_body(int wheelset) {
  if (wheelset < 1 || wheelset > kWheelsets) throw std::invalid_argument("vehicle: wheelset numbers are 1 to 4");
  return 2 + wheelset;
}

VehicleModel::VehicleModel(const VehicleOptions& options, const contact::ContactTable& table,
                           const contact::ContactForceModel& forces, const contact::ContactOptions& contact)
    : options_(options), table_(&table), forces_(&forces), contact_(contact), axle_height_m_(table.centre_height(0.0)) {
  double steepest_rad = 0.0;
  for (const contact::ContactTableRow& row : table.rows()) {
    for (const contact::WheelContactGeometry& wheel : row.wheels) {
      for (const contact::ContactPoint& p : wheel.points) {
        if (p.active) steepest_rad = std::max(steepest_rad, p.gamma_rad);
      }
    }
  }
  const double t = std::tan(steepest_rad), mu = contact.friction;
  nadal_limit_ = (t - mu) / (1.0 + mu * t);
  const VehicleOptions& o = options_;
  const double g = gravity_m_s2();
  const double L = o.half_bogie_distance_m, a = o.half_wheelbase_m;
  const double carbody = o.carbody_mass_kg(g);
  if (!(carbody > 0.0)) {
    throw std::invalid_argument("vehicle: the axle load leaves no mass for the carbody (" + std::to_string(carbody) + " kg)");
  }
  bodies_[kCarbody] = {carbody, o.carbody_cg_height_m, 0.0};
  bodies_[1] = {o.bogie_mass_kg, o.bogie_cg_height_m, L};
  bodies_[2] = {o.bogie_mass_kg, o.bogie_cg_height_m, -L};
  for (int w = 1; w <= kWheelsets; ++w) {
    const double bogie_place = w <= 2 ? L : -L;
    bodies_[wheelset_body(w)] = {o.wheelset_mass_kg, axle_height_m_, bogie_place + (w % 2 == 1 ? a : -a)};
  }
  const auto stiffness = [](const SpringStiffness& k) {
    return Eigen::Vector3d(k.longitudinal_N_per_m, k.lateral_N_per_m, k.vertical_N_per_m);
  };
  for (int bogie = 1; bogie <= 2; ++bogie) {
    const double d = bodies_[bogie].place_m;
    for (double sigma : {1.0, -1.0}) {
      springs_.push_back({kCarbody, bogie, d, Eigen::Vector3d(d, sigma * o.secondary_y_m, o.secondary_height_m - o.carbody_cg_height_m),
                          Eigen::Vector3d(0.0, sigma * o.secondary_y_m, o.secondary_height_m - o.bogie_cg_height_m),
                          stiffness(o.secondary), Eigen::Vector3d(0.0, 0.0, -0.25 * carbody * g)});
    }
  }
  for (int w = 1; w <= kWheelsets; ++w) {
    const int body = wheelset_body(w), bogie = w <= 2 ? 1 : 2;
    const double d = bodies_[body].place_m - bodies_[bogie].place_m;
    for (double sigma : {1.0, -1.0}) {
      springs_.push_back({bogie, body, d, Eigen::Vector3d(d, sigma * o.axle_box_y_m, axle_height_m_ - o.bogie_cg_height_m),
                          Eigen::Vector3d(0.0, sigma * o.axle_box_y_m, 0.0), stiffness(o.primary),
                          Eigen::Vector3d(0.0, 0.0, -0.25 * (0.5 * carbody + o.bogie_mass_kg) * g)});
    }
  }
}

VehicleModel::Unknowns VehicleModel::tangent_start() const {
  Unknowns x{};
  contact::WheelContactGeometry geometry;
  table_->interpolate(Side::outer, 0.0, geometry);
  const int i = contact::primary_point(geometry);
  const double load = 0.5 * options_.axle_load_N;
  const double approach = std::pow(load / geometry.points[i].hertz_C, 2.0 / 3.0) / geometry.cos_gamma[i];
  for (int w = 1; w <= kWheelsets; ++w) x[offset(wheelset_body(w)) + 2] = -approach / kScale;
  return x;
}

bool VehicleModel::residual(const double* x, const CurvingConditions& c, double* r) const { return evaluate(x, c, nullptr, r); }

VehicleState VehicleModel::state(const double* x, const CurvingConditions& c) const {
  VehicleState s;
  if (!evaluate(x, c, &s, s.residual.data())) {
    throw std::invalid_argument("vehicle: the state is not finite");
  }
  return s;
}

bool VehicleModel::evaluate(const double* x, const CurvingConditions& c, VehicleState* out, double* r) const {
  const double kappa = c.curvature_1_per_m;
  const wheelset::FrameMotion frame = wheelset::FrameMotion::steady_curve(
      c.speed_m_s, kappa == 0.0 ? INFINITY : 1.0 / kappa, c.cant_angle_rad, table_->centred_rolling_radius_m());
  const Eigen::Vector3d load_per_kg = frame.gravity_m_s2 - frame.origin_acceleration_m_s2;

  std::array<BodyDisplacement, kBodies> pose{};
  std::array<Eigen::Vector3d, kBodies> force, moment;
  for (int b = 0; b < kBodies; ++b) {
    for (int k = 0; k < 3; ++k) {
      pose[b].translation_m(k) = unknown(x, b, k);
      pose[b].rotation_rad(k) = unknown(x, b, 3 + k);
    }
    force[b] = bodies_[b].mass_kg * load_per_kg;
    moment[b].setZero();
  }

  // The wheelsets: their place on the table's rigid kinematics, then their contacts.
  contact::RunningConditions running{c.speed_m_s, table_->centred_rolling_radius_m(), kappa,
                                     contact_.layout.taping_half_distance_m()};
  for (int w = 1; w <= kWheelsets; ++w) {
    const int b = wheelset_body(w);
    BodyDisplacement& d = pose[b];
    // Beyond the table's range the contact is taken at its edge and a stiff wall pushes the
    // wheelset back: the solver's trial steps may leave the range, a solution never does
    // (solve_steady_curving refuses one near the edge), and Ceres sees no failed evaluation.
    const double y_trial = d.translation_m.y();
    if (!std::isfinite(y_trial)) return false;
    const double y = std::clamp(y_trial, table_->lateral_min_m(), table_->lateral_max_m());
    force[b].y() -= kWallStiffness_N_per_m * (y_trial - y);
    const double dz = d.translation_m.z(), droll = d.rotation_rad.x(), spin_creepage = d.rotation_rad.y();
    const double height = table_->centre_height(y) + dz;
    d.translation_m.z() = height - axle_height_m_;
    d.rotation_rad.x() = table_->roll(y) + droll;
    d.rotation_rad.y() = 0.0;  // the wheelset turns on its journals: its angle is no state
    // The spin's gyroscopic moment: the contacts and springs supply d/dt(I Omega) = omega x I Omega.
    const double spin = frame.spin_rad_s * (1.0 + spin_creepage);
    moment[b] -= frame.angular_velocity_rad_s.cross(options_.wheelset_spin_inertia_kg_m2 * spin * axle_direction(d));
    WheelsetCurving* report = out ? &out->wheelsets[w - 1] : nullptr;
    if (report) {
      report->lateral_m = y_trial;
      report->angle_of_attack_rad = d.rotation_rad.z();
      report->roll_rad = d.rotation_rad.x();
      report->spin_creepage = spin_creepage;
    }
    for (Side side : geometry::kSides) {
      const double sigma = geometry::side_sign(side);
      contact::WheelContactGeometry geometry;
      std::array<double, contact::kMaxContactPoints> weight{};
      table_->interpolate_fading(side, y, geometry, weight);
      contact::WheelInput in;
      in.angle_of_attack_rad = d.rotation_rad.z();
      std::array<Eigen::Vector3d, contact::kMaxContactPoints> arm;
      arm.fill(Eigen::Vector3d::Zero());
      for (int i = 0; i < contact::kMaxContactPoints; ++i) {
        const contact::ContactPoint& p = geometry.points[i];
        if (!p.active) continue;
        // From the axle centre to the point: across by its place on the rail, to the wheel's
        // plane on the yawed and rolled axle, down by the wheel's radius there (so that the creep
        // forces' torque about the axle is F r, as on the flexible wheel's surface).
        const double across = sigma * p.eta_m - y;
        arm[i] = Eigen::Vector3d(-d.rotation_rad.z() * across, across, d.rotation_rad.x() * across - p.rolling_radius_m);
        const Eigen::Vector3d beyond_kinematics = Eigen::Vector3d(0.0, 0.0, dz) + Eigen::Vector3d(droll, 0.0, 0.0).cross(arm[i]);
        in.points[i].penetration_m = contact::normal_into_rail(side, geometry, i).dot(beyond_kinematics) - p.delta_m;
        in.points[i].relative_velocity_m_s = Eigen::Vector3d(-spin_creepage * c.speed_m_s * p.rolling_radius_m / running.rolling_radius_m, 0.0, 0.0);
      }
      contact::WheelForces f;
      forces_->evaluate(side, geometry, in, running, f);
      f.on_wheel_N.setZero();
      for (int i = 0; i < contact::kMaxContactPoints; ++i) {
        contact::PointForce& pf = f.points[i];
        if (!pf.in_contact) continue;
        if (weight[i] < 1.0) {  // a point that appears or vanishes within this table interval
          pf.normal_N *= weight[i];
          pf.creep.longitudinal_N *= weight[i];
          pf.creep.lateral_N *= weight[i];
          pf.on_wheel_N *= weight[i];
        }
        f.on_wheel_N += pf.on_wheel_N;
        force[b] += pf.on_wheel_N;
        moment[b] += arm[i].cross(pf.on_wheel_N);
      }
      f.longitudinal_N = -f.on_wheel_N.x();
      f.lateral_N = -f.on_wheel_N.y();
      f.vertical_N = f.on_wheel_N.z();
      if (contact_.penetration == contact::PenetrationIncrement::material_points) {
        // The table's slope force at the taping line, as the flexible model applies it.
        const double F = contact::table_slope_force_N(geometry, in, f);
        f.on_wheel_N.y() += F;
        f.lateral_N = -f.on_wheel_N.y();
        force[b].y() += F;
        moment[b] += Eigen::Vector3d(0.0, sigma * contact_.layout.taping_half_distance_m(), -height).cross(Eigen::Vector3d(0.0, F, 0.0));
      }
      if (!report) continue;
      WheelCurving& wc = report->wheels[geometry::index(side)];
      wc.geometry = geometry;
      wc.forces = f;
      for (int i = 0; i < contact::kMaxContactPoints; ++i) {
        const contact::PointForce& pf = f.points[i];
        if (!pf.in_contact) continue;
        ++wc.points_in_contact;
        wc.largest_contact_angle_rad = std::max(wc.largest_contact_angle_rad, geometry.points[i].gamma_rad);
        wc.flange_contact |= contact::classify(geometry.points[i].gamma_rad) == contact::PointKind::flange;
        wc.t_gamma_N += std::abs(pf.creep.longitudinal_N * pf.creepage.longitudinal + pf.creep.lateral_N * pf.creepage.lateral);
      }
      wc.y_over_q = sigma * f.lateral_N / f.vertical_N;
      wc.nadal_limit = nadal_limit_;
    }
  }

  // The springs, each deflected by the bodies' displacements and by the curve between them.
  for (const Spring& s : springs_) {
    const BodyDisplacement &P = pose[s.parent], &C = pose[s.child];
    const FrameChange change(s.distance_m, kappa);
    const Eigen::Vector3d parent_point = Eigen::Vector3d(0.0, 0.0, bodies_[s.parent].cg_height_m) + P.translation_m + lever(P, s.at_parent_m);
    const Eigen::Vector3d child_point = Eigen::Vector3d(0.0, 0.0, bodies_[s.child].cg_height_m) + C.translation_m + lever(C, s.at_child_m);
    const Eigen::Vector3d in_child = change.point(parent_point);
    const Eigen::Vector3d on_child = s.preload_on_child_N - s.stiffness_N_per_m.cwiseProduct(child_point - in_child);
    const Eigen::Vector3d on_parent = -change.vector_back(on_child);
    force[s.child] += on_child;
    moment[s.child] += lever(C, s.at_child_m).cross(on_child);
    force[s.parent] += on_parent;
    moment[s.parent] += lever(P, s.at_parent_m).cross(on_parent);
    if (out && s.child >= 3) {
      SeatLoads& seats = out->wheelsets[s.child - 3].seats;
      const int j = s.at_child_m.y() > 0.0 ? 0 : 1;
      seats.vertical_N[j] = -on_child.z();
      seats.lateral_N += on_child.y();
      seats.bogie_longitudinal_m[j] = in_child.x();
    }
  }
  if (options_.secondary_yaw_stiffness_Nm_per_rad > 0.0) {
    for (int bogie = 1; bogie <= 2; ++bogie) {
      // The carbody's yaw seen in the bogie's frame is its own plus the curve's turn d/R between them.
      const double twist = pose[bogie].rotation_rad.z() - pose[kCarbody].rotation_rad.z() - bodies_[bogie].place_m * kappa;
      const double M = -options_.secondary_yaw_stiffness_Nm_per_rad * twist;
      moment[bogie].z() += M;
      moment[kCarbody].z() -= M;
    }
  }

  for (int b = 0; b < kBodies; ++b) {
    for (int k = 0; k < 3; ++k) {
      const int i = offset(b) + k;
      if (i >= 0) r[i] = kScale * force[b](k);
      r[offset(b) + 3 + k] = kScale * moment[b](k);
    }
  }
  // A wheelset's journals carry no torque about its axle: its spin equation is the moment about
  // the axle alone (the springs, on the axle line, have none).
  for (int w = 1; w <= kWheelsets; ++w) {
    const int b = wheelset_body(w);
    r[offset(b) + 4] = kScale * moment[b].dot(axle_direction(pose[b]));
  }
  if (out) {
    out->bodies = pose;
    out->curving_resistance_N = -force[kCarbody].x();
  }
  for (int i = 0; i < kUnknowns; ++i) {
    if (!std::isfinite(r[i])) return false;
  }
  return true;
}

}  // namespace railvv::vehicle
