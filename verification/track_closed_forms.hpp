// Closed forms the track cases compare the model with, written independently of model/track/
// (they share only the input numbers): Timoshenko dispersion, the simply supported Timoshenko span,
// the infinite Timoshenko beam on a continuous pad-sleeper-ballast foundation (dynamic and static),
// Euler-Bernoulli BOEF, the P2 resonance of a mass on a track receptance, and the infinite Timoshenko
// beam on periodic discrete supports (the independent reference of the pinned-pinned case).
#pragma once

#include "model/track/rail_section.hpp"
#include "model/track/track_options.hpp"

#include <complex>
#include <functional>

namespace railvv::verification::track_cf {

struct Beam {
  double EI = 0.0;     // bending stiffness
  double kGA = 0.0;    // shear stiffness kappa G A
  double rhoA = 0.0;   // mass per metre
  double rhoI = 0.0;   // rotary inertia per metre
};

// The two omega of the Timoshenko dispersion relation at wavenumber k (Timoshenko 1921):
// rhoA rhoI w^4 - (rhoA (EI k^2 + kGA) + rhoI kGA k^2) w^2 + EI kGA k^4 = 0, lower then upper.
std::pair<double, double> timoshenko_omegas(const Beam& b, double k);

// First natural frequency (Hz) of a simply supported Timoshenko span of length d: k = pi/d,
// lower branch (the sin(pi x/d) form satisfies w = M = 0 at both ends exactly).
double simply_supported_first_Hz(const Beam& b, double d);

// Pad (k_p, c_p) on sleeper mass m_s on ballast (k_b, c_b): per metre of rail for a continuous
// foundation, or per support for a discrete one.
struct Foundation {
  double pad_stiffness = 0.0, pad_damping = 0.0;
  double sleeper_mass = 0.0;
  double ballast_stiffness = 0.0, ballast_damping = 0.0;
  // Dynamic stiffness seen by the rail: k_p~ (k_b~ - w^2 m_s) / (k_p~ + k_b~ - w^2 m_s).
  std::complex<double> stiffness(double omega) const;
};

// The rail section's vertical bending as a Timoshenko beam (E I_y, kappa G A, rho A, rho I_y).
Beam vertical_beam(const track::RailSection& s);
// One rail seat's vertical support with both rails loaded in phase: the pad on half a sleeper on
// the rail seat's track bed (Table 1's values read as the track's table1_values says).
Foundation support_per_rail(const track::TrackOptions& o);

// The Green's function w(x)/F of an infinite Timoshenko beam on a foundation of dynamic stiffness s
// per metre (acting on w), point force at 0, as its two waves: G(x) = sum_j a_j e^{i k_j |x|}, from
// the wavenumber integral (1/2pi) int Q(k)/P(k) e^{ikx} dk closed by residues at the two roots
// k^2 = lambda_1,2 of P (Im k > 0). `loss_factor` eta makes EI and kappa G A complex, (1 + i eta)
// (time factor e^{i omega t}, as the foundation's k + i omega c).
struct BeamWaves {
  std::complex<double> amplitude[2], wavenumber[2];
  std::complex<double> operator()(double x) const;
};
BeamWaves timoshenko_waves(const Beam& b, std::complex<double> s, double omega, double loss_factor = 0.0);

// Receptance w(x)/F of that beam, point force at 0. Valid for omega = 0 (static).
std::complex<double> timoshenko_foundation_receptance(const Beam& b, std::complex<double> s,
                                                      double omega, double x);

// Receptance w(x_probe)/F of an INFINITE Timoshenko beam (loss factor eta > 0) on identical point
// supports of dynamic stiffness k_s at x = n d, n in Z, acting on w only (no rotational restraint,
// as a pad at the rail foot for vertical motion), for a point force at x_load.
//
// Method (receptance superposition with a Floquet transform over the support index, after Mead
// (1970) and Sheng, Jones & Thompson (2005)): the support displacements u_n obey
//     u_m = G(m d - x_load) - k_s sum_n G((m - n) d) u_n,
// a discrete convolution that the transform u^(mu) = sum_m u_m e^{-i mu m d} diagonalises with the
// lattice sums S(mu, x0) = sum_m G(m d - x0) e^{-i mu m d}, geometric series of the two waves in closed
// form. Then
//     w(x_p) = G(x_p - x_load) - k_s (d / 2 pi) int_{-pi/d}^{pi/d} S(mu, x_load) S(-mu, x_p) / (1 + k_s S(mu, 0)) dmu.
// The integrand is smooth and periodic (eta > 0), so the trapezoidal rule converges exponentially;
// the rule with M points adds the images of the reactions at multiples of M d (a ring of M bays), so
// M is doubled from 64 until the result changes by less than `rel_tol` (at most 2^22 points).
// Throws std::invalid_argument for eta <= 0 (the free waves would not decay and S diverges).
std::complex<double> periodic_support_receptance(const Beam& b, double loss_factor, double d,
                                                 std::complex<double> k_s, double omega,
                                                 double x_load, double x_probe, double rel_tol = 1e-10);
// The same sum with a fixed number of points M: the ring of M supports (length M d) built from the
// infinite beam's waves. Used to show what the ring length alone changes.
std::complex<double> periodic_support_receptance_ring(const Beam& b, double loss_factor, double d,
                                                      std::complex<double> k_s, double omega,
                                                      double x_load, double x_probe, int supports);

// Euler-Bernoulli beam on Winkler foundation s (static): w(0)/F = beta / (2 s), beta = (s/4EI)^(1/4).
double euler_bernoulli_static_receptance(double EI, double s);

// P2: frequency (Hz) in [f_lo, f_hi] where |alpha_track(f) - 1/(m w^2)| is smallest, i.e. the peak
// of the wheel-on-track force response (rigid contact). Grid search then golden section.
double p2_resonance_Hz(const std::function<std::complex<double>(double)>& alpha_track, double mass,
                       double f_lo, double f_hi);

// Extremum of g(f) on [f_lo, f_hi]: grid of `points` then golden-section refinement.
double argmax(const std::function<double(double)>& g, double f_lo, double f_hi, int points = 400);

// A track (default Table 1) with the supports smeared: `factor` times as many sleepers, each
// carrying 1/factor of its stiffness, damping and mass (same values per metre, same ring length),
// vertical and lateral: the discrete model's route to the continuous-foundation closed forms.
track::TrackOptions smeared_supports(int factor, track::TrackOptions base = {});

}  // namespace railvv::verification::track_cf
