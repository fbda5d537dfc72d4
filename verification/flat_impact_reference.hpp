// An independent small model of a wheel flat's first loss of contact and impact on a rigid rail:
// the unsprung mass m (half the rigid wheelset per wheel) under its static wheel load P, held by
// the axle box's spring-damper (k, c, about the static position), on a nonlinear Hertz contact
// N = C delta^(3/2) (no tension) with a rail that does not move, the wheel's radial deviation z(c)
// (the rounded flat, z = -(d/2)(1 + cos(2 pi c / l)) for |c| <= l/2, written here from its
// definition, not taken from model/excitation/) entering the penetration:
//
//   m y'' = P - F(y + z(V t - R0 theta0)) - k (y - y0) - c y',   F(y0) = P (solved by bisection).
//
// y is the wheel centre's downward displacement, c(t) = V t - R0 theta0 the contact's circumferential
// offset from the flat's centre (theta0: where the flat sits at t = 0, counted from the contact
// against the rotation). Integrated by classical RK4 at a fixed step (the reference for the coupled
// model's "very stiff track, rigid wheelset" limit; verification/flat_impact_cases.cpp).
//
//   FlatImpactInputs in;  in.mass_kg = 687.5; in.static_load_N = 60e3; in.points = {{C, 0.0, 0.024}};
//   FlatImpactResult r = simulate_flat_impact(in);   // r.loss_s, r.recontact_s, r.peak_N, r.peak_s
#pragma once

#include <vector>

namespace railvv::verification {

struct FlatImpactInputs {
  double mass_kg = 0.0;
  double static_load_N = 0.0;
  struct Point {
    double hertz_C = 0.0;  // N = C delta^1.5, N/m^1.5
    double gap_m = 0.0;    // undeformed distance along the normal at the centred wheelset
    double gamma_rad = 0.0;
  };
  std::vector<Point> points;
  double suspension_stiffness_N_per_m = 0.0;
  double suspension_damping_Ns_per_m = 0.0;
  double speed_m_s = 0.0;
  double wheel_radius_m = 0.46;
  double flat_angle_rad = 0.0;
  double flat_length_m = 0.05;
  double flat_depth_m = 0.0;              // d
  double duration_s = 0.0;
  double step_s = 1e-7;
};

struct FlatImpactResult {
  double loss_s = -1.0;       // first instant the contact force vanishes (-1: never)
  double recontact_s = -1.0;  // first instant after it that the force returns
  double peak_N = 0.0;        // largest force after the loss of contact
  double peak_s = 0.0;
  std::vector<double> t_s, force_N;  // every 10th step
};

// The static vertical approach of the points under `load_N` (vertical force sum N_i cos gamma_i = load)
// and each point's normal force there.
struct StaticContact {
  double approach_m = 0.0;
  std::vector<double> normal_N;
};
StaticContact static_contact(const std::vector<FlatImpactInputs::Point>& points, double load_N);

// Throws std::invalid_argument for non-positive mass, load, C, speed, step or duration, or no point.
FlatImpactResult simulate_flat_impact(const FlatImpactInputs& in);

}  // namespace railvv::verification
