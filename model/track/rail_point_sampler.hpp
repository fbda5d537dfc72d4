// The cyclic rail's mode shapes at one moving point, cheaply: what CyclicRail::shapes gives, in
// O(modes) work with no trigonometric call per mode.
//
// Every mode of the cyclic rail is cos or sin(k_n x) with k_n = 2 pi n / L, so all shapes at x
// follow from e^{i k_1 x} by angle addition: e^{i n theta} = e^{i kBlock a theta} e^{i b theta}
// with n = kBlock a + b, both factors tabulated per evaluation by angle addition (the coarse one
// re-anchored on exact cos/sin every kBlock entries, so the round-off stays ~1e-14), then one
// complex product per wavenumber n, independent of the others (wavenumber_trig(); FastRail sums
// its modes with these), and a lookup per mode (evaluate()). A mode's axis row and its rotation
// row are fixed by its family, so the shapes reduce to two numbers per mode, c_r (the
// displacement's trig factor) and s_r (the rotation's).
//
//   track::RailPointSampler sampler(track.rail(track::Side::outer));
//   track::RailPointSampler::Trig at;
//   sampler.wavenumber_trig(x, at);                            // cos, sin(k_n x) of every n
//   sampler.evaluate(x, at);                                   // and c_r, s_r of every mode at x
//   sampler.axis_compliance(at, g);                            // shapes(x).value diag(g) value^T
#pragma once

#include <Eigen/Dense>
#include <array>

#include "model/track/cyclic_rail.hpp"

namespace railvv::track {

class RailPointSampler {
 public:
  static constexpr int kBlock = 32;

  struct Trig {
    Eigen::ArrayXd c, s;  // per mode: displacement and rotation trig factors at x
    // Scratch: cos, sin(kBlock a k_1 x) (coarse), cos, sin(b k_1 x), b < kBlock (fine), and
    // their products cos, sin(n k_1 x) for n = 0..max n.
    Eigen::ArrayXd coarse_cos, coarse_sin, fine_cos, fine_sin, cos_n, sin_n;
  };

  explicit RailPointSampler(const CyclicRail& rail);

  int mode_count() const { return static_cast<int>(n_.size()); }
  int max_wavenumber() const { return max_n_; }  // the highest n of the rail's modes
  void evaluate(double x, Trig& out) const;
  // The part of evaluate() per wavenumber only: out.cos_n, out.sin_n = cos, sin(2 pi n x / L) for
  // n = 0 up to the rail's highest (for kernels that pair a wavenumber's cos and sin modes).
  void wavenumber_trig(double x, Trig& out) const;
  // The same cos, sin(2 pi n x / L), rounded to float, into cos_n[n], sin_n[n] for n = 0 up to
  // the rail's highest (that many plus one entries each), in place of out.cos_n, out.sin_n: for
  // FastRail's single-precision pass, which would otherwise round them in a second pass. `scratch`
  // holds the tabulated factors.
  void wavenumber_trig(double x, Trig& scratch, float* cos_n, float* sin_n) const;
  // The axis's response at x to a unit load on the axis at x when mode r responds by gain(r) per
  // unit generalised force (the exact step's ramp coefficients give the step's point compliance).
  Eigen::Matrix<double, 5, 5> axis_compliance(const Trig& at, const Eigen::ArrayXd& gain) const;

 private:
  struct Block {  // one family's contiguous modes
    int first = 0, count = 0;
    int displacement_row = 0, rotation_row = -1;  // RailAxis rows; -1: none (torsion)
  };
  // Trig's coarse and fine factors at x, and their products into cos_n, sin_n (max_n_ + 1 each).
  void factors(double x, Trig& out) const;
  template <class Real>
  void products(const Trig& factors, Real* cos_n, Real* sin_n) const;
  double two_pi_over_L_;
  int max_n_ = 0;
  Eigen::ArrayXi n_;
  Eigen::Array<bool, Eigen::Dynamic, 1> cosine_;
  // Per mode: displacement amplitude A, signed rotation amplitude (psi_y = -B s, psi_z = +B s).
  Eigen::ArrayXd a_, b_;
  std::array<Block, 3> blocks_;
};

}  // namespace railvv::track
