// The independent code's track: one Euler-Bernoulli rail closed into a ring of N equal bays on N
// identical two-layer supports (rail pad, half a sleeper, ballast under the rail seat), vertical
// only, for both rails loaded in phase (so the sleeper heaves and does not roll, and each rail
// carries half of it). Point receptances at a distance x from a support, dynamic and static.
//
// Method (not railvv's modal one): superposition of the free ring's closed-form Green's function.
// The unknowns are the N support displacements; each support pushes back on the rail with its
// dynamic stiffness, and the rail's response to the load and to the N support forces is the ring
// Green's function at their distances, so one dense solve gives the receptance; the response is
// symmetric about the load, so a support and its mirror image share an unknown (N/2 of them).
// Statically the free ring cannot carry a net load: its rigid translation is one more unknown,
// balanced by the equilibrium of the support forces with the load.
//
//   const EulerRingTrack t = read_track_scenario("track.toml");              // track_scenario.hpp
//   std::complex<double> a = receptance_m_per_N(t, LoadPoint::mid_span, 200.0);  // 200 Hz
//   double a0 = static_receptance_m_per_N(t, LoadPoint::over_support);       // 0 Hz
#pragma once

#include <complex>

namespace railvv_independent {

struct EulerRingTrack {
  double bending_stiffness_N_m2 = 0.0;  // E I of the vertical bending
  double mass_per_length_kg_per_m = 0.0;
  // Every flexural mode of the free ring gets this damping ratio: the damping term
  // -2 zeta sqrt(EI m) d^3w/dx^2dt does that exactly for a Euler beam.
  double modal_damping_ratio = 0.0;
  double bay_m = 0.0;
  int supports = 0;
  // One rail seat's support: pad, then the mass that rail carries, then the bed under it.
  double pad_N_per_m = 0.0, pad_Ns_per_m = 0.0;
  double sleeper_mass_per_rail_kg = 0.0;
  double ballast_N_per_m = 0.0, ballast_Ns_per_m = 0.0;
};

// Where the load acts: over a support (x = 0) or half a bay from it (x = d/2).
enum class LoadPoint { over_support, mid_span };

// Displacement per unit force at the load point, time factor e^{i omega t}, f_Hz > 0.
std::complex<double> receptance_m_per_N(const EulerRingTrack& t, LoadPoint at, double f_Hz);

// The same at 0 Hz (the limit f -> 0 of receptance_m_per_N).
double static_receptance_m_per_N(const EulerRingTrack& t, LoadPoint at);

// First frequency of one bay as a simply supported Euler-Bernoulli span: (pi/d)^2 sqrt(EI/m) / 2pi.
double simply_supported_span_Hz(const EulerRingTrack& t);

}  // namespace railvv_independent
