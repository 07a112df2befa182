#include "tests/support/alloc_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::uint64_t> g_allocations{0};
std::atomic<syncarm::test::AllocationObserver> g_observer{nullptr};
void countOne() noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (const syncarm::test::AllocationObserver f = g_observer.load(std::memory_order_acquire))
    f();
}
}  // namespace

namespace syncarm::test {
void setAllocationObserver(AllocationObserver f) noexcept {
  g_observer.store(f, std::memory_order_release);
}

std::uint64_t allocationCount() noexcept {
  return g_allocations.load(std::memory_order_relaxed);
}

bool allocCounterIsLive() noexcept {
  // Through volatile pointers, so the compiler cannot pair and drop the calls.
  void* (*volatile doMalloc)(std::size_t) = std::malloc;
  void (*volatile doFree)(void*) = std::free;
  const std::uint64_t before = allocationCount();
  void* p = doMalloc(24);
  const bool mallocSeen = allocationCount() > before;
  doFree(p);
  const std::uint64_t mid = allocationCount();
  auto* q = new (std::nothrow) std::atomic<std::uint64_t>(1);
  const bool newSeen = allocationCount() > mid && q != nullptr;
  delete q;
  return mallocSeen && newSeen;
}
}  // namespace syncarm::test

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SYNCARM_SANITIZER_HEAP 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SYNCARM_SANITIZER_HEAP 1
#endif
#endif

#if defined(SYNCARM_SANITIZER_HEAP)
// The sanitizer runtime calls this hook for every malloc-family call and for
// its own operator new; it is installed before main.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*onMalloc)(const volatile void*,
                                                                          std::size_t),
                                                         void (*onFree)(const volatile void*));

namespace {
void onMalloc(const volatile void*, std::size_t) {
  countOne();
}
void onFree(const volatile void*) {}
[[gnu::constructor]] void installHooks() {
  if (__sanitizer_install_malloc_and_free_hooks(onMalloc, onFree) == 0) std::abort();
}
}  // namespace
#else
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
void free(void* p) {
  __libc_free(p);
}
}

void* operator new(std::size_t n) {
  countOne();
  void* p = __libc_malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n) {
  return ::operator new(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  countOne();
  return __libc_malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept {
  return ::operator new(n, t);
}
void* operator new(std::size_t n, std::align_val_t a) {
  countOne();
  void* p = __libc_memalign(static_cast<std::size_t>(a), n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return ::operator new(n, a);
}
void operator delete(void* p) noexcept {
  __libc_free(p);
}
void operator delete[](void* p) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  __libc_free(p);
}
#endif
