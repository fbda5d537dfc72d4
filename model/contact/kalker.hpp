// Kalker's coefficients C11, C22, C23 of the linear theory of rolling contact for an elliptic
// Hertz contact, interpolated in the semi-axis ratio and in Poisson's ratio from Kalker's table
// (references/contact/kalker_creep_coefficients.csv, Kalker 1990 Table E.3: nu = 0, 0.25, 0.5;
// g = a/b or b/a = 0.1 .. 1.0).
//
// Interpolation: linear in g between the table rows, then quadratic in nu through the three
// columns applied to 1/C (the compliance varies more evenly with nu than C does; the same scheme
// gives the file's *_nu0.30_q columns). Outside the table (g < 0.1) Kalker's asymptotic
// expressions for slender ellipses are used (a << b: C11 = pi^2/(4(1-nu)), C22 = pi^2/4,
// C23 = pi sqrt(g)/(3(1-nu)) (1 + nu (ln(16/g) - 5)); a >> b: the logarithmic forms with
// Lambda = ln(16/g^2), as quoted with the table's source).
//
// Linear forces on the wheel (a: semi-axis along rolling, b: lateral, G shear modulus):
//   Fx = -G a b C11 xi_x,   Fy = -G a b C22 xi_y - G (ab)^1.5 C23 phi
//
//   KalkerTable table = KalkerTable::load(path);
//   KalkerCoefficients c = table.at(a / b, 0.3);
#pragma once

#include <array>
#include <filesystem>

namespace railvv::contact {

struct KalkerCoefficients {
  double c11 = 0.0, c22 = 0.0, c23 = 0.0;
};

class KalkerTable {
 public:
  // The shipped table is references/contact/kalker_creep_coefficients.csv (deck::kalker_table_file).
  static KalkerTable load(const std::filesystem::path& csv);

  // a_over_b > 0; nu in [0, 0.5].
  KalkerCoefficients at(double a_over_b, double nu) const;

 private:
  // [case 0: a/b, case 1: b/a][row g = 0.1 .. 1.0][coefficient 0..2][nu column 0..2]
  std::array<std::array<std::array<std::array<double, 3>, 3>, 10>, 2> c_{};
};

}  // namespace railvv::contact
