#include "fsw/io/cyclone_freelist.hpp"

#include <cstdint>

namespace syncarm::io {

bool freelistInit(nn_freelist& fl, void* const* elements, std::uint32_t n, nn_freelistM* mags,
                  std::uint32_t magCount, std::size_t linkOffset) noexcept {
  if (magCount < freelistMagazines(n)) return false;
  ddsrt_mutex_init(&fl.lock);
  std::uint32_t m = 0;
  for (auto& in : fl.inner) {
    ddsrt_mutex_init(&in.lock);
    in.count = 0;
    in.m = &mags[m++];
  }
  ddsrt_atomic_st32(&fl.cc, 0);
  fl.mlist = nullptr;
  fl.emlist = nullptr;
  fl.count = 0;
  fl.max = UINT32_MAX - 1;  // push never refuses (it would free an element of ours)
  fl.linkoff = linkOffset;
  // Full magazines on the list (as Cyclone's push leaves them), the rest in bucket 0.
  std::uint32_t i = 0;
  for (; n - i >= NN_FREELIST_MAGSIZE; i += NN_FREELIST_MAGSIZE) {
    nn_freelistM* full = &mags[m++];
    for (std::uint32_t k = 0; k < NN_FREELIST_MAGSIZE; ++k) full->x[k] = elements[i + k];
    full->next = fl.mlist;
    fl.mlist = full;
    fl.count += NN_FREELIST_MAGSIZE;
  }
  for (; i < n; ++i) fl.inner[0].m->x[fl.inner[0].count++] = elements[i];
  for (; m < magCount; ++m) {  // spares for push
    mags[m].next = fl.emlist;
    fl.emlist = &mags[m];
  }
  return true;
}

void* freelistPop(nn_freelist& fl) noexcept {
  for (auto& in : fl.inner) {
    ddsrt_mutex_lock(&in.lock);
    if (in.count > 0) {
      void* e = in.m->x[--in.count];
      ddsrt_mutex_unlock(&in.lock);
      return e;
    }
    ddsrt_mutex_unlock(&in.lock);
  }
  // Every bucket empty: bring a full magazine from the list into bucket 0,
  // as Cyclone's pop does (bucket lock first, then the list lock).
  nn_freelist1& in = fl.inner[0];
  ddsrt_mutex_lock(&in.lock);
  void* e = nullptr;
  if (in.count > 0) {
    e = in.m->x[--in.count];  // pushed meanwhile
  } else {
    ddsrt_mutex_lock(&fl.lock);
    if (fl.mlist != nullptr) {
      in.m->next = fl.emlist;
      fl.emlist = in.m;
      in.m = static_cast<nn_freelistM*>(fl.mlist);
      fl.mlist = static_cast<nn_freelistM*>(in.m->next);
      fl.count -= NN_FREELIST_MAGSIZE;
      in.count = NN_FREELIST_MAGSIZE;
      e = in.m->x[--in.count];
    }
    ddsrt_mutex_unlock(&fl.lock);
  }
  ddsrt_mutex_unlock(&in.lock);
  return e;
}

std::uint32_t freelistCount(nn_freelist& fl) noexcept {
  std::uint32_t n = 0;
  for (auto& in : fl.inner) {
    ddsrt_mutex_lock(&in.lock);
    n += in.count;
    ddsrt_mutex_unlock(&in.lock);
  }
  ddsrt_mutex_lock(&fl.lock);
  n += fl.count;
  ddsrt_mutex_unlock(&fl.lock);
  return n;
}

}  // namespace syncarm::io
