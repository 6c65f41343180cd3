#include "support/allocation_counter.h"

#include <cstddef>

#include "serl/base/sanitizers.h"

// Under AddressSanitizer (the "sanitize" and "fuzz" presets) the sanitizer owns malloc: memory
// it hands out must go back to it, so interposing the C allocator would mix two heaps. There
// the sanitizer's own allocation hook counts; elsewhere the interposed allocator does.

namespace {

thread_local bool counting = false;
thread_local std::int64_t allocations = 0;

void Note() {
  if (counting) ++allocations;
}

}  // namespace

#ifdef SERL_UNDER_ASAN

extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {

void OnMalloc(const volatile void*, std::size_t) { Note(); }
void OnFree(const volatile void*) {}

// Installed before main, so the first counter counts from its first line.
[[maybe_unused]] const int hooks_installed =
    __sanitizer_install_malloc_and_free_hooks(OnMalloc, OnFree);

}  // namespace

#else

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

extern "C" {
void* malloc(std::size_t size) {
  Note();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  Note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  Note();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  Note();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  Note();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  Note();
  *out = __libc_memalign(alignment, size);
  return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
}

#endif

namespace serl::testing {

AllocationCounter::AllocationCounter() {
  allocations = 0;
  counting = true;
}
AllocationCounter::~AllocationCounter() { counting = false; }
std::int64_t AllocationCounter::count() const { return allocations; }

}  // namespace serl::testing
