// The per-period loop allocates nothing: a run of 10 s makes exactly as many
// heap allocations as a run of 1 s (everything is reserved up front: the
// trajectory, telemetry, the plant's and controller's state). Counted by
// replacing operator new for this test program only; the counter is the one
// global the replacement needs.
#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/plants.h"
#include "cartpole/app/run_scenario.h"

namespace {
std::atomic<std::size_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace cartpole {
namespace {

// Allocations of one rollout (plant and controller built beforehand).
std::size_t allocations_of(const std::string& plant_name, double duration, TrajectorySink* sink) {
  Scenario s = load_builtin_scenario(std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml");
  s.select_plant(plant_name);
  s.sim.duration = duration;
  const RunPlan plan = compile(s, "paper.toml");
  const std::unique_ptr<Plant> plant = make_plant(plan);
  const std::unique_ptr<Controller> controller = make_controller(plan);
  RolloutOptions options;
  options.sink = sink;
  const std::size_t before = g_allocations.load();
  const RolloutResult result = run_rollout(plan, *plant, *controller, options);
  const std::size_t used = g_allocations.load() - before;
  EXPECT_EQ(result.status, RolloutStatus::kOk) << plant_name;
  return used;
}

TEST(LoopAllocations, TenTimesLongerRunsAllocateNoMore) {
  for (const std::string plant : {"paper", "exact", "bullet"}) {
    const std::size_t short_run = allocations_of(plant, 1.0, nullptr);
    const std::size_t long_run = allocations_of(plant, 10.0, nullptr);
    EXPECT_GT(short_run, 0u);  // the counter counts: the trajectory's columns at least
    EXPECT_EQ(long_run, short_run) << plant;
  }
}

TEST(LoopAllocations, StreamingAllocatesNothingPerBlock) {
  DiscardRows discard;  // 10 s = 10 001 rows = two full blocks and a partial one
  EXPECT_EQ(allocations_of("paper", 10.0, &discard), allocations_of("paper", 1.0, &discard));
}

}  // namespace
}  // namespace cartpole
