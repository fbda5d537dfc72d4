#include "reports/number_format.hpp"

#include <iomanip>
#include <sstream>

namespace railvv::reports {

std::string format_number(double value, int significant_digits) {
  std::ostringstream s;
  s << std::setprecision(significant_digits) << value;
  return s.str();
}

int precision_to_tell(double a, double b) {
  int p = 6;
  while (p < 17 && format_number(a, p) == format_number(b, p)) ++p;
  return p;
}

}  // namespace railvv::reports
