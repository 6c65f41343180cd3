#pragma once

#include <cstdint>

namespace serl::testing {

// Counts heap allocations (malloc and friends; operator new and Eigen go through malloc) made by
// this thread while alive. Linking allocation_counter.cc interposes the C allocator of the
// whole test binary, so code inside our static libraries is counted too.
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  std::int64_t count() const;
};

}  // namespace serl::testing
