#include "model/contact/contact_forces.hpp"

#include <cmath>
#include <limits>

namespace railvv::contact {

using geometry::Side;

namespace {

// The point's directions (the header comment) from sigma and its sin, cos of gamma.
Eigen::Vector3d normal(double sigma, double sg, double cg) { return {0.0, sigma * sg, -cg}; }
Eigen::Vector3d tangent(double sigma, double sg, double cg) { return {0.0, cg, sigma * sg}; }

// A point's force on the wheel from its normal and creep forces (evaluate()'s last step), linear in
// them: so also the change of the force from theirs.
Eigen::Vector3d on_wheel(double sigma, double sg, double cg, double normal_N, const CreepForce& creep) {
  return {creep.longitudinal_N, -normal_N * sigma * sg + creep.lateral_N * cg, normal_N * cg + creep.lateral_N * sigma * sg};
}

}  // namespace

Eigen::Vector3d normal_into_rail(Side wheel, double gamma) {
  return normal(geometry::side_sign(wheel), std::sin(gamma), std::cos(gamma));
}

Eigen::Vector3d lateral_tangent(Side wheel, double gamma) {
  return tangent(geometry::side_sign(wheel), std::sin(gamma), std::cos(gamma));
}

Eigen::Vector3d normal_into_rail(Side wheel, const WheelContactGeometry& g, int i) {
  return normal(geometry::side_sign(wheel), g.sin_gamma[i], g.cos_gamma[i]);
}

Eigen::Vector3d lateral_tangent(Side wheel, const WheelContactGeometry& g, int i) {
  return tangent(geometry::side_sign(wheel), g.sin_gamma[i], g.cos_gamma[i]);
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
    const double sg = g.sin_gamma[i], cg = g.cos_gamma[i];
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
    f.on_wheel_N = on_wheel(sigma, sg, cg, f.normal_N, f.creep);
    out.on_wheel_N += f.on_wheel_N;
  }
  out.longitudinal_N = -out.on_wheel_N.x();
  out.lateral_N = -out.on_wheel_N.y();
  out.vertical_N = out.on_wheel_N.z();
}

void ContactForceModel::derivatives(Side wheel, const WheelContactGeometry& g, const WheelInput& in,
                                    const RunningConditions& run, const WheelForces& forces, WheelForceDerivatives& out) const {
  if (law_ == CreepLaw::fastsim) {
    constexpr double kPenetrationStep_m = 1e-8, kVelocityStep_m_s = 1e-5;
    WheelForces perturbed;
    for (int k = 0; k < 3; ++k) {
      WheelInput p = in;
      const double step = k == 0 ? kPenetrationStep_m : kVelocityStep_m_s;
      for (int i = 0; i < kMaxContactPoints; ++i) {
        if (!g.points[i].active) continue;
        if (k == 0) {
          p.points[i].penetration_m += step;
        } else if (k == 1) {
          p.points[i].relative_velocity_m_s.x() += step;
        } else {
          p.points[i].relative_velocity_m_s += step * lateral_tangent(wheel, g, i);
        }
      }
      evaluate(wheel, g, p, run, perturbed);
      for (int i = 0; i < kMaxContactPoints; ++i) {
        const Eigen::Vector3d d = (perturbed.points[i].on_wheel_N - forces.points[i].on_wheel_N) / step;
        (k == 0 ? out[i].penetration_N_per_m : k == 1 ? out[i].longitudinal_velocity_N_s_per_m : out[i].lateral_velocity_N_s_per_m) = d;
      }
    }
    return;
  }
  const double sigma = geometry::side_sign(wheel);
  const double inv_v = 1.0 / run.speed_m_s;
  for (int i = 0; i < kMaxContactPoints; ++i) {
    const PointForce& f = forces.points[i];
    PointForceDerivatives& d = out[i];
    if (!f.in_contact) {
      d = PointForceDerivatives{};
      continue;
    }
    const ContactPoint& q = g.points[i];
    const double sg = g.sin_gamma[i], cg = g.cos_gamma[i];
    const EllipticContact c{f.a_m, f.b_m, f.normal_N, {q.c11, q.c22, q.c23}};
    // N = C p^1.5: dN/dp = 1.5 N / p; a, b ~ N^(1/3): da/dp = a / (2 p).
    const double p = in.points[i].penetration_m;
    const EllipticContact dc{0.5 * f.a_m / p, 0.5 * f.b_m / p, 1.5 * f.normal_N / p, c.kalker};
    const ShenHedrickElkinsTangent tangent(c, f.creepage, shear_modulus_Pa_, friction_);
    d.penetration_N_per_m = on_wheel(sigma, sg, cg, dc.normal_N, tangent.along(dc, {}));
    // The creepages move by dv / V along their own axes (evaluate()'s xi_x and xi_y).
    const EllipticContact held{0.0, 0.0, 0.0, c.kalker};
    d.longitudinal_velocity_N_s_per_m = on_wheel(sigma, sg, cg, 0.0, tangent.along(held, {inv_v, 0.0, 0.0}));
    d.lateral_velocity_N_s_per_m = on_wheel(sigma, sg, cg, 0.0, tangent.along(held, {0.0, inv_v, 0.0}));
  }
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
