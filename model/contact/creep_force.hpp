// Tangential (creep) forces of one elliptic contact from its creepages: Kalker's linear theory,
// saturated by Shen-Hedrick-Elkins (spin included), or Kalker's FASTSIM as a second law.
//
// Contact frame: x along the rolling direction (X_T), y lateral in the contact plane, z the contact
// normal pointing into the wheel; (x, y, z) right-handed. Creepages are those of the wheel
// relative to the rail: xi_x = (v_wheel - v_rail) . x / V, xi_y likewise, spin
// phi = (omega_wheel - omega_rail) . z / V (1/m). Forces are those the rail exerts on the wheel.
//
//   EllipticContact c{a, b, N, kalker.at(a / b, nu)};
//   CreepForce f = shen_hedrick_elkins(c, {xi_x, xi_y, phi}, G, mu);
//   CreepForce df = ShenHedrickElkinsTangent(c, xi, G, mu).along(dc, dxi);
//   Fastsim fastsim(30, 30);                       // cells along x and strips along y
//   CreepForce g = fastsim.solve(c, creep, G, mu);
#pragma once

#include "model/contact/kalker.hpp"
#include "model/parsing/name_table.hpp"

namespace railvv::contact {

enum class CreepLaw { shen_hedrick_elkins, fastsim };
inline constexpr parsing::NameTable<CreepLaw, 2> kCreepLawNames{
    {{CreepLaw::shen_hedrick_elkins, "shen-hedrick-elkins"}, {CreepLaw::fastsim, "fastsim"}}};

struct Creepage {
  double longitudinal = 0.0;  // xi_x
  double lateral = 0.0;       // xi_y
  double spin_per_m = 0.0;    // phi, 1/m
};

struct EllipticContact {
  double a_m = 0.0;       // semi-axis along x
  double b_m = 0.0;       // semi-axis along y
  double normal_N = 0.0;  // N > 0
  KalkerCoefficients kalker;
};

struct CreepForce {
  double longitudinal_N = 0.0;  // along x, on the wheel
  double lateral_N = 0.0;       // along y, on the wheel
};

// Unsaturated linear theory: Fx = -G a b C11 xi_x, Fy = -G a b C22 xi_y - G (ab)^1.5 C23 phi.
CreepForce kalker_linear(const EllipticContact& c, const Creepage& xi, double shear_modulus_Pa);

// Linear forces scaled so that their resultant F_R becomes mu N (beta - beta^2/3 + beta^3/27),
// beta = F_R / (mu N), for beta <= 3, and mu N beyond (Shen, Hedrick, Elkins 1983).
CreepForce shen_hedrick_elkins(const EllipticContact& c, const Creepage& xi,
                               double shear_modulus_Pa, double friction);

// The derivative of shen_hedrick_elkins at one state along changes of its inputs: of the ellipse
// and the load (dc: da, db, dN; its Kalker coefficients held) and of the creepages (dxi). In closed
// form, by the chain rule through the linear forces, their resultant and the saturation's
// polynomial; zero where the force is (no load). What every direction shares (the linear forces,
// their resultant, the saturation's slope) is computed once, at construction. The implicit contact
// step linearises the creep force with it.
//
//   const ShenHedrickElkinsTangent tangent(c, xi, G, mu);
//   CreepForce dF = tangent.along(dc, dxi);
class ShenHedrickElkinsTangent {
 public:
  ShenHedrickElkinsTangent(const EllipticContact& c, const Creepage& xi, double shear_modulus_Pa, double friction);
  CreepForce along(const EllipticContact& dc, const Creepage& dxi) const;

 private:
  EllipticContact c_;
  Creepage xi_;
  double G_, mu_, limit_, ab_, sab_;
  CreepForce f_;                  // the linear forces
  double fr_ = 0.0, beta_ = 0.0;  // their resultant, over mu N
  double g_ = 1.0, dg_ = 0.0;     // the saturation's factor F / f and its slope in beta
};

// Kalker's simplified theory with the three flexibilities L1 = 8a/(3 G C11), L2 = 8a/(3 G C22),
// L3 = pi a sqrt(a/b) / (4 G C23) (so that it reproduces the linear theory at small creepage),
// the parabolic pressure 2N/(pi a b) (1 - x^2/a^2 - y^2/b^2) and Coulomb's bound mu p.
class Fastsim {
 public:
  Fastsim(int cells_along_x, int strips_along_y);
  CreepForce solve(const EllipticContact& c, const Creepage& xi, double shear_modulus_Pa,
                   double friction) const;

 private:
  int nx_, ny_;
};

}  // namespace railvv::contact
