// One free rail of the fast integrator (FastIntegrator), laid out for its step: the rail's modes
// stepped exactly (ExactOscillators' coefficients), sampled at the moving contact and folded onto
// the sleepers' station harmonics (track::BlochSupports) in one pass over the modes, and loaded
// by the contact and the supports and corrected in a second one.
//
// Why its own layout: a step's cost on the full track is the passes over the rails' modes (1660
// per rail, most of them torsion), and it is bound by memory, not arithmetic. The modes of one
// wavenumber come in cos / sin pairs of one frequency and one amplitude (CyclicRail's header),
// so a pair shares its step coefficients, its amplitudes and its e^{i n theta}; each pass reads
// a pair's coefficients as one record and its state as another, and the step's passes go from
// seven separate sweeps (predict, trig lookup, modal sums, fold; load, distribute, correct) to
// two, over about half the bytes. The arithmetic is that of ExactOscillators, RailPointSampler
// and BlochSupports, mode by mode (tests/test_fast_path.cpp checks it against them).
//
//   FastRail rail(track.rail(side), side, supports, h);
//   rail.set_state(q, qdot);                                  // CyclicRail's mode order
//   RailMotion m = rail.sample(x, /*advance=*/true, U, V);      // predict with f_n held; motion at x,
//                                                             // this rail's rows of U, V folded
//   ...contact and supports solved at the step's end...
//   rail.load(rail_load, F, /*correct=*/true);                // f_{n+1}; ramp (f_{n+1} - f_n) in
//   rail.state(q, qdot);                                      // back in CyclicRail's order
#pragma once

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "model/simulation/exact_oscillators.hpp"
#include "model/track/bloch_supports.hpp"
#include "model/track/rail_motion.hpp"
#include "model/track/rail_point_sampler.hpp"

namespace railvv::simulation {

class FastRail {
 public:
  // Throws std::logic_error when the rail's modes are not in CyclicRail's order (a wavenumber's
  // sine mode right after its cosine mode, every n from 0 up in each family branch). Keeps a
  // pointer to `supports`, which must outlive it.
  FastRail(const track::CyclicRail& rail, track::Side side, const track::BlochSupports& supports, double time_step_s);

  int mode_count() const { return modes_; }
  // The modes' exact step, in CyclicRail's order (its ramps are what an implicit force solves against).
  const ExactOscillators& oscillators() const { return oscillators_; }
  // The axis's compliance over the step to a load ramped in at the contact, through the position
  // and the velocity ramps: uniform along the rail (a pair's cos^2 + sin^2 = 1).
  const std::array<Eigen::Matrix<double, 5, 5>, 2>& point_compliance() const { return compliance_; }

  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);
  void state(Eigen::VectorXd& q, Eigen::VectorXd& qdot) const;

  // Pass 1. With `advance`, steps the modes over h with f_n held (ExactOscillators::predict);
  // then returns the axis's motion at x and writes this rail's three rows of the station
  // harmonics' motion U, V (9 x N, BlochSupports' rows; the rows are overwritten).
  track::RailMotion sample(double x_m, bool advance, Eigen::MatrixXd& U, Eigen::MatrixXd& V);
  // Pass 2, at the x of the last sample(): f_{n+1} = shapes(x)^T rail_load + the generalised
  // forces of the harmonic support forces F (9 x N); with `correct`, the ramp's correction
  // (ExactOscillators::correct); f_{n+1} becomes the next step's f_n.
  void load(const track::AxisVector& rail_load, const Eigen::MatrixXd& F, bool correct);

 private:
  // One family branch's pairs, n = n0, n0 + 1, ... contiguous, so that e^{i n theta} and the Bloch
  // index p = n mod N run contiguously with the pairs (no gather, packets of four).
  struct Run {
    int first = 0, count = 0, n0 = 0;
  };
  struct Block {  // one family's rows
    int displacement_row = 0, rotation_row = -1;  // RailAxis rows; -1: none (torsion)
    int fold_row = 0;                             // row of U, V, F
  };
  struct Members {  // a pair's modes in CyclicRail's order; -1: absent (n = 0 has one)
    int cosine = -1, sine = -1;
  };

  int modes_;
  int sleepers_;
  const track::BlochSupports* supports_;
  ExactOscillators oscillators_;
  track::RailPointSampler sampler_;
  track::RailPointSampler::Trig trig_;
  std::array<Eigen::Matrix<double, 5, 5>, 2> compliance_;
  std::array<Block, 3> blocks_;
  std::array<std::vector<Run>, 3> runs_;  // by family
  std::vector<Members> members_;
  // Per pair, structure of arrays in run order: the step (ExactOscillators' coefficients), both
  // members' amplitudes A (displacement, also the fold's weight) and signed B (rotation), k.
  Eigen::ArrayXd qq_, qv_, vq_, vv_, fq_, fv_, rq_, rv_, ac_, as_, bc_, bs_, k_;
  // Per pair: coordinates, rates and generalised forces f_n of the cos and the sin member.
  Eigen::ArrayXd qc_, qs_, vc_, vs_, fc_, fs_;
  // Scratch by Bloch index (N rows): the fold's sums (A q_c, A q_s, A v_c, A v_s) and the
  // unfolded support force factors (cos, sin).
  Eigen::ArrayXXd fold_, unfold_;
};

}  // namespace railvv::simulation
