#pragma once
// Our side of a Cyclone DDS 0.10 freelist (struct nn_freelist, the
// FREELIST_DOUBLE kind its installed q_freelist.h fixes): set-up over
// magazines we own, and pop. Cyclone's own push (called by its
// serdata_default_free when it drops a serdata of a pool we own) is the
// other side; its push allocates a magazine only when none is spare, and
// fails (then frees the element) only above `max`: init() provides enough
// magazines and an unreachable max that neither ever happens. Init and
// pop are not exported by libddsc, hence these, on the same locks in the
// same order (inner bucket, then the list lock).
#include <dds/ddsi/q_freelist.h>

#include <cstddef>
#include <cstdint>

namespace syncarm::io {

/// Magazines a freelist of `elements` needs so that Cyclone's push never
/// allocates one: one per bucket, one per full magazine the list can hold,
/// and a spare.
constexpr std::uint32_t freelistMagazines(std::uint32_t elements) noexcept {
  return NN_FREELIST_NPAR + elements / NN_FREELIST_MAGSIZE + 2;
}

/// Sets up `fl` holding `elements` (pointers, `n` of them), linked through
/// the pointer at `linkOffset` in each, over `mags` magazines (at least
/// freelistMagazines(n)). Init time, no other thread using `fl`. Returns
/// false on too few magazines.
bool freelistInit(nn_freelist& fl, void* const* elements, std::uint32_t n, nn_freelistM* mags,
                  std::uint32_t magCount, std::size_t linkOffset) noexcept;

/// Takes one element, or nullptr when the list is empty. Any thread; no
/// allocation (a full magazine from the list changes place with an empty one).
void* freelistPop(nn_freelist& fl) noexcept;

/// Elements in `fl` now (takes each lock in turn: for tests and telemetry).
std::uint32_t freelistCount(nn_freelist& fl) noexcept;

}  // namespace syncarm::io
