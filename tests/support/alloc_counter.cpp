#include "tests/support/alloc_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::uint64_t> g_allocations{0};
void countOne() noexcept { g_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

namespace syncarm::test {
std::uint64_t allocationCount() noexcept { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace syncarm::test

#if defined(__SANITIZE_ADDRESS__)
#define SYNCARM_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SYNCARM_COUNT_MALLOC 0
#endif
#endif
#ifndef SYNCARM_COUNT_MALLOC
#define SYNCARM_COUNT_MALLOC 1
#endif

namespace syncarm::test {
bool allocCounterCountsMalloc() noexcept { return SYNCARM_COUNT_MALLOC != 0; }
}  // namespace syncarm::test

#if SYNCARM_COUNT_MALLOC
// glibc exports its implementation under __libc_*; forwarding to them lets
// this executable's definitions interpose the public names.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  countOne();
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  countOne();
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  countOne();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  countOne();
  return __libc_memalign(a, n);
}
void* memalign(std::size_t a, std::size_t n) {
  countOne();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  countOne();
  void* p = __libc_memalign(a, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}
#define SYNCARM_RAW_ALLOC(n) __libc_malloc(n)
#define SYNCARM_RAW_ALIGNED(a, n) __libc_memalign(a, n)
#define SYNCARM_RAW_FREE(p) __libc_free(p)
#else
#define SYNCARM_RAW_ALLOC(n) std::malloc(n)
#define SYNCARM_RAW_ALIGNED(a, n) std::aligned_alloc(a, ((n) + (a) - 1) / (a) * (a))
#define SYNCARM_RAW_FREE(p) std::free(p)
#endif

void* operator new(std::size_t n) {
  countOne();
  void* p = SYNCARM_RAW_ALLOC(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  countOne();
  return SYNCARM_RAW_ALLOC(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return ::operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) {
  countOne();
  void* p = SYNCARM_RAW_ALIGNED(static_cast<std::size_t>(a), n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n, std::align_val_t a) { return ::operator new(n, a); }
void operator delete(void* p) noexcept { SYNCARM_RAW_FREE(p); }
void operator delete[](void* p) noexcept { SYNCARM_RAW_FREE(p); }
void operator delete(void* p, std::size_t) noexcept { SYNCARM_RAW_FREE(p); }
void operator delete[](void* p, std::size_t) noexcept { SYNCARM_RAW_FREE(p); }
void operator delete(void* p, std::align_val_t) noexcept { SYNCARM_RAW_FREE(p); }
void operator delete[](void* p, std::align_val_t) noexcept { SYNCARM_RAW_FREE(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { SYNCARM_RAW_FREE(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { SYNCARM_RAW_FREE(p); }
