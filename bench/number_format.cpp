#include "bench/number_format.hpp"

#include <iomanip>
#include <ios>
#include <sstream>

namespace railvv::harness {

namespace {

std::string formatted(double value, std::ios_base::fmtflags floatfield, int precision) {
  std::ostringstream s;
  s.setf(floatfield, std::ios_base::floatfield);
  s << std::setprecision(precision) << value;
  return s.str();
}

}  // namespace

std::string format_number(double value, int significant_digits) {
  return formatted(value, std::ios_base::fmtflags{}, significant_digits);
}

std::string format_fixed(double value, int decimals) { return formatted(value, std::ios_base::fixed, decimals); }

std::string format_scientific(double value, int decimals) {
  return formatted(value, std::ios_base::scientific, decimals);
}

int precision_to_tell(double a, double b) {
  int p = 6;
  while (p < 17 && format_number(a, p) == format_number(b, p)) ++p;
  return p;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') {
      out += "\"\"";
    } else {
      out += (c == '\n' || c == '\r') ? ' ' : c;
    }
  }
  return out + "\"";
}

}  // namespace railvv::harness
