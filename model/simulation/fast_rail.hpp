// One free rail of the fast integrator (FastIntegrator), laid out for its step: the rail's modes
// loaded and corrected for the last step, stepped exactly over the next (ExactOscillators'
// coefficients), sampled at the moving contact and folded onto the sleepers' station harmonics
// (track::BlochSupports), all in one pass over the modes per step.
//
// Why its own layout: a step's cost on the full track is the passes over the rails' modes (1660
// per rail, most of them torsion). The modes of one wavenumber come in cos / sin pairs of one
// frequency and one amplitude (CyclicRail's header), so a pair shares its step coefficients, its
// amplitudes and its e^{i n theta}; ordered by family branch and n, a pair's e^{i n theta} and its
// Bloch index p = n mod N run contiguously with it, so the pass is a plain vector loop (no
// gather), compiled for the machine's widest vectors (target clones: AVX-512, AVX2, baseline).
// The step's seven sweeps of the per-mode parts (predict, trig lookup, modal sums, fold; load,
// distribute, correct) become one. The arithmetic is that of ExactOscillators, RailPointSampler
// and BlochSupports mode by mode (tests/test_fast_path.cpp checks it against them).
//
// The pass is in single precision (Real): it is the largest part of a fast step (`railvv perf
// --only 'fast-path/*'`, "the rails' passes"; figures in docs/performance.md#the-fast-path) and
// bound by its arithmetic, so twice the lanes per vector make it about a third cheaper. Its
// round-off, ~1e-7 of each sum and of each step's correction, is four orders below what the fast
// step itself differs from the converged reference (1e-3 of the forces, the fast path's agreement
// target, docs/modelling.md#fast-path; no agreement figure of the perf moves by more than 1e-4 %).
// The coefficients are computed in double and rounded once; the interface (states, motions,
// station harmonics, loads) stays double. A mode's rounded step decays within 1e-7 of its exact
// e^{-zeta omega h}: the slowest free-rail modes (0.5 Hz, 4e-7 per 13.9 us step) keep little of
// their own damping, but what holds and damps them is the supports, which stay in double.
//
//   FastRail rail(track.rail(side), side, supports, h);
//   rail.set_state(q, qdot);                                  // CyclicRail's mode order
//   RailMotion m = rail.sample(x, /*advance=*/true, U, V);      // the last load's correction, then
//                                                             // predict with f_n held; motion at x,
//                                                             // this rail's rows of U, V folded
//   rail.support_forces(F);                                   // the supports solved at the step's end
//   rail.support_response(du, dv);                            // what their change moves at x
//   ...contact solved...
//   rail.load(rail_load, /*correct=*/true);                   // f_{n+1}: applied by the next pass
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
  using Real = float;  // the pass's arithmetic and per-mode storage (the header says why)
  static constexpr int kPacket = 8;  // the pass's packets of pairs: its kernels' lanes and partial sums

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

  // Discards a pending load (load()): a (re)start from the state.
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);
  // The coordinates and rates after the last load() (its correction applied first).
  void state(Eigen::VectorXd& q, Eigen::VectorXd& qdot);

  // With `advance`: the last load()'s f_{n+1} and correction, then the step over h with f_n held
  // (ExactOscillators::correct, ::predict). Then the axis's motion at x, and this rail's three
  // rows of the station harmonics' motion U, V (9 x N, BlochSupports' rows; overwritten).
  track::RailMotion sample(double x_m, bool advance, Eigen::MatrixXd& U, Eigen::MatrixXd& V);
  // The harmonic support forces F (9 x N) of the next load(), unfolded onto this rail's Bloch
  // indices once for both support_response() and that load().
  void support_forces(const Eigen::MatrixXd& F);
  // The axis's displacement and rate at the last sample's x that the support forces' change from
  // the last load()'s to support_forces()', ramped in over the step, adds (the ramp's correction
  // through the modes): what the contact's implicit step must see of the supports' step
  // (FastIntegrator). From sums the sample's pass keeps per Bloch index, so no pass over the
  // modes; the change unfolded as the difference of the two forces' unfolded factors (unfolding
  // is linear), so that each step unfolds the support forces once.
  void support_response(track::AxisVector& displacement, track::AxisVector& rate);
  // At the x of the last sample(): f_{n+1} = shapes(x)^T rail_load + the generalised forces of
  // the support forces given to support_forces(); with `correct`, the ramp's correction
  // (ExactOscillators::correct). Kept until the next pass over the modes applies it; f_{n+1}
  // becomes the next step's f_n. Throws std::logic_error when no support_forces() came since
  // the last load.
  void load(const track::AxisVector& rail_load, bool correct);
  // The modes' bare exact step over h with their f_n held: no load applied, nothing sampled or
  // folded. It advances the state (a pending load() is applied first, as by any pass), so it is
  // no step of a run: it is the floor a step over the rails' modes cannot beat, which `railvv perf
  // --only 'fast-path/*'` times against the whole fast step.
  void free_step();

 private:
  // A family branch's pairs of one span of Bloch indices: n = n0, n0 + 1, ... and p = p0, p0 + 1,
  // ... < N contiguous with the pairs (no gather). Padded to whole packets (count, a multiple of
  // kPacket; real, the pairs that are modes) with pairs of zero coefficients and amplitudes, which
  // move, load and sum nothing, so that the kernels run no scalar tail (a segment of N = 70 pairs
  // in packets of 8 left 6 to one).
  struct Segment {
    int first = 0, count = 0, real = 0, n0 = 0, p0 = 0;
  };
  struct Block {  // one family's rows
    int displacement_row = 0, rotation_row = -1;  // RailAxis rows; -1: none (torsion)
    int fold_row = 0;                             // row of U, V, F
  };
  struct Members {  // a pair's modes in CyclicRail's order; -1: absent (n = 0 has one)
    int cosine = -1, sine = -1;
  };

  int modes_;
  double k1_;  // k of n = 1: k_n = n k1
  int sleepers_;
  int stride_;  // rows of the arrays by Bloch index: sleepers_ + kPacket - 1
  const track::BlochSupports* supports_;
  ExactOscillators oscillators_;
  track::RailPointSampler sampler_;
  // e^{i n theta} at the last sample's x (cos_n_, sin_n_[sampled_]) and at the pending load's
  // ([loaded_]); -1: none yet; kPacket - 1 zeros past the largest n for the last segments'
  // padding. trig_ is the sampler's scratch (its tabulated factors).
  track::RailPointSampler::Trig trig_;
  std::array<Eigen::ArrayX<Real>, 2> cos_n_, sin_n_;
  int sampled_ = -1, loaded_ = -1;
  std::array<Eigen::Matrix<double, 5, 5>, 2> compliance_;
  std::array<Block, 3> blocks_;
  std::array<std::vector<Segment>, 3> segments_;  // by family
  std::vector<Members> members_;                   // -1, -1: a segment's padding
  // Per pair, structure of arrays in segment order: the step (ExactOscillators' coefficients), the
  // members' amplitude A (displacement, also the fold's weight) and signed B (rotation).
  Eigen::ArrayX<Real> qq_, qv_, vq_, vv_, fq_, fv_, rq_, rv_, a_, b_;
  // Per pair: coordinates, rates and generalised forces f_n of the cos and the sin member.
  Eigen::ArrayX<Real> qc_, qs_, vc_, vs_, fc_, fs_;
  // By Bloch index (N rows, then the padded segments' kPacket - 1 rows that only they touch:
  // stride_ rows in all): the fold's sums (A q_c, A q_s, A v_c, A v_s) of the pass (and in
  // double for BlochSupports::fold_row), and per family the last load's unfolded support force
  // factors (cos, sin).
  Eigen::ArrayXX<Real> fold_;
  Eigen::ArrayXXd fold_out_;
  std::array<Eigen::ArrayXX<Real>, 3> unfold_;
  // Per family, by Bloch index (stride_ x 8): the sample's transfer sums, sum over the p's pairs of
  // r A^2 (cos, sin) for r = rq, rv (displacement row), r A B (sin, -cos) (rotation row).
  std::array<Eigen::ArrayXX<Real>, 3> transfer_;
  // Per family, by Bloch index (stride_ x 2: cos, sin; zero past N): BlochSupports::unfold_row's
  // factors of the forces given to support_forces() and of the last load's, in double. support_given_:
  // support_forces() came since the last load.
  std::array<Eigen::ArrayXXd, 3> support_factors_, loaded_factors_;
  bool support_given_ = false;
  // The last load, until a pass applies it: its axis load, whether it corrects.
  enum class Pending { none, load, load_and_correct };
  Pending pending_ = Pending::none;
  track::AxisVector load_ = track::AxisVector::Zero();
  // One pass over every family; returns the motion at the sampled x when sampling.
  track::RailMotion pass(bool advance, bool sample, Eigen::MatrixXd* U, Eigen::MatrixXd* V);
};

}  // namespace railvv::simulation
