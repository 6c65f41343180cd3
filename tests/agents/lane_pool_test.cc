#include "serl/agents/lane_pool.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <thread>
#include <vector>

#include "serl/agents/adam.h"
#include "serl/agents/cache_lines.h"
#include "serl/agents/float_environment.h"
#include "support/allocation_counter.h"

namespace serl {
namespace {

// Runs an Adam step on moments that are subnormal and a zero gradient: the new moments
// (0.9·m, 0.999·v) are subnormal too, so they come out zero exactly when subnormals are
// flushed on the calling thread.
bool AdamFlushesSubnormalMoments() {
  Adam<float> adam(64, AdamConfig{});
  const float tiny = std::numeric_limits<float>::denorm_min() * 1000;  // ~1.4e-42
  adam.first_moment().setConstant(tiny);
  adam.second_moment().setConstant(tiny);
  Eigen::VectorXf theta = Eigen::VectorXf::Ones(64), gradient = Eigen::VectorXf::Zero(64);
  adam.Step(theta, gradient);
  return (adam.first_moment().array() == 0.0f).all() &&
         (adam.second_moment().array() == 0.0f).all();
}

TEST_CASE("Threads the project starts flush subnormals, so Adam's moments do not go subnormal",
          "[agents][lanes]") {
  // Catch2's main thread has the default floating-point modes: subnormals survive there.
  REQUIRE_FALSE(SubnormalsFlushedOnThisThread());
  REQUIRE_FALSE(AdamFlushesSubnormalMoments());

  // Both lanes, the worker's and the caller's: the caller's modes are restored afterwards.
  for (const int threads : {1, 2}) {
    LanePool pool(threads);
    bool flushes[2] = {false, false}, adam_zero[2] = {false, false};
    pool.Run([&](int lane) {
      flushes[lane] = SubnormalsFlushedOnThisThread();
      adam_zero[lane] = AdamFlushesSubnormalMoments();
    });
    CHECK(flushes[0]);
    CHECK(flushes[1]);
    CHECK(adam_zero[0]);
    CHECK(adam_zero[1]);
    CHECK_FALSE(SubnormalsFlushedOnThisThread());
  }

  // ParallelFor's helper thread (the items are slow enough that it takes some of them).
  std::vector<char> on_helper(8, 0), helper_flushes(8, 0);
  const std::thread::id caller = std::this_thread::get_id();
  ParallelFor(8, 2, [&](int i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    on_helper[i] = std::this_thread::get_id() != caller;
    if (on_helper[i]) helper_flushes[i] = AdamFlushesSubnormalMoments();
  });
  REQUIRE(std::count(on_helper.begin(), on_helper.end(), 1) > 0);
  CHECK(on_helper == helper_flushes);

  FlushSubnormalsOnThisThread();
  CHECK(SubnormalsFlushedOnThisThread());
  CHECK(AdamFlushesSubnormalMoments());
}

TEST_CASE("LanePool runs both lanes once, on two threads or on the caller", "[agents][lanes]") {
  for (const int threads : {1, 2}) {
    LanePool pool(threads);
    CHECK(pool.threads() == threads);
    for (int round = 0; round < 200; ++round) {  // many rounds: the worker spins, then sleeps
      int calls[2] = {0, 0};
      std::thread::id ids[2];
      pool.Run([&](int lane) {
        ++calls[lane];
        ids[lane] = std::this_thread::get_id();
      });
      REQUIRE(calls[0] == 1);
      REQUIRE(calls[1] == 1);
      CHECK(ids[0] == std::this_thread::get_id());
      CHECK((ids[1] == std::this_thread::get_id()) == (threads == 1));
      if (round % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
}

TEST_CASE("LanePool evicts shared lines only with two threads, as asked or as measured",
          "[agents][lanes]") {
  CHECK(LanePool(2, SharedLines::kEvict).evicts_shared_lines());
  CHECK_FALSE(LanePool(2, SharedLines::kKeep).evicts_shared_lines());
  // One thread shares nothing, whatever is asked; the measurement runs and leaves a usable pool.
  CHECK_FALSE(LanePool(1, SharedLines::kEvict).evicts_shared_lines());
  CHECK_FALSE(LanePool(1, SharedLines::kMeasure).evicts_shared_lines());
  CHECK_FALSE(LanePool(2).evicts_shared_lines());  // a pool asked nothing keeps them
  // Measuring again leaves a forced choice alone, and a measured pool usable, allocation-free.
  LanePool evicting(2, SharedLines::kEvict), measured(2, SharedLines::kMeasure);
  testing::AllocationCounter counter;
  evicting.MeasureSharedLines();
  measured.MeasureSharedLines();
  CHECK(counter.count() == 0);
  CHECK(evicting.evicts_shared_lines());
  int calls = 0;
  measured.Run([&](int lane) { calls += lane == 1; });
  CHECK(calls == 1);
}

TEST_CASE("Evicting memory from the caches keeps its contents, at any alignment",
          "[agents][lanes]") {
  std::vector<float> data(10000);
  for (std::size_t k = 0; k < data.size(); ++k) data[k] = static_cast<float>(k) * 0.5f;
  const std::vector<float> before = data;
  EvictFromCaches(data.data() + 3, 4097 * sizeof(float));  // starts and ends inside a line
  EvictFromCaches(data.data(), data.size() * sizeof(float));
  EvictFromCaches(data.data(), 0);
  CHECK(data == before);
  data[5] += 1.0f;  // and stays writable
  CHECK(data[5] == before[5] + 1.0f);
}

TEST_CASE("LanePool rethrows a lane's exception and stays usable", "[agents][lanes]") {
  LanePool pool(2);
  CHECK_THROWS_WITH(pool.Run([](int lane) {
    if (lane == 1) throw std::runtime_error("lane 1 failed");
  }),
                    "lane 1 failed");
  CHECK_THROWS_WITH(pool.Run([](int lane) {
    if (lane == 0) throw std::runtime_error("lane 0 failed");
  }),
                    "lane 0 failed");
  int sum = 0;
  pool.Run([&](int lane) {
    if (lane == 1) sum += 1;
  });
  CHECK(sum == 1);
}

TEST_CASE("LanePool::Run allocates nothing", "[agents][lanes]") {
  LanePool pool(2);
  double out[2] = {0, 0};
  pool.Run([&](int lane) { out[lane] = lane; });  // the worker is up
  testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) pool.Run([&](int lane) { out[lane] += 1.0; });
  CHECK(counter.count() == 0);
  CHECK(out[1] == 101.0);
}

TEST_CASE("SplitForLane covers the range in two parts cut at a multiple of the granule",
          "[agents][lanes]") {
  for (Eigen::Index n : {0, 1, 2, 7, 12, 32, 256, 512, 1000, 150000}) {
    for (Eigen::Index granule : {1, 16, 48, 1024}) {
      const LaneRange a = SplitForLane(n, 0, granule), b = SplitForLane(n, 1, granule);
      INFO("n " << n << " granule " << granule);
      CHECK(a.begin == 0);
      CHECK(a.end == b.begin);
      CHECK(b.end == n);
      CHECK((a.end % granule == 0 || a.end == n));
      CHECK(std::abs(a.size() - b.size()) <= granule + 1);
    }
  }
}

TEST_CASE("ParallelFor visits every index once and rethrows", "[agents][lanes]") {
  for (const int threads : {1, 2, 3}) {
    std::vector<int> visits(37, 0);
    ParallelFor(37, threads, [&](int i) { ++visits[i]; });
    for (int v : visits) CHECK(v == 1);
  }
  CHECK_THROWS_WITH(ParallelFor(10, 2,
                                [](int i) {
                                  if (i == 4) throw std::runtime_error("index 4");
                                }),
                    "index 4");
}

TEST_CASE("ResolveThreads: a positive request stands, 0 means all cores up to two",
          "[agents][lanes]") {
  CHECK(ResolveThreads(1) == 1);
  CHECK(ResolveThreads(3) == 3);
  const int automatic = ResolveThreads(0);
  CHECK(automatic >= 1);
  CHECK(automatic <= LanePool::kLanes);
}

}  // namespace
}  // namespace serl
