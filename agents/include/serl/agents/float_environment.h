#pragma once

namespace serl {

// Flush-to-zero and denormals-are-zero for the calling thread's SSE/AVX arithmetic.
//
// Why: Adam's moments and the gradients of dead or saturated units decay towards zero in
// training and become subnormal; on Intel cores every operation on a subnormal float takes a
// microcode assist, which made Adam::Step 57% of a training run's time (docs/performance.md).
// Values below 1.2e-38 (float) or 2.2e-308 (double) carry nothing a network or the ODE contact
// solver needs, so they are read and written as zero instead.
//
// The flags are per thread: call this first in main() and first in every thread the project
// starts (LanePool and ParallelFor do). Threads created after the call inherit the flags.
// A no-op on CPUs without these modes.
void FlushSubnormalsOnThisThread();

// True when the calling thread reads and writes subnormals as zero.
bool SubnormalsFlushedOnThisThread();

// Flushes subnormals on the calling thread while alive, then restores its previous modes: for
// library entry points (Train, a LanePool step) whose caller may not have set them, so that a
// run gives the same bits whether it is started by `serl`, a test or another program.
class ScopedSubnormalFlush {
 public:
  ScopedSubnormalFlush();
  ~ScopedSubnormalFlush();
  ScopedSubnormalFlush(const ScopedSubnormalFlush&) = delete;
  ScopedSubnormalFlush& operator=(const ScopedSubnormalFlush&) = delete;

 private:
  unsigned saved_;
};

}  // namespace serl
