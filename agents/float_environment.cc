#include "serl/agents/float_environment.h"

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace serl {

#if defined(__SSE__)
namespace {
constexpr unsigned kFlushToZero = 0x8000;       // MXCSR.FTZ: subnormal results become 0
constexpr unsigned kDenormalsAreZero = 0x0040;  // MXCSR.DAZ: subnormal inputs read as 0
}  // namespace

void FlushSubnormalsOnThisThread() { _mm_setcsr(_mm_getcsr() | kFlushToZero | kDenormalsAreZero); }

bool SubnormalsFlushedOnThisThread() {
  const unsigned both = kFlushToZero | kDenormalsAreZero;
  return (_mm_getcsr() & both) == both;
}

ScopedSubnormalFlush::ScopedSubnormalFlush() : saved_(_mm_getcsr()) {
  _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero);
}

ScopedSubnormalFlush::~ScopedSubnormalFlush() { _mm_setcsr(saved_); }
#else
void FlushSubnormalsOnThisThread() {}
bool SubnormalsFlushedOnThisThread() { return false; }
ScopedSubnormalFlush::ScopedSubnormalFlush() : saved_(0) {}
ScopedSubnormalFlush::~ScopedSubnormalFlush() {}
#endif

}  // namespace serl
