#include "bench/case_registry.hpp"

#include <fnmatch.h>

#include <cctype>

#include <stdexcept>
#include <utility>

namespace railvv::harness {

bool glob_match(const std::string& pattern, const std::string& text) {
  return pattern.empty() || fnmatch(pattern.c_str(), text.c_str(), 0) == 0;
}

void CaseRegistry::add(Case c) {
  const std::string prefix = std::string(to_string(c.kind)) + "/";
  if (c.id.rfind(prefix, 0) != 0) {
    throw std::logic_error("case id '" + c.id + "' must start with '" + prefix + "'");
  }
  for (char ch : c.id) {
    if (!(std::islower(static_cast<unsigned char>(ch)) || std::isdigit(static_cast<unsigned char>(ch)) ||
          ch == '-' || ch == '/')) {
      throw std::logic_error("case id '" + c.id + "': only a-z, 0-9, '-' and '/' are allowed");
    }
  }
  if (!c.run) throw std::logic_error("case '" + c.id + "' has no run function");
  for (const auto& existing : cases_) {
    if (existing.id == c.id) throw std::logic_error("duplicate case id '" + c.id + "'");
  }
  cases_.push_back(std::move(c));
}

void CaseRegistry::add(const std::string& id, const std::string& title, bool quick,
                       std::function<Outcome(const CaseContext&)> run) {
  Case c;
  c.id = id;
  c.title = title;
  c.quick = quick;
  c.run = std::move(run);
  for (CaseKind kind : {CaseKind::verification, CaseKind::validation, CaseKind::calibration}) {
    if (id.rfind(std::string(to_string(kind)) + "/", 0) == 0) c.kind = kind;
  }
  add(std::move(c));  // an id of no kind fails there, against the default kind's prefix
}

std::vector<const Case*> CaseRegistry::select(const std::string& glob, bool quick_only) const {
  std::vector<const Case*> out;
  for (const auto& c : cases_) {
    if ((!quick_only || c.quick) && glob_match(glob, c.id)) out.push_back(&c);
  }
  return out;
}

}  // namespace railvv::harness
