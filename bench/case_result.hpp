// The record of one case's run: every check with its verdict, what was reported, the figures
// drawn, and the error if the case threw. The report layer (reports/) writes these as JSON,
// JUnit XML, Markdown and HTML; the bench table prints them.
#pragma once

#include <string>
#include <vector>

#include "bench/case.hpp"

namespace railvv::harness {

enum class Status { pass, fail, error };
const char* to_string(Status status);  // "PASS", "FAIL", "ERROR"

struct CheckResult {
  std::string quantity;
  std::string unit;
  double measured = 0.0;
  bool has_measurement = false;  // the case measured it (once); false: `measured` means nothing
  double reference = 0.0;
  bool closed_form = false;
  double abs_tol = 0.0;
  double rel_tol = 0.0;
  double allowed = 0.0;    // max(abs_tol, rel_tol * |reference|)
  double deviation = 0.0;  // measured - reference
  // Fraction of the tolerance left: 1 - |deviation| / allowed (negative when it fails).
  double margin = 0.0;
  std::string rationale;
  std::string provenance;
  Status status = Status::error;
  std::string message;  // why it is an ERROR (e.g. not measured), empty otherwise

  std::string tolerance_text() const;  // "±0.5 %", "±50 N", "±max(50 N, 1 %)"
};

// On which configuration a case ran. Without `bench --deck` every case runs on its own decks (the
// paper's configuration); with it (docs/cases.md#accepting-your-own-configuration) a case whose
// references are analytic runs on the user's configuration, one whose references are the paper's
// (or measured on the paper's configuration) on the paper's decks, and an analytic case that reads
// no deck, its configuration being part of what it checks (a steel cylinder), on its own.
enum class Configuration { paper, user, paper_only, own };
// "paper", "user", "paper configuration only", "own (reads no deck)".
const char* to_string(Configuration configuration);

struct CaseResult {
  std::string id;
  std::string title;
  CaseKind kind = CaseKind::verification;
  Status status = Status::error;
  double duration_s = 0.0;
  std::string error;  // the message of a case that threw, or of a malformed check table
  std::vector<CheckResult> checks;
  // bench --results: the external results against railvv's own on the same scenario
  // (bench/code_to_code.hpp); shown beside the checks, never part of `status`. Empty otherwise.
  std::vector<CheckResult> code_to_code;
  std::vector<Reported> reported;
  std::vector<Table> tables;
  std::vector<std::string> notes;
  std::vector<std::string> figure_files;  // relative to the report directory (PNG, SVG)
  int decks_read = 0;  // decks the run read through its context (0: its configuration is in code)
  std::string reference_kind;  // of its check table: "analytic", "paper" or "measured"
  Configuration configuration = Configuration::paper;
  std::vector<std::string> kept_keys;  // keys of the user's configuration its own decks set and kept
  std::vector<std::string> reference_header;  // provenance block of the check table
  std::string reference_file;                 // relative to the repository root
};

// A file- and URL-safe name for a case id: "verification/track/x" -> "verification.track.x".
std::string slug(const std::string& id);

}  // namespace railvv::harness
