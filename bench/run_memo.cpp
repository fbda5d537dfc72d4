#include "bench/run_memo.hpp"

#include <algorithm>

namespace railvv::harness {

bool RunMemo::Key::same(const Key& other) const {
  // The cheap parts first: most asks differ in their function or their overridden keys.
  return type == other.type && run == other.run && overridden == other.overridden && cache_dir == other.cache_dir &&
         deck.file() == other.deck.file() && deck.root().data_root() == other.deck.root().data_root() &&
         deck.same_settings(other.deck);
}

std::pair<RunMemo::Value, bool> RunMemo::find_or_add(const Key& key, std::promise<std::shared_ptr<const void>>& mine) {
  const std::lock_guard lock(mutex_);
  const auto known = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key.same(key); });
  if (known != entries_.end()) {
    ++counts_.shared;
    return {known->value, false};
  }
  entries_.push_back({key, mine.get_future().share()});
  ++counts_.computed;
  return {entries_.back().value, true};
}

RunMemo::Counts RunMemo::counts() const {
  const std::lock_guard lock(mutex_);
  return counts_;
}

}  // namespace railvv::harness
