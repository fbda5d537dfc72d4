#include "model/contact/kalker.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <libfccp/csv.h>

namespace railvv::contact {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

KalkerTable KalkerTable::load(const std::filesystem::path& csv) {
  KalkerTable t;
  std::array<std::array<bool, 10>, 2> seen{};
  try {
    io::CSVReader<11, io::trim_chars<' ', '\t'>, io::no_quote_escape<','>, io::throw_on_overflow,
                  io::single_and_empty_line_comment<'#'>>
        in(csv.string());
    in.read_header(io::ignore_extra_column, "ratio_type", "ratio", "C11_nu0", "C11_nu0.25",
                   "C11_nu0.5", "C22_nu0", "C22_nu0.25", "C22_nu0.5", "C23_nu0", "C23_nu0.25",
                   "C23_nu0.5");
    std::string type;
    double g;
    std::array<double, 9> v;
    while (in.read_row(type, g, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8])) {
      const int which = type == "a/b" ? 0 : type == "b/a" ? 1 : -1;
      const int row = static_cast<int>(std::lround(g * 10.0)) - 1;
      if (which < 0 || row < 0 || row > 9 || std::abs(g - 0.1 * (row + 1)) > 1e-9) {
        throw std::runtime_error(csv.string() + ":" + std::to_string(in.get_file_line()) +
                                 ": expected ratio_type a/b or b/a and ratio 0.1 .. 1.0");
      }
      for (int k = 0; k < 3; ++k) {
        for (int j = 0; j < 3; ++j) {
          if (!(v[3 * k + j] > 0.0)) {
            throw std::runtime_error(csv.string() + ":" + std::to_string(in.get_file_line()) +
                                     ": Kalker coefficients must be positive");
          }
          t.c_[which][row][k][j] = v[3 * k + j];
        }
      }
      seen[which][row] = true;
    }
  } catch (const io::error::base& e) {
    throw std::runtime_error(std::string("Kalker coefficient table: ") + e.what());
  }
  for (int w = 0; w < 2; ++w) {
    for (int r = 0; r < 10; ++r) {
      if (!seen[w][r]) {
        throw std::runtime_error(csv.string() + ": missing row " +
                                 std::string(w == 0 ? "a/b" : "b/a") + " = " +
                                 std::to_string(0.1 * (r + 1)));
      }
    }
  }
  return t;
}

KalkerCoefficients KalkerTable::at(double a_over_b, double nu) const {
  if (!(a_over_b > 0.0) || !std::isfinite(a_over_b)) {
    throw std::domain_error("Kalker: semi-axis ratio a/b must be positive, got " +
                            std::to_string(a_over_b));
  }
  if (!(nu >= 0.0 && nu <= 0.5)) {
    throw std::domain_error("Kalker: Poisson's ratio must be in [0, 0.5], got " + std::to_string(nu));
  }
  const int which = a_over_b <= 1.0 ? 0 : 1;
  const double g = which == 0 ? a_over_b : 1.0 / a_over_b;
  KalkerCoefficients out;
  if (g < 0.1) {
    if (which == 0) {
      out.c11 = kPi * kPi / (4.0 * (1.0 - nu));
      out.c22 = kPi * kPi / 4.0;
      out.c23 = kPi * std::sqrt(g) / (3.0 * (1.0 - nu)) * (1.0 + nu * (std::log(16.0 / g) - 5.0));
    } else {
      const double L = std::log(16.0 / (g * g));
      const double c = 3.0 - std::log(4.0);
      out.c11 = 2.0 * kPi / ((L - 2.0 * nu) * g) * (1.0 + c / (L - 2.0 * nu));
      const double d = (1.0 - nu) * L + 2.0 * nu;
      out.c22 = 2.0 * kPi / g * (1.0 + (1.0 - nu) * c / d) / d;
      out.c23 = 2.0 * kPi / (3.0 * std::pow(g, 1.5) * ((1.0 - nu) * L - 2.0 + 4.0 * nu));
    }
    return out;
  }
  const double u = g * 10.0 - 1.0;  // 0 .. 9
  int row = static_cast<int>(u);
  if (row > 8) row = 8;
  const double f = u - row;
  std::array<double, 3> res{};
  for (int k = 0; k < 3; ++k) {
    // Lagrange through nu = 0, 0.25, 0.5 on the compliance 1/C.
    const double l0 = (nu - 0.25) * (nu - 0.5) / ((0.0 - 0.25) * (0.0 - 0.5));
    const double l1 = (nu - 0.0) * (nu - 0.5) / ((0.25 - 0.0) * (0.25 - 0.5));
    const double l2 = (nu - 0.0) * (nu - 0.25) / ((0.5 - 0.0) * (0.5 - 0.25));
    double inv = 0.0;
    const double w[3] = {l0, l1, l2};
    for (int j = 0; j < 3; ++j) {
      const double c = (1.0 - f) * c_[which][row][k][j] + f * c_[which][row + 1][k][j];
      inv += w[j] / c;
    }
    res[k] = 1.0 / inv;
  }
  out.c11 = res[0];
  out.c22 = res[1];
  out.c23 = res[2];
  return out;
}

}  // namespace railvv::contact
