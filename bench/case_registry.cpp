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
  kind_of(c.id);  // an id that names no kind throws here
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

void CaseRegistry::add_table(const std::string& file, CaseTable table) {
  const auto slash = file.rfind('/');
  const std::string name = file.substr(slash + 1);
  const std::string prefix = file.substr(0, slash) + "/" + name.substr(0, name.find_first_of("_.")) + "/";
  for (Case& c : table) {
    if (c.id.rfind(prefix, 0) != 0) {
      throw std::logic_error("case id '" + c.id + "' in " + file + ": the ids of this file start with '" + prefix +
                             "' (its folder and the first word of its name); put the case in a file of its topic");
    }
    add(std::move(c));
  }
}

std::vector<const Case*> CaseRegistry::select(const std::string& glob, bool quick_only) const {
  std::vector<const Case*> out;
  for (const auto& c : cases_) {
    if ((!quick_only || c.quick) && glob_match(glob, c.id)) out.push_back(&c);
  }
  return out;
}

}  // namespace railvv::harness
