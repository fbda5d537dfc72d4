// The runs that several cases, or several points of their bands, ask for with the same deck: each
// is computed once per bench process and handed to every case that asks.
// `railvv bench` makes one memo for the whole run (harness/runner.cpp) and every case's context
// carries it (CaseContext::runs), the band studies' copies of the context included.
//
//   // A run is a plain function of its deck (and the cache of precomputed models, which decides
//   // nothing): no capture, so that the function itself names what is computed.
//   FlatRun flat_run(const deck::Deck& d, const std::filesystem::path& cache_dir);
//
//   const deck::Deck d = ctx.load_deck("validation/cases/curve-wheel-flat.toml");
//   std::shared_ptr<const FlatRun> r = ctx.runs->get(flat_run, d, ctx.cache_dir);
//   ctx.runs->counts();  // {computed, shared}: what the bench reports at the end
//
// A run is asked for again when the same function is called with a deck that reads the same:
//   - the same settings (Deck::same_settings: the documents with the overrides applied), and
//   - the same overridden keys: a reader may treat a key differently when it was overridden, even
//     to the value the file holds (model/deck/scenario_deck.hpp: a Table 2 boundary under an
//     override of its inputs becomes the vehicle's), so an override never shares a run with the
//     file's own value;
//   - the same file and data root, which relative paths resolve against (Deck::resolve);
//   - the same cache folder (a cache decides nothing, by its contract; compared all the same).
// Nothing else reaches a run, so these make the key complete. Two threads asking for the same run
// get one computation: the second waits for the first. A run that throws is kept as thrown, and
// every asker gets its error: a run's failure (no steady state) is its deck's, the same for all;
// only a deck error raised inside the run names where an override came from (Override::origin),
// which the key leaves out. Values are kept for the memo's life (the bench process), const and
// shared by all that asked.
#pragma once

#include <cstddef>
#include <filesystem>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

#include "model/deck/deck.hpp"

namespace railvv::harness {

class RunMemo {
 public:
  template <class T>
  using Run = T (*)(const deck::Deck& deck, const std::filesystem::path& cache_dir);

  struct Counts {
    std::size_t computed = 0;  // runs this memo computed (a run that threw included)
    std::size_t shared = 0;    // asks it answered with a run computed before or by another thread
  };

  template <class T>
  std::shared_ptr<const T> get(Run<T> run, const deck::Deck& deck, const std::filesystem::path& cache_dir);

  Counts counts() const;

 private:
  using Value = std::shared_future<std::shared_ptr<const void>>;
  struct Key {
    std::type_index type;
    void (*run)();  // the function, as a comparable pointer (never called through this type)
    deck::Deck deck;
    std::vector<std::string> overridden;
    std::filesystem::path cache_dir;
    bool same(const Key& other) const;
  };
  struct Entry {
    Key key;
    Value value;
  };

  // The entry of `key`, and whether it is new: then the caller computes it into `mine`.
  std::pair<Value, bool> find_or_add(const Key& key, std::promise<std::shared_ptr<const void>>& mine);

  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
  Counts counts_;
};

template <class T>
std::shared_ptr<const T> RunMemo::get(Run<T> run, const deck::Deck& deck, const std::filesystem::path& cache_dir) {
  const Key key{typeid(T), reinterpret_cast<void (*)()>(run), deck, deck.overridden_keys(), cache_dir};
  std::promise<std::shared_ptr<const void>> mine;
  const auto [value, computes] = find_or_add(key, mine);
  if (computes) {
    try {
      mine.set_value(std::make_shared<const T>(run(deck, cache_dir)));
    } catch (...) {
      mine.set_exception(std::current_exception());
    }
  }
  return std::static_pointer_cast<const T>(value.get());
}

}  // namespace railvv::harness
