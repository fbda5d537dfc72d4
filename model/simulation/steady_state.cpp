#include "model/simulation/steady_state.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <sstream>

#include "model/simulation/static_track.hpp"

namespace railvv::simulation {

std::string SteadyStateOptions::summary() const {
  std::ostringstream s;
  s << "steady state: force tolerance " << force_tolerance_N << " N, at most " << max_newton_iterations
    << " Newton and " << max_outer_iterations << " outer iterations";
  return s.str();
}

std::string SteadyState::summary() const {
  std::ostringstream s;
  s << "steady state after " << outer_iterations << " outer / " << newton_iterations << " Newton iterations, residual "
    << residual_N << " N; spin-mode rate " << spin_rate_rad_s;
  for (Side w : geometry::kSides) {
    const WheelRail& r = evaluation.wheels[geometry::index(w)];
    s << "; " << geometry::name(w) << ": vertical " << r.forces.vertical_N << " N, lateral " << r.forces.lateral_N
      << " N, longitudinal " << r.forces.longitudinal_N << " N, y " << r.lateral_relative_m * 1e3 << " mm";
  }
  s << "; yaw " << evaluation.wheels[0].yaw_rad << " rad";
  return s.str();
}

namespace {

// acc += c x; the loads of the rails' residual flexibility superpose too (the static track is
// linear in them); their contact positions are the caller's.
void add_scaled(track::TrackState& acc, const track::TrackState& x, double c) {
  for (int k = 0; k < 2; ++k) acc.q[k] += c * x.q[k];
  acc.sleeper += c * x.sleeper;
  for (int k = 0; k < 2; ++k) {
    if (x.residual_loads[k].station.size() == 0) continue;
    track::RailLoads& a = acc.residual_loads[k];
    a.station += c * x.residual_loads[k].station;
    a.contact += c * x.residual_loads[k].contact;
  }
}

// The rigid-body + rail-force problem at fixed elastic coordinates. u = [the rigid modes'
// coordinates, the spin mode's slot holding its rate; the forces on the outer and inner rails].
class RigidProblem {
 public:
  // The rails' static responses to unit loads on the rail axis at each contact's position, one
  // per axis component (w_y, w_z, psi_x, psi_y, psi_z): a force at any offset on the head is a
  // combination of them (eq. 33's E^T), so the contacts may move without new solves.
  RigidProblem(const CoupledModel& m, std::vector<int> rigid, int spin, double scale)
      : m_(m), rigid_(std::move(rigid)), spin_(spin), scale_(scale), base_(m.initial_state()) {
    const StaticTrack statics(m.track_dynamics());
    const track::Track& t = m.track();
    for (Side w : geometry::kSides) {
      const track::Side side = w;
      const track::CyclicRail& rail = t.rail(side);
      track::ModeShapes phi(rail.mode_count());
      const double x = m.rail_position_m(w, 0.0);
      rail.shapes(x, phi);
      for (int c = 0; c < track::RailAxis::size; ++c) {
        std::array<Eigen::VectorXd, 2> Q{Eigen::VectorXd::Zero(t.rail(track::Side::outer).mode_count()),
                                         Eigen::VectorXd::Zero(t.rail(track::Side::inner).mode_count())};
        Q[geometry::index(side)] = phi.value.row(c).transpose();
        // The same unit load as a point load, for the residual flexibility (its three components).
        std::array<track::RailLoads, 2> contacts{};
        contacts[geometry::index(side)].contact_x_m = x;
        if (c < 3) contacts[geometry::index(side)].contact(c) = 1.0;
        unit_[geometry::index(w)][c] = statics.solve(Q, contacts);
      }
    }
  }

  void set_contacts(const std::array<double, 2>& eta) {
    eta_ = eta;
    for (Side w : geometry::kSides) offset_[geometry::index(w)] = track::offset_matrix(m_.rail_offset_m(w, eta[geometry::index(w)]));
  }
  const std::array<double, 2>& contacts() const { return eta_; }
  int size() const { return static_cast<int>(rigid_.size()) + 6; }
  CoupledState& base() { return base_; }
  const Evaluation& evaluation() const { return e_; }

  // Builds the state of u (into base_) and evaluates it.
  Eigen::VectorXd residual(const Eigen::VectorXd& u) {
    const int nr = static_cast<int>(rigid_.size());
    for (int k = 0; k < nr; ++k) {
      if (rigid_[k] == spin_) {
        base_.q(spin_) = 0.0;
        base_.qd(spin_) = u(k);
      } else {
        base_.q(rigid_[k]) = u(k);
      }
    }
    base_.track = m_.track_dynamics().rest_state();
    for (int j = 0; j < 2; ++j) {
      const track::AxisVector load = offset_[j].transpose() * u.segment<3>(nr + 3 * j) + correction_[j];
      for (int c = 0; c < track::RailAxis::size; ++c) add_scaled(base_.track, unit_[j][c], load(c));
    }
    for (Side w : geometry::kSides) base_.track.residual_loads[geometry::index(w)].contact_x_m = m_.rail_position_m(w, 0.0);
    base_.penetration_started = false;
    base_.t_s = 0.0;
    // The suspension's lateral and vertical springs act about the steady state itself.
    for (int j = 0; j < 2; ++j) base_.seat_reference[j] = m_.seat_displacement_m(static_cast<Side>(j), base_.q);
    // evaluate() records the evaluation's own loads for the rails' residual flexibility; keep the
    // superposed ones, with which the static track is in equilibrium, so that a run from this state
    // starts from the same evaluation.
    const std::array<track::RailLoads, 2> loads = base_.track.residual_loads;
    m_.evaluate(base_, e_);
    base_.track.residual_loads = loads;
    Eigen::VectorXd r(size());
    for (int k = 0; k < nr; ++k) r(k) = scale_ * e_.qdd(rigid_[k]);
    for (int j = 0; j < 2; ++j) r.segment<3>(nr + 3 * j) = u.segment<3>(nr + 3 * j) + e_.wheels[j].forces.on_wheel_N;
    return r;
  }

  // The rail load is applied as the primary point's force at its offset; the evaluation loads the
  // rail per point (each at its own offset, the table's slope force at the nominal point), which
  // moves the torsion moment (by 185 N m on the small test deck). The difference at u, kept as a
  // correction to the applied load, so that the static track carries the evaluation's own load (the
  // residual flexibility answers it at once, so a start on another load starts with a jump).
  // Returns whether it moved by more than tolerance_N (N, or N m).
  bool correct_loads(const Eigen::VectorXd& u, double tolerance_N) {
    const int nr = static_cast<int>(rigid_.size());
    double change = 0.0;
    for (int j = 0; j < 2; ++j) {
      const track::AxisVector c = e_.workspace.rail_load[j] - offset_[j].transpose() * u.segment<3>(nr + 3 * j);
      change = std::max(change, (c - correction_[j]).cwiseAbs().maxCoeff());
      correction_[j] = c;
    }
    return change > tolerance_N;
  }

  // The fraction of du that keeps each unknown's change within its trust bound.
  double step_limit(const Eigen::VectorXd& du) const {
    const int nr = static_cast<int>(rigid_.size());
    double f = 1.0;
    for (int k = 0; k < size(); ++k) {
      const double bound = k >= nr ? 2e4 : rigid_[k] == spin_ ? 10.0 : 1e-3 * scale_;
      if (std::abs(du(k)) > bound) f = std::min(f, bound / std::abs(du(k)));
    }
    return f;
  }

  Eigen::VectorXd steps() const {
    Eigen::VectorXd h(size());
    const int nr = static_cast<int>(rigid_.size());
    // Steps of about 1 um (a fiftieth of a contact-table row) and 1 N: small for the curvature
    // of the Hertz law, large against the table's interpolation kinks.
    for (int k = 0; k < nr; ++k) h(k) = rigid_[k] == spin_ ? 1e-3 : 1e-6 * scale_;
    h.tail(6).setConstant(1.0);
    return h;
  }

 private:
  const CoupledModel& m_;
  std::vector<int> rigid_;
  int spin_;
  double scale_;
  CoupledState base_;
  Evaluation e_;
  std::array<std::array<track::TrackState, track::RailAxis::size>, 2> unit_;
  std::array<Eigen::Matrix<double, 3, 5>, 2> offset_;
  std::array<track::AxisVector, 2> correction_{track::AxisVector::Zero(), track::AxisVector::Zero()};
  std::array<double, 2> eta_{};
};

// Distance of the primary contact from the track centre line, per wheel.
std::array<double, 2> primary_contacts(const Evaluation& e) {
  std::array<double, 2> eta{};
  for (int j = 0; j < 2; ++j) eta[j] = e.wheels[j].geometry.points[e.wheels[j].primary].eta_m;
  return eta;
}

}  // namespace

SteadyState solve_steady_state(const CoupledModel& m, const SteadyStateOptions& o) {
  const wheelset::ModalBasis& basis = m.wheelset().basis();
  const int n = m.wheelset_modes();
  std::vector<int> rigid, elastic;
  for (int i = 0; i < n; ++i) (basis.modes[i].rigid ? rigid : elastic).push_back(i);
  const int spin = m.spin_mode();
  const double mass = m.wheelset().section().integrals(m.scenario().wheelset.material.density_kg_per_m3).mass_kg;
  const double scale = std::sqrt(mass);
  RigidProblem problem(m, rigid, spin, scale);
  {
    contact::WheelContactGeometry centred;
    std::array<double, 2> eta{};
    for (Side w : geometry::kSides) {
      m.contact_table().interpolate(w, 0.0, centred);
      eta[geometry::index(w)] = centred.points[contact::primary_point(centred)].eta_m;
    }
    problem.set_contacts(eta);
  }

  // Start: the wheelset lowered by the Hertz approach and the rail's static deflection at half
  // the axle load on each wheel; those forces on the rails.
  const double N0 = 0.5 * m.scenario().wheelset.axle_load_N;
  contact::WheelContactGeometry g;
  m.contact_table().interpolate(Side::outer, 0.0, g);
  double C = 0.0;
  for (const auto& p : g.points) C = std::max(C, p.active ? p.hertz_C : 0.0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(problem.size());
  if (o.warm_start) {
    const CoupledState& w = o.warm_start->state;
    for (std::size_t k = 0; k < rigid.size(); ++k) u(k) = rigid[k] == spin ? w.qd(spin) : w.q(rigid[k]);
    for (int j = 0; j < 2; ++j) u.segment<3>(rigid.size() + 3 * j) = -o.warm_start->evaluation.wheels[j].forces.on_wheel_N;
    for (int i : elastic) problem.base().q(i) = w.q(i);
    problem.set_contacts(primary_contacts(o.warm_start->evaluation));
  } else {
    // The rail's vertical compliance at the contact: its deflection under 1 N, less the rail
    // irregularity there.
    Eigen::VectorXd probe = u;
    problem.residual(probe);
    const double unloaded = problem.evaluation().wheels[0].rail_vertical_m;
    for (int j = 0; j < 2; ++j) probe(rigid.size() + 3 * j + 2) = -1.0;
    problem.residual(probe);
    const double rail_per_N = unloaded - problem.evaluation().wheels[0].rail_vertical_m;
    const double drop = std::pow(N0 / C, 2.0 / 3.0) + rail_per_N * N0;
    for (std::size_t k = 0; k < rigid.size(); ++k) {
      if (rigid[k] != spin) u(k) = -drop * m.wheelset().tensors().translation(rigid[k], 2);
    }
    for (int j = 0; j < 2; ++j) u(rigid.size() + 3 * j + 2) = -N0;
  }

  Eigen::MatrixXd K_ee(elastic.size(), elastic.size());
  for (std::size_t a = 0; a < elastic.size(); ++a)
    for (std::size_t b = 0; b < elastic.size(); ++b) K_ee(a, b) = m.stiffness()(elastic[a], elastic[b]);
  const Eigen::PartialPivLU<Eigen::MatrixXd> elastic_solver(K_ee);

  SteadyState result;
  for (int outer = 1; outer <= o.max_outer_iterations; ++outer) {
    Eigen::VectorXd r = problem.residual(u);
    for (int it = 0; it < o.max_newton_iterations && r.cwiseAbs().maxCoeff() > o.force_tolerance_N; ++it) {
      ++result.newton_iterations;
      const Eigen::VectorXd h = problem.steps();
      Eigen::MatrixXd J(r.size(), r.size());
      for (int k = 0; k < r.size(); ++k) {
        Eigen::VectorXd up = u;
        up(k) += h(k);
        J.col(k) = (problem.residual(up) - r) / h(k);
      }
      Eigen::VectorXd du = J.colPivHouseholderQr().solve(-r);
      // A step moves the wheelset by at most 1 mm (or the equivalent rate) and the rail forces
      // by at most 20 kN: the contact is strongly nonlinear (flange contact, loss of contact).
      const double limit = problem.step_limit(du);
      if (limit < 1.0) du *= limit;
      double lambda = 1.0;
      Eigen::VectorXd trial;
      for (;; lambda *= 0.5) {
        if (lambda < 1e-6) break;
        try {
          trial = problem.residual(u + lambda * du);
        } catch (const std::runtime_error&) {
          continue;  // the trial left the contact table: a shorter step
        }
        if (trial.norm() <= (1.0 - 1e-4 * lambda) * r.norm()) break;
      }
      if (lambda < 1e-6) {
        // No descent along Newton's direction: the residual sits at the noise floor of the
        // finite-difference Jacobian on the piecewise-linear contact table. Accept it if it is
        // within 100 x the tolerance; otherwise there is no steady state near here.
        if (r.cwiseAbs().maxCoeff() <= 100.0 * o.force_tolerance_N) break;
        throw SteadyStateError("no steady state: Newton's line search stalled at residual " +
                               std::to_string(r.cwiseAbs().maxCoeff()) + " N; " + m.boundary().summary());
      }
      u += lambda * du;
      r = trial;
    }
    // Elastic modes: the exact solve of their linear part at these contact forces.
    const Evaluation& e = problem.evaluation();
    Eigen::VectorXd qdd_e(elastic.size());
    for (std::size_t a = 0; a < elastic.size(); ++a) qdd_e(a) = e.qdd(elastic[a]);
    const double rigid_residual = r.cwiseAbs().maxCoeff();
    const double elastic_residual = elastic.empty() ? 0.0 : scale * qdd_e.cwiseAbs().maxCoeff();
    result.outer_iterations = outer;
    result.residual_N = std::max(rigid_residual, elastic_residual);
    // The rail forces were applied where the contacts were; where they have moved (a new lateral
    // position, a flange contact), apply them there and go on.
    const std::array<double, 2> eta = primary_contacts(e);
    if (std::max(std::abs(eta[0] - problem.contacts()[0]), std::abs(eta[1] - problem.contacts()[1])) > 1e-5) {
      problem.set_contacts(eta);
      continue;
    }
    if (problem.correct_loads(u, o.force_tolerance_N)) continue;
    if (rigid_residual <= 100.0 * o.force_tolerance_N && elastic_residual <= o.force_tolerance_N) {
      result.state = problem.base();
      result.evaluation = e;
      result.spin_rate_rad_s = result.state.qd(spin);
      return result;
    }
    const Eigen::VectorXd dq = elastic_solver.solve(qdd_e);
    for (std::size_t a = 0; a < elastic.size(); ++a) problem.base().q(elastic[a]) += dq(a);
  }
  std::ostringstream s;
  s << "no steady state: the residual is still " << result.residual_N << " N after " << result.outer_iterations
    << " outer iterations (" << result.newton_iterations << " Newton iterations). The boundary forces may have no "
    << "equilibrium on these profiles (the wheelset lifts off or climbs the flange); " << m.boundary().summary();
  throw SteadyStateError(s.str());
}

}  // namespace railvv::simulation
