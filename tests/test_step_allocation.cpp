// A time step of either integrator allocates nothing on the heap: the reference path
// (CentralDifference over CoupledModel::evaluate) and the fast path (FastIntegrator), on a small
// flexible-wheelset model, after their start.
//
// Why a counter and not EIGEN_RUNTIME_NO_MALLOC: that macro checks the Eigen code compiled in the
// translation unit that defines it, and the steps are compiled in librailvv_model. This executable
// instead replaces the C allocation functions (glibc: malloc and friends defined here forward to
// __libc_malloc and friends; libstdc++'s operator new, every form, allocates through them), or in
// the checked build (RAILVV_SANITIZE) installs AddressSanitizer's allocation hook, so that it
// counts every allocation of the process, the library's included. The positive controls below
// show that it does. Being its own executable (one per tests/test_*.cpp), the replacement touches
// no other test.
#define BOOST_TEST_MODULE step_allocation
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "model/deck/scenario_deck.hpp"
#include "model/simulation/central_difference.hpp"
#include "model/simulation/fast_integrator.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RAILVV_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define RAILVV_TEST_ASAN 1
#endif

#if defined(RAILVV_TEST_ASAN)
#include <sanitizer/allocator_interface.h>
#endif

namespace {

// The process's allocation count while counting is on. Global because the allocation functions
// are: they take no context.
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void count_allocation() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

#if defined(RAILVV_TEST_ASAN)

namespace {

void on_allocation(const volatile void*, std::size_t) { count_allocation(); }
void on_free(const volatile void*) {}
[[maybe_unused]] const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(on_allocation, on_free);

}  // namespace

#elif defined(__GLIBC__)

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  count_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  count_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  count_allocation();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return 22;  // EINVAL
  count_allocation();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}

#else
#error "tests/test_step_allocation.cpp counts allocations through glibc or AddressSanitizer only"
#endif

namespace {

using namespace railvv;

// The heap allocations made while f runs.
template <class F>
long allocations_during(F&& f) {
  allocations.store(0);
  counting.store(true);
  f();
  counting.store(false);
  return allocations.load();
}

// Small but whole: the flexible wheelset on a coarse mesh (modes to 2 kHz, the modal analysis in
// seconds and cached), 20 bays of track with rail modes to 2 kHz, a wheel flat in the first
// steps' reach so that the contact's points come and go as in a run.
simulation::Scenario small_flexible_scenario() {
  const std::string text = R"(
[run]
speed_kmh = 100.0
duration_s = 0.01
[wheelset]
model = "flexible"
max_frequency_Hz = 2000.0
element_size_m = 0.05
elements_across_thickness = 1.5
corner_refinement = 0.5
[track]
sleepers = 20
max_frequency_Hz = 2000.0
[excitation]
kind = "wheel_flat"
flat_length_m = 0.050
flat_angle_rad = 3.14159265358979
)";
  return deck::read_scenario(deck::Deck::parse(text, "small-flexible.toml"));
}

// Past the start: the fast path's substeps (FastIntegratorOptions, three steps by default) and
// its restart from their state allocate, once.
constexpr int kWarmUpSteps = 5;
// Counted one by one: more steps than the fast path's period of whole-state checks, so that a
// step with the check is among them.
constexpr int kCountedSteps = 100;

// The allocations of each of kCountedSteps steps after the warm-up.
template <class Integrator>
std::array<long, kCountedSteps> allocations_per_step(Integrator& integ) {
  for (int k = 0; k < kWarmUpSteps; ++k) integ.step();
  std::array<long, kCountedSteps> per_step{};
  for (long& n : per_step) n = allocations_during([&] { integ.step(); });
  return per_step;
}

void require_none(const std::array<long, kCountedSteps>& per_step, const char* path) {
  for (int k = 0; k < kCountedSteps; ++k) {
    BOOST_TEST(per_step[k] == 0, path << " step " << kWarmUpSteps + k + 1 << " allocated " << per_step[k] << " times");
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(step_allocation)

// The counter counts: an allocation through operator new (a vector's growth, an over-aligned
// new), through Eigen (a dynamic vector) and in the model library's compiled code (a state built
// there), each seen here, so that the zero counts below can fail.
BOOST_AUTO_TEST_CASE(the_counter_sees_every_allocation) {
  std::vector<double> grown;
  BOOST_TEST(allocations_during([&] {
               for (int i = 0; i < 100; ++i) grown.push_back(i);
             }) > 0);
  struct alignas(64) Wide {
    double x[8];
  };
  // Kept through a volatile pointer: a new-expression whose result is only deleted may be elided
  // (clang does it at -O1, the sanitized build's level).
  Wide* volatile wide = nullptr;
  BOOST_TEST(allocations_during([&] { wide = new Wide(); }) == 1);
  delete wide;
  Eigen::VectorXd v;
  BOOST_TEST(allocations_during([&] { v = Eigen::VectorXd::Zero(1000); }) == 1);
  const auto model = simulation::CoupledModel::build(small_flexible_scenario(), test::cache_dir("step-allocation"));
  simulation::CoupledState state;
  BOOST_TEST(allocations_during([&] { state = model.initial_state(); }) > 0);
  BOOST_TEST(grown.size() == 100u);
  BOOST_TEST(v.size() == 1000);
}

BOOST_AUTO_TEST_CASE(a_step_of_either_integrator_allocates_nothing) {
  const auto model = simulation::CoupledModel::build(small_flexible_scenario(), test::cache_dir("step-allocation"));
  BOOST_TEST_REQUIRE(model.wheelset_modes() > 6);  // flexible: more than the rigid-body modes
  const simulation::CoupledState start = simulation::solve_steady_state(model).state;

  simulation::CentralDifference reference(model, simulation::default_time_step_s(model), start);
  require_none(allocations_per_step(reference), "reference");

  simulation::FastIntegrator fast(model, simulation::fast_time_step_s(model), start);
  require_none(allocations_per_step(fast), "fast");
  // The steps ran as steps: the contact carried the wheel.
  BOOST_TEST(fast.evaluation().wheels[0].forces.vertical_N > 1e4);
  BOOST_TEST(reference.evaluation().wheels[0].forces.vertical_N > 1e4);
}

BOOST_AUTO_TEST_SUITE_END()
