// How the bench shows a number, everywhere it shows one: the bench table, the report, the
// regression list, the cases' tables and notes, the sweep's files. One place, so that the same
// value reads the same wherever it appears. And how a text cell goes into a CSV file (csv_field).
//
//   format_number(1067.3712)          // "1067.37": six significant digits, enough to read a check
//                                     // against its tolerance
//   format_number(v, 17)              // every digit a double holds: data read back (sweep, bands)
//   format_fixed(2.4217, 2)           // "2.42": a fixed number of decimals (a table column in dB)
//   format_scientific(3.2e-9, 4)      // "3.2000e-09"
//   format_number(a, precision_to_tell(a, b)), format_number(b, precision_to_tell(a, b))
//                                     // two values that must be told apart (a baseline and a
//                                     // current value that moved by 1e-7): the fewest digits
//                                     // that show the difference
#pragma once

#include <string>

namespace railvv::harness {

// Significant digits, as a stream prints them by default (std::defaultfloat): "1067.37", "1e-07".
std::string format_number(double value, int significant_digits = 6);

// `decimals` digits after the point (std::fixed): "2.42", "100".
std::string format_fixed(double value, int decimals);

// One digit before the point and `decimals` after it, with an exponent (std::scientific).
std::string format_scientific(double value, int decimals);

// A text as one CSV field: as it is, or quoted where it holds a comma, a quote or a line break
// (quotes doubled, line breaks made spaces, so that every row stays one line).
std::string csv_field(const std::string& text);

// The smallest precision from 6 to 17 significant digits at which a and b format differently
// (17 when they never do: equal values, or NaNs).
int precision_to_tell(double a, double b);

}  // namespace railvv::harness
