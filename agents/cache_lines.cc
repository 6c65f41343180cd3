#include "serl/agents/cache_lines.h"

#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace serl {

void EvictFromCaches(const void* data, std::size_t bytes) {
#if defined(__SSE2__)
  constexpr std::uintptr_t kLine = 64;  // every x86-64 core's cache line
  const auto begin = reinterpret_cast<std::uintptr_t>(data) & ~(kLine - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(data) + bytes;
  for (std::uintptr_t line = begin; line < end; line += kLine) {
#if defined(__CLFLUSHOPT__)
    _mm_clflushopt(reinterpret_cast<void*>(line));  // weakly ordered: the flushes overlap
#else
    _mm_clflush(reinterpret_cast<void*>(line));
#endif
  }
  _mm_sfence();  // the lines are out before this lane's next store
#else
  static_cast<void>(data);
  static_cast<void>(bytes);
#endif
}

}  // namespace serl
