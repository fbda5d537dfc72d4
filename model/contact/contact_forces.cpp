#include "model/contact/contact_forces.hpp"

#include <cmath>
#include <limits>

namespace railvv::contact {

using geometry::Side;

Eigen::Vector3d normal_into_rail(Side wheel, double gamma) {
  const double sigma = geometry::side_sign(wheel);
  return {0.0, sigma * std::sin(gamma), -std::cos(gamma)};
}

Eigen::Vector3d lateral_tangent(Side wheel, double gamma) {
  const double sigma = geometry::side_sign(wheel);
  return {0.0, std::cos(gamma), sigma * std::sin(gamma)};
}

ContactForceModel::ContactForceModel(const ContactOptions& o)
    : shear_modulus_Pa_(o.shear_modulus_Pa()),
      friction_(o.friction),
      reference_load_N_(o.reference_load_N),
      law_(o.creep_law),
      fastsim_(o.fastsim_cells, o.fastsim_cells) {}

void ContactForceModel::evaluate(Side wheel, const WheelContactGeometry& g, const WheelInput& in,
                                 const RunningConditions& run, WheelForces& out) const {
  const double sigma = geometry::side_sign(wheel);
  const double inv_v = 1.0 / run.speed_m_s;
  out.on_wheel_N.setZero();
  for (int i = 0; i < kMaxContactPoints; ++i) {
    PointForce& f = out.points[i];
    const ContactPoint& p = g.points[i];
    const double pen = in.points[i].penetration_m;
    if (!p.active || !(pen > 0.0)) {
      f = PointForce{};
      continue;
    }
    f.in_contact = true;
    f.normal_N = p.hertz_C * pen * std::sqrt(pen);
    const double scale = std::cbrt(f.normal_N / reference_load_N_);
    f.a_m = p.a_ref_m * scale;
    f.b_m = p.b_ref_m * scale;
    const double sg = std::sin(p.gamma_rad), cg = std::cos(p.gamma_rad);
    const Eigen::Vector3d& dv = in.points[i].relative_velocity_m_s;
    const double dv_t = cg * dv.y() + sigma * sg * dv.z();
    f.creepage.longitudinal = dv.x() * inv_v - p.dR_m / run.rolling_radius_m +
                              sigma * run.half_running_distance_m * run.curvature_1_per_m;
    f.creepage.lateral = dv_t * inv_v - in.angle_of_attack_rad * cg;
    f.creepage.spin_per_m = in.points[i].relative_spin_rad_s * inv_v -
                            sigma * sg / run.rolling_radius_m - run.curvature_1_per_m * cg;
    const EllipticContact c{f.a_m, f.b_m, f.normal_N, {p.c11, p.c22, p.c23}};
    f.creep = law_ == CreepLaw::fastsim
                  ? fastsim_.solve(c, f.creepage, shear_modulus_Pa_, friction_)
                  : shen_hedrick_elkins(c, f.creepage, shear_modulus_Pa_, friction_);
    // On the wheel: N along -n (out of the rail), creep along l and t.
    f.on_wheel_N = {f.creep.longitudinal_N, -f.normal_N * sigma * sg + f.creep.lateral_N * cg,
                    f.normal_N * cg + f.creep.lateral_N * sigma * sg};
    out.on_wheel_N += f.on_wheel_N;
  }
  out.longitudinal_N = -out.on_wheel_N.x();
  out.lateral_N = -out.on_wheel_N.y();
  out.vertical_N = out.on_wheel_N.z();
}

double table_slope_force_N(const WheelContactGeometry& g, const WheelInput& in, const WheelForces& forces) {
  double F = 0.0;
  for (int i = 0; i < kMaxContactPoints; ++i) {
    if (!forces.points[i].in_contact) continue;
    const double p = in.points[i].penetration_m;
    F += forces.points[i].normal_N * g.slopes[i].delta - 0.4 * g.slopes[i].hertz_C * p * p * std::sqrt(p);
  }
  return F;
}

void PenetrationState::reset(Side wheel, const WheelContactGeometry& g,
                             const Displacements& rel, double approach_m) {
  (void)wheel;
  for (int i = 0; i < kMaxContactPoints; ++i) {
    active_[i] = g.points[i].active;
    delta_[i] = g.points[i].delta_m;
    gamma_[i] = g.points[i].gamma_rad;
    p_[i] = approach_m - delta_[i];
    r_[i] = rel[i];
  }
}

void PenetrationState::update(Side wheel, const WheelContactGeometry& g,
                              const Displacements& rel, const Displacements* previous_at_these_points) {
  const Displacements& before = previous_at_these_points ? *previous_at_these_points : r_;
  double approach = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kMaxContactPoints; ++i) {
    if (active_[i]) approach = std::max(approach, p_[i] + delta_[i]);
  }
  for (int i = 0; i < kMaxContactPoints; ++i) {
    const ContactPoint& q = g.points[i];
    if (!q.active) {
      active_[i] = false;
      continue;
    }
    if (active_[i]) {
      p_[i] += normal_into_rail(wheel, 0.5 * (q.gamma_rad + gamma_[i])).dot(rel[i] - before[i]) - (q.delta_m - delta_[i]);
    } else {
      // Born this step: the wheel's approach (from the other points) less its own distance.
      p_[i] = std::isfinite(approach) ? approach - q.delta_m : -q.delta_m;
      active_[i] = true;
    }
    delta_[i] = q.delta_m;
    gamma_[i] = q.gamma_rad;
    r_[i] = rel[i];
  }
}

}  // namespace railvv::contact
