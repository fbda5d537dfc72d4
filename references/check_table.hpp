// The reader for check tables: `references/<case id>.csv`, one row per checked quantity.
//
// Format (fast-cpp-csv-parser; lines starting with '#' are comments and carry the file's
// provenance; fields with commas are double-quoted):
//
//   # references: analytic
//   # Pinned-pinned frequency of UIC60 on 0.6 m bays. Sources: ...
//   quantity,unit,reference,abs_tol,rel_tol,rationale,provenance
//   pinned_pinned_Hz,Hz,closed-form,,0.005,"FE of 0.6 m span converges to ...","Timoshenko simply supported span, eq. ..."
//   outer_vertical_N,N,69570,50,,"calibration target ...","Table 2, rigid multi-body column, p. 10"
//
// `reference` is a number, or `closed-form` when the case computes it by an independent formula
// named in `provenance`. At least one of abs_tol / rel_tol is given; a check passes when
// |measured - reference| <= max(abs_tol, rel_tol * |reference|). `rationale` argues the tolerance.
//
// The first line says what kind of references the whole table holds, because that decides on
// which configuration the case can be judged (`railvv bench --deck USER.toml`,
// docs/cases.md#accepting-your-own-configuration); a table without it is a ReferenceError:
//   analytic  closed forms or exact properties computed from the configuration the case runs
//             (a dispersion relation, a rigid body's mass, zero drift, agreement of two paths):
//             they hold on any configuration, so the case runs on the user's;
//   paper     numbers published by Martinez-Casas et al. (2014), its Table 1 included: they hold
//             for the paper's configuration only;
//   measured  parameters or data measured (or synthesised) on one given configuration, which a
//             calibration must recover: they too hold for that configuration only.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/io/input_error.hpp"

namespace railvv::references {

// A missing file, column or row, or a malformed value: the message names file and line.
class ReferenceError : public InputError {
 public:
  using InputError::InputError;
};

enum class ReferenceKind { analytic, paper, measured };
const char* to_string(ReferenceKind kind);  // "analytic", "paper", "measured"

struct CheckRow {
  std::string quantity;
  std::string unit;
  std::optional<double> reference;  // empty: closed-form, computed by the case
  double abs_tol = 0.0;
  double rel_tol = 0.0;
  std::string rationale;
  std::string provenance;
  int line = 0;

  bool closed_form() const { return !reference.has_value(); }
  double allowed_deviation(double reference_value) const;
};

struct CheckTable {
  std::filesystem::path file;
  ReferenceKind kind = ReferenceKind::analytic;  // from the first line
  std::vector<std::string> header_comments;      // the provenance block (after the kind line)
  std::vector<CheckRow> rows;

  const CheckRow* find(const std::string& quantity) const;
};

CheckTable read_check_table(const std::filesystem::path& file);

}  // namespace railvv::references
