#include "serl/agents/lane_pool.h"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <utility>
#include <vector>

#include "serl/agents/cache_lines.h"
#include "serl/agents/float_environment.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace serl {
namespace {

void CpuRelax() {
#if defined(__SSE2__)
  _mm_pause();
#endif
}

// How a waiting thread waits: it spins for kSpin (the gaps between the fork–joins of one
// update are a few microseconds), then keeps polling but yields the core at each poll until
// kStayAwake, then sleeps on a futex. kStayAwake is longer than one environment step (an ODE
// control step takes ~0.2 ms), so that the worker is awake when the next update starts: on the
// 2-core AMD EPYC VM an empty Run after a 0.5 ms pause took 53 µs on a sleeping worker, 0.3 µs
// on an awake one. With a 220 µs pause between TD3 updates (batch 32, in one process, slices
// interleaved) this gave 878 and 826 updates/s against 867 and 785 for sleeping after 50 µs.
// Yielding, not spinning, through the environment step leaves the core to any other runnable
// thread: spinning the whole millisecond made training tests run 3–4× slower under `ctest -j2`.
constexpr auto kSpin = std::chrono::microseconds(50);
constexpr auto kStayAwake = std::chrono::microseconds(1000);

// Waits until `flag` differs from `seen` and returns the new value.
std::uint32_t AwaitChange(const std::atomic<std::uint32_t>& flag, std::uint32_t seen) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  for (int spin = 0;; ++spin) {
    const std::uint32_t now = flag.load(std::memory_order_acquire);
    if (now != seen) return now;
    CpuRelax();
    if (spin % 64 == 63 && Clock::now() - start > kSpin) break;
  }
  while (Clock::now() - start < kStayAwake) {
    std::this_thread::yield();
    const std::uint32_t now = flag.load(std::memory_order_acquire);
    if (now != seen) return now;
  }
  for (;;) {
    flag.wait(seen, std::memory_order_acquire);
    const std::uint32_t now = flag.load(std::memory_order_acquire);
    if (now != seen) return now;
  }
}

// Whether, on this pool's two cores, lane 0 writing `lines` after lane 1 has read them is slower
// than lane 1 evicting them and lane 0 then writing them (by a clear margin; best of five each).
bool EvictionIsFaster(LanePool& pool, std::vector<float>& lines) {
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  volatile float sink = 0.0f;
  double shared = 1e9, evicted = 1e9;
  for (int trial = 0; trial < 5; ++trial) {
    for (const bool evict : {false, true}) {
      double evicting = 0.0;
      pool.Run([&](int lane) {
        if (lane != 1) return;
        float sum = 0.0f;
        for (const float x : lines) sum += x;
        sink = sum;
        const auto start = Clock::now();
        if (evict) EvictFromCaches(lines.data(), lines.size() * sizeof(float));
        evicting = seconds_since(start);
      });
      const auto start = Clock::now();
      for (float& x : lines) x = 0.5f * x + 0.5f;
      const double writing = seconds_since(start);
      double& best = evict ? evicted : shared;
      best = std::min(best, evicting + writing);
    }
  }
  return evicted < 0.75 * shared;
}

}  // namespace

LanePool::LanePool(int threads, SharedLines shared_lines) : shared_lines_(shared_lines) {
  if (threads <= 1) return;
  worker_ = std::thread([this] { WorkerLoop(); });
  evicts_shared_lines_ = shared_lines == SharedLines::kEvict;
  if (shared_lines == SharedLines::kMeasure) {
    probe_lines_.assign(64 * 1024, 1.0f);  // 256 KB: about half a 512-256 network's parameters
    MeasureSharedLines();
  }
}

void LanePool::MeasureSharedLines() {
  if (shared_lines_ != SharedLines::kMeasure || !worker_.joinable()) return;
  evicts_shared_lines_ = EvictionIsFaster(*this, probe_lines_);
}

LanePool::~LanePool() {
  if (!worker_.joinable()) return;
  stop_.store(true, std::memory_order_relaxed);
  posted_.fetch_add(1, std::memory_order_release);
  posted_.notify_one();
  worker_.join();
}

void LanePool::Dispatch(void* task, Trampoline call) {
  // Lane 0 runs on the caller: with the worker's modes, whatever the caller's, so that the
  // lanes' bits never depend on which thread runs them.
  const ScopedSubnormalFlush flush;
  if (!worker_.joinable()) {
    for (int lane = 0; lane < kLanes; ++lane) call(task, lane);
    return;
  }
  task_ = task;
  call_ = call;
  const std::uint32_t generation = posted_.fetch_add(1, std::memory_order_release) + 1;
  posted_.notify_one();
  std::exception_ptr caller_error;
  try {
    call(task, 0);
  } catch (...) {
    caller_error = std::current_exception();
  }
  for (std::uint32_t seen = done_.load(std::memory_order_acquire); seen != generation;)
    seen = AwaitChange(done_, seen);
  if (caller_error) std::rethrow_exception(caller_error);
  if (worker_error_) std::rethrow_exception(std::exchange(worker_error_, nullptr));
}

void LanePool::WorkerLoop() {
  FlushSubnormalsOnThisThread();
  std::uint32_t seen = 0;
  for (;;) {
    seen = AwaitChange(posted_, seen);
    if (stop_.load(std::memory_order_relaxed)) return;
    try {
      call_(task_, 1);
    } catch (...) {
      worker_error_ = std::current_exception();
    }
    done_.store(seen, std::memory_order_release);
    done_.notify_one();
  }
}

LaneRange SplitForLane(Eigen::Index n, int lane, Eigen::Index granule) {
  // The boundary is n/2 rounded to the nearest multiple of the granule.
  const Eigen::Index middle = std::min(n, (n / 2 + granule / 2) / granule * granule);
  return lane == 0 ? LaneRange{0, middle} : LaneRange{middle, n};
}

int HardwareThreads() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int ResolveThreads(int requested) {
  return requested > 0 ? requested : std::min(HardwareThreads(), LanePool::kLanes);
}

void ParallelFor(int count, int threads, const std::function<void(int)>& work) {
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto drain = [&] {
    for (int i; (i = next++) < count;) {
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = count;
      }
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < std::min(threads, count); ++t)
    helpers.emplace_back([&] {
      FlushSubnormalsOnThisThread();
      drain();
    });
  drain();
  for (std::thread& t : helpers) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace serl
