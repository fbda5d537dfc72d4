// The bench's memo of runs (bench/run_memo.hpp): what makes two asks the same run (settings,
// overridden keys, file, function, type), one computation for threads that ask at once, failures
// kept as thrown; and a validation case whose runs come from a memo that already holds them reports the
// same values, bit for bit, as the case computing them on a memo of its own.
#define BOOST_TEST_MODULE run_memo
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench/run_memo.hpp"
#include "harness/all_cases.hpp"
#include "harness/runner.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace railvv;

namespace {

// Runs whose result says what they read, so that a wrong share shows as a wrong value.
double read_x(const deck::Deck& d, const fs::path&) { return d.root().table("m").number("x_m", 0.0, deck::Range::any("m")); }
double read_x_twice(const deck::Deck& d, const fs::path& cache) { return 2.0 * read_x(d, cache); }
long read_x_rounded(const deck::Deck& d, const fs::path& cache) { return static_cast<long>(read_x(d, cache)); }
double slow_read_x(const deck::Deck& d, const fs::path& cache) {
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  return read_x(d, cache);
}
double fail(const deck::Deck& d, const fs::path&) { throw std::runtime_error("no run of " + d.file().string()); }

deck::Deck deck_of(const std::string& text, const deck::Overrides& overrides = {}, const std::string& name = "m.toml") {
  return deck::Deck::parse(text, name, overrides);
}

const fs::path kCache = "cache";

}  // namespace

BOOST_AUTO_TEST_SUITE(keys)

BOOST_AUTO_TEST_CASE(same_deck_is_computed_once) {
  harness::RunMemo memo;
  const auto first = memo.get(read_x, deck_of("[m]\nx_m = 3.0\n"), kCache);
  const auto again = memo.get(read_x, deck_of("[m]\nx_m = 3.0  # the same value, written otherwise\n"), kCache);
  BOOST_TEST(*first == 3.0);
  BOOST_TEST(again.get() == first.get());
  BOOST_TEST(memo.counts().computed == 1u);
  BOOST_TEST(memo.counts().shared == 1u);
}

BOOST_AUTO_TEST_CASE(other_settings_file_function_or_cache_are_other_runs) {
  harness::RunMemo memo;
  const std::string text = "[m]\nx_m = 3.0\n";
  BOOST_TEST(*memo.get(read_x, deck_of(text), kCache) == 3.0);
  BOOST_TEST(*memo.get(read_x, deck_of("[m]\nx_m = 4.0\n"), kCache) == 4.0);
  BOOST_TEST(*memo.get(read_x_twice, deck_of(text), kCache) == 6.0);
  BOOST_TEST(*memo.get(read_x_rounded, deck_of(text), kCache) == 3L);
  BOOST_TEST(*memo.get(read_x, deck_of(text, {}, "other.toml"), kCache) == 3.0);
  BOOST_TEST(*memo.get(read_x, deck_of(text), "other-cache") == 3.0);
  BOOST_TEST(memo.counts().computed == 6u);
  BOOST_TEST(memo.counts().shared == 0u);
}

// An override to the file's own value leaves the same settings, but a reader may tell an
// overridden key from the file's (a Table 2 boundary under an override of its inputs): another run.
BOOST_AUTO_TEST_CASE(overridden_keys_are_part_of_the_key) {
  harness::RunMemo memo;
  const std::string text = "[m]\nx_m = 3.0\n";
  const deck::Overrides same_value{{"m.x_m", 3.0, "test"}};
  BOOST_REQUIRE(deck_of(text).same_settings(deck_of(text, same_value)));
  const auto own = memo.get(read_x, deck_of(text), kCache);
  const auto overridden = memo.get(read_x, deck_of(text, same_value), kCache);
  BOOST_TEST(overridden.get() != own.get());
  // The same override again, from elsewhere, and an override that sets the file's settings: shared.
  BOOST_TEST(memo.get(read_x, deck_of(text, {{"m.x_m", 3.0, "elsewhere"}}), kCache).get() == overridden.get());
  BOOST_TEST(*memo.get(read_x, deck_of("[m]\nx_m = 1.0\n", same_value), kCache) == 3.0);
  BOOST_TEST(memo.counts().computed == 2u);
  BOOST_TEST(memo.counts().shared == 2u);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(threads)

BOOST_AUTO_TEST_CASE(threads_asking_at_once_share_one_computation) {
  harness::RunMemo memo;
  const deck::Deck d = deck_of("[m]\nx_m = 5.0\n");
  std::vector<std::shared_ptr<const double>> got(8);
  std::vector<std::thread> pool;
  for (std::size_t i = 0; i < got.size(); ++i) pool.emplace_back([&, i] { got[i] = memo.get(slow_read_x, d, kCache); });
  for (auto& t : pool) t.join();
  for (const auto& g : got) BOOST_TEST(g.get() == got.front().get());
  BOOST_TEST(*got.front() == 5.0);
  BOOST_TEST(memo.counts().computed == 1u);
  BOOST_TEST(memo.counts().shared == 7u);
}

// A failure is the run's (its deck's): kept, and every asker gets it.
BOOST_AUTO_TEST_CASE(a_failed_run_fails_every_asker) {
  harness::RunMemo memo;
  const deck::Deck d = deck_of("[m]\nx_m = 5.0\n");
  for (int ask = 0; ask < 2; ++ask) {
    BOOST_TEST(test::error_of<std::runtime_error>([&] { memo.get(fail, d, kCache); }) == "no run of m.toml");
  }
  BOOST_TEST(memo.counts().computed == 1u);
  BOOST_TEST(memo.counts().shared == 1u);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(bench)

// curve-against-tangent runs the curve's flat and the tangent's: once on a memo of its own, once
// after wheel-flat-curve and wheel-flat-tangent have put both runs in the memo it gets. --quick
// leaves the bands out (one run per deck).
BOOST_AUTO_TEST_CASE(shared_runs_give_the_same_values) {
  const harness::CaseRegistry registry = harness::all_cases();
  const auto find = [&](const std::string& id) -> const harness::Case& {
    const auto selected = registry.select(id, false);
    BOOST_REQUIRE(selected.size() == 1u);
    return *selected.front();
  };
  harness::BenchOptions o;
  o.source_dir = test::source_dir();
  o.cache_dir = test::cache_dir("simulation");
  o.quick = true;
  o.progress.quiet = true;
  const harness::Case& ratio = find("validation/coupled/curve-against-tangent");

  const auto own = std::make_shared<harness::RunMemo>();
  const harness::CaseResult alone = harness::run_case(ratio, o, [](double) {}, own);
  BOOST_TEST(own->counts().computed == 2u);

  const auto shared = std::make_shared<harness::RunMemo>();
  for (const char* id : {"validation/coupled/wheel-flat-curve", "validation/coupled/wheel-flat-tangent"}) {
    BOOST_TEST(harness::run_case(find(id), o, [](double) {}, shared).error == "");
  }
  const harness::CaseResult after = harness::run_case(ratio, o, [](double) {}, shared);
  BOOST_TEST(shared->counts().computed == 2u);
  BOOST_TEST(shared->counts().shared == 2u);

  BOOST_TEST(alone.error == "");
  BOOST_TEST(after.error == "");
  BOOST_REQUIRE(alone.checks.size() == after.checks.size());
  for (std::size_t k = 0; k < alone.checks.size(); ++k) {
    BOOST_TEST(alone.checks[k].quantity == after.checks[k].quantity);
    BOOST_TEST(alone.checks[k].measured == after.checks[k].measured);  // bit for bit: no tolerance
  }
  BOOST_REQUIRE(alone.reported.size() == after.reported.size());
  for (std::size_t k = 0; k < alone.reported.size(); ++k) {
    BOOST_TEST(alone.reported[k].quantity == after.reported[k].quantity);
    BOOST_TEST(alone.reported[k].value == after.reported[k].value);
  }
}

BOOST_AUTO_TEST_SUITE_END()
