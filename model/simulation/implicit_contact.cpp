#include "model/simulation/implicit_contact.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace railvv::simulation {

namespace {

// The points in contact (wheel, point), in order; each has 3 unknowns.
struct Unknowns {
  std::array<int, 2 * kPoints> wheel_of{}, point_of{};
  int points = 0;
};

// The linearised system for M points in contact, in fixed-size matrices: with Eigen's
// dynamic-size ones (at most 18 x 18) the solve took 1.2 us of a 23 us fast step, most of it in
// the dynamic LU's overhead at these sizes.
template <int M>
ContactIncrements solve_fixed(const ImplicitContactSystem& sys, const Unknowns& u) {
  using Square = Eigen::Matrix<double, 3 * M, 3 * M>;
  using Column = Eigen::Matrix<double, 3 * M, 1>;
  const auto& wheel_of = u.wheel_of;
  const auto& point_of = u.point_of;
  ContactIncrements r;
  // Per point its offset matrix E and its rail's compliance through it, R E^T: each pair of a
  // wheel's points then adds E_a (R E_b^T).
  std::array<Eigen::Matrix<double, 3, 5>, M> E;
  std::array<Eigen::Matrix<double, 5, 3>, M> RqEt, RvEt;
  for (int a = 0; a < M; ++a) {
    const int w = wheel_of[a];
    E[a] = track::offset_matrix(sys.rail_offset_m[w][point_of[a]]);
    RqEt[a].noalias() = sys.rail_position[w] * E[a].transpose();
    RvEt[a].noalias() = sys.rail_velocity[w] * E[a].transpose();
  }
  Square Gq, Gv;
  for (int a = 0; a < M; ++a) {
    for (int b = 0; b < M; ++b) {
      const int wa = wheel_of[a], wb = wheel_of[b];
      Gq.template block<3, 3>(3 * a, 3 * b) = sys.wheel_position.block<3, 3>(3 * wa, 3 * wb);
      Gv.template block<3, 3>(3 * a, 3 * b) = sys.wheel_velocity.block<3, 3>(3 * wa, 3 * wb);
      if (wa != wb) continue;
      // The rail moves against the wheel (its load is -F): its compliance adds.
      Gq.template block<3, 3>(3 * a, 3 * b).noalias() += E[a] * RqEt[b];
      Gv.template block<3, 3>(3 * a, 3 * b).noalias() += E[a] * RvEt[b];
    }
  }
  Square JG;
  Column rhs, Jk, kq, kv;
  for (int a = 0; a < M; ++a) {
    const int w = wheel_of[a], i = point_of[a];
    const Eigen::Matrix<double, 3, 6>& J = sys.jacobian[w].point[i];
    JG.template middleRows<3>(3 * a).noalias() =
        J.leftCols<3>() * Gq.template middleRows<3>(3 * a) + J.rightCols<3>() * Gv.template middleRows<3>(3 * a);
    kq.template segment<3>(3 * a) = sys.known_displacement[w][i];
    kv.template segment<3>(3 * a) = sys.known_velocity[w][i];
    Jk.template segment<3>(3 * a) = J.leftCols<3>() * sys.known_displacement[w][i] + J.rightCols<3>() * sys.known_velocity[w][i];
    rhs.template segment<3>(3 * a) = sys.predicted_minus_old[w][i] + Jk.template segment<3>(3 * a);
  }
  const Square A = Square::Identity() - JG;
  const Column D = A.partialPivLu().solve(rhs);
  if (!D.allFinite()) throw std::runtime_error("implicit contact: the linearised contact system is singular");
  const Column dq = Gq * D + kq, dv = Gv * D + kv, dF = JG * D + Jk;
  for (int a = 0; a < M; ++a) {
    const int w = wheel_of[a], i = point_of[a];
    r.force_change[w][i] = dF.template segment<3>(3 * a);
    r.displacement[w][i] = dq.template segment<3>(3 * a);
    r.velocity[w][i] = dv.template segment<3>(3 * a);
  }
  return r;
}

}  // namespace

ContactJacobian contact_jacobian(const CoupledModel& model, Side wheel, const WheelRail& at, const contact::WheelInput& in) {
  // Each point's force depends on its own input alone, and its motion enters the force model
  // (ContactForceModel) through three numbers only: the penetration, the relative displacement
  // along the normal into the rail n; the relative velocity along x; and along the contact plane's
  // lateral direction t (the creepages). So J = [dF/dp n^T, dF/dv_x e_x^T + dF/dv_t t^T]
  // (tests/test_fast_path.cpp checks all six columns against central differences, which a force
  // model with another input would fail).
  contact::WheelForceDerivatives d;
  model.contact_forces().derivatives(wheel, at.geometry, in, model.running_conditions(), at.forces, d);
  ContactJacobian J;
  for (int i = 0; i < kPoints; ++i) {
    J.point[i].leftCols<3>() = d[i].penetration_N_per_m * contact::normal_into_rail(wheel, at.geometry, i).transpose();
    J.point[i].rightCols<3>() = d[i].longitudinal_velocity_N_s_per_m * Eigen::RowVector3d::UnitX() +
                                d[i].lateral_velocity_N_s_per_m * contact::lateral_tangent(wheel, at.geometry, i).transpose();
  }
  return J;
}

ContactIncrements solve_contact_increments(const ImplicitContactSystem& sys) {
  Unknowns u;
  for (int w = 0; w < 2; ++w) {
    for (int i = 0; i < kPoints; ++i) {
      if (sys.in_contact[w][i]) u.wheel_of[u.points] = w, u.point_of[u.points] = i, ++u.points;
    }
  }
  static_assert(2 * kPoints == 6, "solve_contact_increments dispatches up to six points in contact");
  switch (u.points) {
    case 0:
      return {};
    case 1:
      return solve_fixed<1>(sys, u);
    case 2:
      return solve_fixed<2>(sys, u);
    case 3:
      return solve_fixed<3>(sys, u);
    case 4:
      return solve_fixed<4>(sys, u);
    case 5:
      return solve_fixed<5>(sys, u);
    default:
      return solve_fixed<6>(sys, u);
  }
}

void apply_increments(Side wheel, const ContactIncrements& d, WheelRail& out) {
  const int w = geometry::index(wheel);
  contact::WheelForces& f = out.forces;
  for (int i = 0; i < kPoints; ++i) {
    if (!f.points[i].in_contact) continue;
    const Eigen::Vector3d n = contact::normal_into_rail(wheel, out.geometry, i);
    const Eigen::Vector3d& dF = d.force_change[w][i];
    f.points[i].on_wheel_N += dF;
    // The normal force is along -n on the wheel; the creep forces are normal to n.
    f.points[i].normal_N -= n.dot(dF);
    f.on_wheel_N += dF;
    out.penetration_m[i] += n.dot(d.displacement[w][i]);
  }
  f.longitudinal_N = -f.on_wheel_N.x();
  f.lateral_N = -f.on_wheel_N.y();
  f.vertical_N = f.on_wheel_N.z();
}

}  // namespace railvv::simulation
