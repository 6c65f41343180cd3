#pragma once

// SERL_UNDER_ASAN is defined when AddressSanitizer instruments this translation unit (the
// "sanitize" and "fuzz" presets), under GCC and Clang alike.
#if defined(__SANITIZE_ADDRESS__)
#define SERL_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SERL_UNDER_ASAN 1
#endif
#endif

#ifdef SERL_UNDER_ASAN
#include <sanitizer/lsan_interface.h>
#endif

namespace serl {

// Allocations made while one is alive are not reported as leaks: for libraries that allocate
// for the life of the process and never free (OpenMPI's initialization, whose components are
// unloaded before LeakSanitizer can even name them). Nothing without AddressSanitizer.
class LeakCheckPause {
 public:
#ifdef SERL_UNDER_ASAN
  LeakCheckPause() { __lsan_disable(); }
  ~LeakCheckPause() { __lsan_enable(); }
#else
  LeakCheckPause() {}   // user-provided, so that a pause is never an "unused variable"
  ~LeakCheckPause() {}  // NOLINT(modernize-use-equals-default)
#endif
  LeakCheckPause(const LeakCheckPause&) = delete;
  LeakCheckPause& operator=(const LeakCheckPause&) = delete;
};

}  // namespace serl
