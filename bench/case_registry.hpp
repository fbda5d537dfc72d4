// The registry of every case the bench knows, in registration order, with selection by glob.
//
//   CaseRegistry registry;
//   registry.add_table("verification/track_cases.cpp", verification::track_cases());
//   for (const Case* c : registry.select("verification/track/*", /*quick_only=*/true)) ...
//
// Ids are validated when added (kind prefix, lower case, unique, and for a table the topic its
// file names), so a typo fails at start-up. The command layer's registry holds every topic file's
// table, collected by the build.
#pragma once

#include <string>
#include <vector>

#include "bench/case.hpp"

namespace railvv::harness {

class CaseRegistry {
 public:
  void add(Case c);
  // The table of the topic file `file` ("verification/wheelset_cutoff_cases.cpp", relative to the
  // repository root), whose ids must all start with its folder and the first word of its name
  // ("verification/wheelset/"): an id then says which file holds it.
  void add_table(const std::string& file, CaseTable table);
  const std::vector<Case>& cases() const { return cases_; }
  // Cases whose id matches `glob` (shell-style: *, ?, [...]; empty matches all).
  std::vector<const Case*> select(const std::string& glob, bool quick_only) const;

 private:
  std::vector<Case> cases_;
};

// Shell-style match of a whole id; '*' also crosses '/'.
bool glob_match(const std::string& pattern, const std::string& text);

}  // namespace railvv::harness
