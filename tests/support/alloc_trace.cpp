#include "tests/support/alloc_trace.hpp"

#include <dirent.h>
#include <dlfcn.h>
#include <execinfo.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#include "tests/support/alloc_counter.hpp"

namespace {

constexpr int kMaxThreads = 128;
constexpr int kMaxSites = 512;
constexpr int kFrames = 12;

enum class Origin : std::uint8_t { kIo, kAtArm, kLater };

struct ThreadSlot {
  std::atomic<long> tid{0};  ///< published last: a non-zero tid means the slot is filled
  char name[16] = {};
  Origin origin = Origin::kLater;
  std::atomic<std::uint64_t> count{0};
  std::atomic<std::uint64_t> atMark{0};  ///< count when the steady window opened
};

struct Site {
  std::atomic<std::uint64_t> count{0};
  std::atomic<std::uint64_t> atMark{0};
  int slot = -1;
  int depth = 0;
  void* pc[kFrames] = {};
};

ThreadSlot g_threads[kMaxThreads];
std::atomic<int> g_threadsUsed{0};
Site g_sites[kMaxSites];
std::atomic<int> g_sitesUsed{0};  ///< entries fully written (read without the lock)
std::atomic<std::uint64_t> g_dropped{0};
std::atomic_flag g_siteLock = ATOMIC_FLAG_INIT;
bool g_probeMalloc = false, g_probeNew = false;
std::atomic<bool> g_marked{false};

thread_local int t_slot = -1;
thread_local bool t_inside = false;  ///< the tracer itself is running on this thread

int claimSlot(long tid, Origin origin, const char* name) noexcept {
  const int i = g_threadsUsed.fetch_add(1, std::memory_order_relaxed);
  if (i >= kMaxThreads) return -1;
  ThreadSlot& s = g_threads[i];
  std::snprintf(s.name, sizeof s.name, "%s", name);
  s.origin = origin;
  s.tid.store(tid, std::memory_order_release);
  return i;
}

int slotOfThisThread() noexcept {
  if (t_slot >= 0) return t_slot;
  const long tid = syscall(SYS_gettid);
  const int used = std::min(g_threadsUsed.load(std::memory_order_acquire), kMaxThreads);
  for (int i = 0; i < used; ++i) {
    if (g_threads[i].tid.load(std::memory_order_acquire) == tid) return t_slot = i;
  }
  char name[16] = {};
  (void)prctl(PR_GET_NAME, name, 0, 0, 0);
  return t_slot = claimSlot(tid, Origin::kLater, name);
}

bool sameStack(const Site& s, int slot, void* const* pc, int depth) noexcept {
  if (s.slot != slot || s.depth != depth) return false;
  for (int i = 0; i < depth; ++i)
    if (s.pc[i] != pc[i]) return false;
  return true;
}

void recordSite(int slot) noexcept {
  void* pc[kFrames];
  const int depth = backtrace(pc, kFrames);
  const int used = g_sitesUsed.load(std::memory_order_acquire);
  for (int i = 0; i < used; ++i) {
    if (sameStack(g_sites[i], slot, pc, depth)) {
      g_sites[i].count.fetch_add(1, std::memory_order_relaxed);
      return;
    }
  }
  while (g_siteLock.test_and_set(std::memory_order_acquire)) {
  }
  const int now = g_sitesUsed.load(std::memory_order_relaxed);
  int i = used;
  for (; i < now && !sameStack(g_sites[i], slot, pc, depth); ++i) {
  }
  if (i < now) {
    g_sites[i].count.fetch_add(1, std::memory_order_relaxed);
  } else if (now < kMaxSites) {
    Site& s = g_sites[now];
    s.slot = slot;
    s.depth = depth;
    for (int k = 0; k < depth; ++k) s.pc[k] = pc[k];
    s.count.store(1, std::memory_order_relaxed);
    g_sitesUsed.store(now + 1, std::memory_order_release);
  } else {
    g_dropped.fetch_add(1, std::memory_order_relaxed);
  }
  g_siteLock.clear(std::memory_order_release);
}

void onAllocation() noexcept {
  const int slot = slotOfThisThread();
  if (slot < 0) return;  // more threads than slots: the report's count of threads says so
  g_threads[slot].count.fetch_add(1, std::memory_order_relaxed);
  if (t_inside) return;  // backtrace() of the tracer itself
  t_inside = true;
  recordSite(slot);
  t_inside = false;
}

/// Lists the threads alive now (the caller is the I/O thread). Allocates:
/// called before the observer is installed.
void listThreads() noexcept {
  const long self = syscall(SYS_gettid);
  t_slot = claimSlot(self, Origin::kIo, "");
  (void)prctl(PR_GET_NAME, g_threads[t_slot].name, 0, 0, 0);
  DIR* d = opendir("/proc/self/task");
  if (d == nullptr) return;
  while (const dirent* e = readdir(d)) {
    const long tid = std::strtol(e->d_name, nullptr, 10);
    if (tid <= 0 || tid == self) continue;
    char path[64], name[16] = {};
    std::snprintf(path, sizeof path, "/proc/self/task/%ld/comm", tid);
    if (std::FILE* f = std::fopen(path, "r")) {
      if (std::fgets(name, sizeof name, f) != nullptr) name[std::strcspn(name, "\n")] = '\0';
      std::fclose(f);
    }
    (void)claimSlot(tid, Origin::kAtArm, name);
  }
  closedir(d);
}

/// "module+0xoff [symbol+0xoff]" of a return address.
void describeFrame(void* pc, char* out, std::size_t n) noexcept {
  Dl_info info{};
  if (dladdr(pc, &info) == 0 || info.dli_fname == nullptr) {
    std::snprintf(out, n, "%p", pc);
    return;
  }
  const char* mod = std::strrchr(info.dli_fname, '/');
  mod = mod != nullptr ? mod + 1 : info.dli_fname;
  const auto off = reinterpret_cast<std::uintptr_t>(pc) - reinterpret_cast<std::uintptr_t>(info.dli_fbase);
  if (info.dli_sname != nullptr) {
    const auto soff = reinterpret_cast<std::uintptr_t>(pc) - reinterpret_cast<std::uintptr_t>(info.dli_saddr);
    std::snprintf(out, n, "%s+0x%zx[%s+0x%zx]", mod, static_cast<std::size_t>(off), info.dli_sname,
                  static_cast<std::size_t>(soff));
  } else {
    std::snprintf(out, n, "%s+0x%zx", mod, static_cast<std::size_t>(off));
  }
}

/// Whether `pc` lies in an allocation entry point (malloc, operator new, ...).
bool isAllocatorFrame(void* pc) noexcept {
  Dl_info info{};
  if (dladdr(pc, &info) == 0 || info.dli_sname == nullptr) return false;
  static const char* const kEntries[] = {
      "malloc", "calloc", "realloc", "aligned_alloc", "memalign", "posix_memalign",
      "_Znwm", "_Znam", "_ZnwmRKSt9nothrow_t", "_ZnamRKSt9nothrow_t", "_ZnwmSt11align_val_t",
      "_ZnamSt11align_val_t"};
  for (const char* e : kEntries)
    if (std::strcmp(info.dli_sname, e) == 0) return true;
  return false;
}

/// The first frame of the allocation's caller: after the last allocator
/// entry point among the innermost frames (the tracer's own come first).
int firstCallerFrame(const Site& s) noexcept {
  int first = 0;
  for (int k = 0; k < s.depth && k < 8; ++k)
    if (isAllocatorFrame(s.pc[k])) first = k + 1;
  return first;
}

const char* originName(Origin o) noexcept {
  return o == Origin::kIo ? "io" : o == Origin::kAtArm ? "at-arm" : "later";
}

/// SIGUSR1: opens the steady window. Async-signal-safe: atomic loads and
/// stores only. A site created after the mark starts at 0 (its atMark).
void onMark(int) {
  const int threads = std::min(g_threadsUsed.load(), kMaxThreads);
  for (int i = 0; i < threads; ++i) g_threads[i].atMark.store(g_threads[i].count.load());
  const int sites = g_sitesUsed.load();
  for (int i = 0; i < sites; ++i) g_sites[i].atMark.store(g_sites[i].count.load());
  g_marked.store(true);
}

void printSite(const char* kind, std::uint64_t count, const Site& s) noexcept {
  std::fprintf(stderr, "syncarm-alloc: %s %llu %ld", kind, static_cast<unsigned long long>(count),
               g_threads[s.slot].tid.load());
  int k = firstCallerFrame(s);
  for (const char* sep = " "; k < s.depth; ++k, sep = " <- ") {
    char frame[256];
    describeFrame(s.pc[k], frame, sizeof frame);
    std::fprintf(stderr, "%s%s", sep, frame);
  }
  std::fprintf(stderr, "\n");
}

}  // namespace

extern "C" void syncarm_alloc_trace_arm() noexcept {
  void* warm[2];
  (void)backtrace(warm, 2);  // loads the unwinder now (its first use allocates)
  listThreads();
  syncarm::test::setAllocationObserver(&onAllocation);
  struct sigaction sa {};
  sa.sa_handler = &onMark;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  (void)sigaction(SIGUSR1, &sa, nullptr);
  // The probe: both kinds are seen on this thread, or the counter is blind.
  void* (*volatile doMalloc)(std::size_t) = std::malloc;
  void (*volatile doFree)(void*) = std::free;
  ThreadSlot& io = g_threads[t_slot];
  const std::uint64_t c0 = io.count.load();
  void* p = doMalloc(24);
  g_probeMalloc = io.count.load() == c0 + 1;
  doFree(p);
  auto* q = new (std::nothrow) std::atomic<int>(1);
  g_probeNew = io.count.load() == c0 + 2 && q != nullptr;
  delete q;
  // Forget the probe: the flight loop starts from zero.
  while (g_siteLock.test_and_set(std::memory_order_acquire)) {
  }
  io.count.store(0);
  int keep = 0;  // the probe's stacks are the I/O thread's first sites
  const int used = g_sitesUsed.load();
  for (int i = 0; i < used; ++i) {
    if (g_sites[i].slot == t_slot) continue;
    if (keep != i) {
      g_sites[keep].slot = g_sites[i].slot;
      g_sites[keep].depth = g_sites[i].depth;
      std::memcpy(g_sites[keep].pc, g_sites[i].pc, sizeof g_sites[i].pc);
      g_sites[keep].count.store(g_sites[i].count.load());
    }
    ++keep;
  }
  g_sitesUsed.store(keep);
  g_siteLock.clear(std::memory_order_release);
}

extern "C" void syncarm_alloc_trace_report() noexcept {
  syncarm::test::setAllocationObserver(nullptr);
  std::fprintf(stderr, "syncarm-alloc: probe malloc=%d new=%d\n", g_probeMalloc ? 1 : 0,
               g_probeNew ? 1 : 0);
  const int threads = std::min(g_threadsUsed.load(), kMaxThreads);
  for (int i = 0; i < threads; ++i) {
    ThreadSlot& t = g_threads[i];
    // The name now: a thread listed at arm may have named itself since.
    char path[64];
    std::snprintf(path, sizeof path, "/proc/self/task/%ld/comm", t.tid.load());
    if (std::FILE* f = std::fopen(path, "r")) {
      char name[16] = {};
      if (std::fgets(name, sizeof name, f) != nullptr) {
        name[std::strcspn(name, "\n")] = '\0';
        std::snprintf(t.name, sizeof t.name, "%s", name);
      }
      std::fclose(f);
    }
    std::fprintf(stderr, "syncarm-alloc: thread %ld %s %s %llu\n", t.tid.load(),
                 t.name[0] != '\0' ? t.name : "?", originName(t.origin),
                 static_cast<unsigned long long>(t.count.load()));
  }
  if (g_threadsUsed.load() > kMaxThreads)
    std::fprintf(stderr, "syncarm-alloc: threads beyond the table: %d\n",
                 g_threadsUsed.load() - kMaxThreads);
  const int sites = g_sitesUsed.load();
  for (int i = 0; i < sites; ++i) printSite("site", g_sites[i].count.load(), g_sites[i]);
  if (g_marked.load()) {  // the steady window: from the mark to now
    std::fprintf(stderr, "syncarm-alloc: marked\n");
    for (int i = 0; i < threads; ++i)
      std::fprintf(stderr, "syncarm-alloc: steady-thread %ld %llu\n", g_threads[i].tid.load(),
                   static_cast<unsigned long long>(g_threads[i].count.load() -
                                                   g_threads[i].atMark.load()));
    for (int i = 0; i < sites; ++i) {
      const std::uint64_t n = g_sites[i].count.load() - g_sites[i].atMark.load();
      if (n != 0) printSite("steady-site", n, g_sites[i]);
    }
  }
  std::fprintf(stderr, "syncarm-alloc: sites %d dropped %llu\nsyncarm-alloc: end\n", sites,
               static_cast<unsigned long long>(g_dropped.load()));
}
