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

// Runs LeakSanitizer's end-of-process check now, and not again at exit: for a process about
// to hand control to a library that allocates for the life of the process in threads of its own
// and never frees (OpenMPI, whose components are unloaded before LeakSanitizer could even name
// them). Nothing without AddressSanitizer.
inline void CheckLeaksNowNotAtExit() {
#ifdef SERL_UNDER_ASAN
  __lsan_do_leak_check();
#endif
}

}  // namespace serl
