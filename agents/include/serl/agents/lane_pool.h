#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <thread>
#include <type_traits>
#include <vector>

namespace serl {

// The fork–join steps of a TD3 update split their work into exactly kLanes lanes (the twin
// critics; the two halves of a batch's samples, or of a weight gradient's columns; the two
// halves of a parameter vector). The split never depends on the number of threads: with one
// thread the lanes run one after the other on the caller (or, where that is the same bits and
// faster, the work runs whole), with two they run at once, and the results are the same bits
// either way.
//
// Both lanes run with subnormals flushed (float_environment.h). Between Run calls the worker
// stays awake for up to a millisecond (spinning, then yielding the core: through the
// environment step between two updates), then sleeps on a futex so that an idle pool costs no
// CPU.
//
// Whether lanes evict lines that both cores read before one core writes them (cache_lines.h)
// is a question of the machine: where the two cores share no cache, evicting is several times
// faster; where they share one, it only sends the lines to memory and back. On a VM the answer
// changes while a run goes on (the hypervisor moves the virtual CPUs: docs/performance.md), so
// kMeasure times both on this pool's cores when it starts and again at each
// MeasureSharedLines() (under a millisecond each). It changes only where data waits, never a
// result.
enum class SharedLines { kMeasure, kEvict, kKeep };

class LanePool {
 public:
  static constexpr int kLanes = 2;

  // threads: 1 (everything on the caller) or more (one worker thread; lanes are only two).
  explicit LanePool(int threads, SharedLines shared_lines = SharedLines::kKeep);
  ~LanePool();
  LanePool(const LanePool&) = delete;
  LanePool& operator=(const LanePool&) = delete;

  int threads() const { return worker_.joinable() ? 2 : 1; }
  // Whether a lane should EvictFromCaches what both lanes have read and one will write next
  // (never with one thread: nothing is shared then).
  bool evicts_shared_lines() const { return evicts_shared_lines_; }
  // With kMeasure and two threads, times both ways again and takes the faster; else nothing.
  // Allocates nothing; runs lane tasks, so not from inside one.
  void MeasureSharedLines();

  // Calls task(0) and task(1) and returns when both have returned; an exception thrown by
  // either is rethrown here. Allocates nothing.
  template <typename Task>
  void Run(Task&& task) {
    using Callable = std::remove_reference_t<Task>;
    Dispatch(const_cast<void*>(static_cast<const void*>(&task)),
             [](void* t, int lane) { (*static_cast<Callable*>(t))(lane); });
  }

 private:
  using Trampoline = void (*)(void*, int);
  void Dispatch(void* task, Trampoline call);
  void WorkerLoop();

  void* task_{nullptr};
  Trampoline call_{nullptr};
  std::exception_ptr worker_error_;
  std::atomic<std::uint32_t> posted_{0};  // generation of the last posted task
  std::atomic<std::uint32_t> done_{0};    // generation the worker finished last
  std::atomic<bool> stop_{false};
  SharedLines shared_lines_;
  bool evicts_shared_lines_{false};
  std::vector<float> probe_lines_;  // MeasureSharedLines' memory
  std::thread worker_;
};

// The half-open range [begin, end) of lane `lane` when n items are split into kLanes parts
// whose boundaries are multiples of `granule` (so that vectorized loops and matrix kernels see
// the same blocks whichever lane runs them).
struct LaneRange {
  Eigen::Index begin;
  Eigen::Index end;
  Eigen::Index size() const { return end - begin; }
};
LaneRange SplitForLane(Eigen::Index n, int lane, Eigen::Index granule = 1);

// The cores of this machine (at least 1).
int HardwareThreads();

// The number of threads `requested` resolves to: requested itself when positive, else all
// cores up to LanePool::kLanes (a TD3 update has no more parallel work than that).
int ResolveThreads(int requested);

// Calls work(i) for i in [0, count) on `threads` threads (the caller and threads − 1 started
// for this call, subnormals flushed in each), each taking the next index when it is free.
// Rethrows the first exception after all have stopped.
void ParallelFor(int count, int threads, const std::function<void(int)>& work);

}  // namespace serl
