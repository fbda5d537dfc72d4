// Numbers as the bench table, the report and the regression list show them: six significant
// digits, enough to read a check against its tolerance; and, for two values that must be told
// apart (a baseline and a current value that moved by 1e-7), the fewest digits that show the
// difference.
//
//   format_number(1067.3712)               // "1067.37"
//   format_number(a, precision_to_tell(a, b)), format_number(b, precision_to_tell(a, b))
#pragma once

#include <string>

namespace railvv::reports {

std::string format_number(double value, int significant_digits = 6);

// The smallest precision from 6 to 17 significant digits at which a and b format differently
// (17 when they never do: equal values, or NaNs).
int precision_to_tell(double a, double b);

}  // namespace railvv::reports
