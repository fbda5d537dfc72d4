#include "model/simulation/implicit_contact.hpp"

#include <cmath>
#include <stdexcept>

namespace railvv::simulation {

namespace {

// Finite-difference steps: a small fraction of a typical 0.1 mm penetration and of a typical
// creep velocity (creepage 1e-3 at 40 m/s), well above round-off in the force.
constexpr double kDisplacementStep_m = 1e-8;
constexpr double kVelocityStep_m_s = 1e-5;

constexpr int kMaxUnknowns = 3 * 2 * kPoints;
using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxUnknowns, kMaxUnknowns>;
using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxUnknowns, 1>;

}  // namespace

ContactJacobian contact_jacobian(const CoupledModel& model, Wheel wheel, const WheelRail& at, const contact::WheelInput& in) {
  // Each point's force depends on its own input alone: one perturbation of all points at once
  // gives every point's derivative.
  ContactJacobian J;
  contact::WheelForces perturbed;
  for (int k = 0; k < 6; ++k) {
    contact::WheelInput p = in;
    const double step = k < 3 ? kDisplacementStep_m : kVelocityStep_m_s;
    for (int i = 0; i < kPoints; ++i) {
      if (!at.geometry.points[i].active) continue;
      if (k < 3) {
        p.points[i].penetration_m += step * contact::normal_into_rail(wheel, at.geometry.points[i].gamma_rad)(k);
      } else {
        p.points[i].relative_velocity_m_s(k - 3) += step;
      }
    }
    model.contact_forces().evaluate(wheel, at.geometry, p, model.running_conditions(), perturbed);
    for (int i = 0; i < kPoints; ++i) J.point[i].col(k) = (perturbed.points[i].on_wheel_N - at.forces.points[i].on_wheel_N) / step;
  }
  return J;
}

ContactIncrements solve_contact_increments(const ImplicitContactSystem& sys) {
  // The points in contact, in order; each has 3 unknowns.
  std::array<int, 2 * kPoints> wheel_of{}, point_of{};
  int m = 0;
  for (int w = 0; w < 2; ++w) {
    for (int i = 0; i < kPoints; ++i) {
      if (sys.in_contact[w][i]) wheel_of[m] = w, point_of[m] = i, ++m;
    }
  }
  ContactIncrements r;
  if (m == 0) return r;
  Square Gq(3 * m, 3 * m), Gv(3 * m, 3 * m);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) {
      const int wa = wheel_of[a], wb = wheel_of[b];
      Gq.block<3, 3>(3 * a, 3 * b) = sys.wheel_position.block<3, 3>(3 * wa, 3 * wb);
      Gv.block<3, 3>(3 * a, 3 * b) = sys.wheel_velocity.block<3, 3>(3 * wa, 3 * wb);
      if (wa != wb) continue;
      // The rail moves against the wheel (its load is -F): its compliance adds.
      const auto Ea = track::offset_matrix(sys.rail_offset_m[wa][point_of[a]]);
      const auto Eb = track::offset_matrix(sys.rail_offset_m[wb][point_of[b]]);
      Gq.block<3, 3>(3 * a, 3 * b) += Ea * sys.rail_position[wa] * Eb.transpose();
      Gv.block<3, 3>(3 * a, 3 * b) += Ea * sys.rail_velocity[wa] * Eb.transpose();
    }
  }
  Square JG(3 * m, 3 * m);
  Column rhs(3 * m), Jk(3 * m), kq(3 * m), kv(3 * m);
  for (int a = 0; a < m; ++a) {
    const int w = wheel_of[a], i = point_of[a];
    const Eigen::Matrix<double, 3, 6>& J = sys.jacobian[w].point[i];
    JG.middleRows(3 * a, 3).noalias() = J.leftCols<3>() * Gq.middleRows(3 * a, 3) + J.rightCols<3>() * Gv.middleRows(3 * a, 3);
    kq.segment<3>(3 * a) = sys.known_displacement[w][i];
    kv.segment<3>(3 * a) = sys.known_velocity[w][i];
    Jk.segment<3>(3 * a) = J.leftCols<3>() * sys.known_displacement[w][i] + J.rightCols<3>() * sys.known_velocity[w][i];
    rhs.segment<3>(3 * a) = sys.predicted_minus_old[w][i] + Jk.segment<3>(3 * a);
  }
  const Square A = Square::Identity(3 * m, 3 * m) - JG;
  const Column D = A.partialPivLu().solve(rhs);
  if (!D.allFinite()) throw std::runtime_error("implicit contact: the linearised contact system is singular");
  const Column dq = Gq * D + kq, dv = Gv * D + kv, dF = JG * D + Jk;
  for (int a = 0; a < m; ++a) {
    const int w = wheel_of[a], i = point_of[a];
    r.force_change[w][i] = dF.segment<3>(3 * a);
    r.displacement[w][i] = dq.segment<3>(3 * a);
    r.velocity[w][i] = dv.segment<3>(3 * a);
  }
  return r;
}

void apply_increments(Wheel wheel, const ContactIncrements& d, WheelRail& out) {
  const int w = geometry::index(wheel);
  contact::WheelForces& f = out.forces;
  for (int i = 0; i < kPoints; ++i) {
    if (!f.points[i].in_contact) continue;
    const Eigen::Vector3d n = contact::normal_into_rail(wheel, out.geometry.points[i].gamma_rad);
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
