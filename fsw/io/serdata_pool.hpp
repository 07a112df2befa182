#pragma once
// A fixed pool of Cyclone DDS serdata for one writer (issue 30): the flight
// writers hand Cyclone a serdata from here (dds_writecdr) instead of letting
// dds_write take one from Cyclone's heap-backed pool, so a write allocates
// nothing. A slot is a ddsi_serdata_default with Cyclone's own ops, filled
// by Cyclone's own serializer (dds_stream_write_sample: XCDR1, native =
// little-endian) for the topic's own sertype: the bytes on the wire are the
// ones dds_write sends (checked at prepare against a serdata Cyclone made).
// What differs is only where it lives: its `serpool` is ours, so when
// Cyclone drops the last reference (after the send for BEST_EFFORT, after
// the readers' ACK for RELIABLE, on whichever Cyclone thread) its own free
// puts the slot back in our freelist (cyclone_freelist.hpp) and never frees
// it. An empty pool is a status and an event, never a malloc.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata_default.h>

#include <cstddef>
#include <cstdint>

#include "fsw/exec/event_sink.hpp"
#include "fsw/io/cyclone_freelist.hpp"
#include "fsw/io/io_status.hpp"

namespace syncarm::io {

/// Cyclone returns a serdata to its pool only when its `size` is at most
/// this (MAX_SIZE_FOR_POOL in ddsi_serdata_default.c 0.10), and frees it
/// otherwise: a slot's `size` is capped there (serdata_pool.cpp, fill).
inline constexpr std::uint32_t kCyclonePoolMaxBody = 256;

/// Bytes of one slot for a fixed-size type of `sampleBytes` bytes: Cyclone's
/// serdata header, the XCDR1 body (never longer than the C struct for our
/// @final fixed-size types; prepare() measures it) and the 4-byte padding
/// DDSI asks for, rounded to 8.
constexpr std::size_t serdataSlotBytes(std::size_t sampleBytes) noexcept {
  return (offsetof(ddsi_serdata_default, data) + sampleBytes + 4 + 7) & ~std::size_t{7};
}

/// The storage of a pool of N serdata for samples of type T.
template <typename T, std::uint32_t N>
struct SerdataStorage {
  static constexpr std::size_t kSlotBytes = serdataSlotBytes(sizeof(T));
  static constexpr std::uint32_t kMagazines = freelistMagazines(N);
  alignas(8) std::byte bytes[N * kSlotBytes];
  void* slots[N];  ///< init-time list of the slots, handed to the freelist
  nn_freelistM magazines[kMagazines];
};

class SerdataPool {
 public:
  SerdataPool() = default;
  SerdataPool(const SerdataPool&) = delete;
  SerdataPool& operator=(const SerdataPool&) = delete;

  /// Binds the pool to the sertype of `topic` (a keyed topic of an
  /// idlc-generated fixed-size type) over `st`'s N slots: learns the
  /// sertype from `probe` (any valid sample) taken back as Cyclone's
  /// serdata (dds_warmup.hpp's sampleOf), and checks that a pooled serdata
  /// of `probe` equals Cyclone's byte for byte (CDR header and body, key,
  /// hash). Init time. Returns kOk, kDdsError (a DDS call failed, event
  /// kDdsCallFailed) or kBadConfig (not Cyclone's XCDR1 keyed serdata, no
  /// fixed-size key, the body longer than a slot, or the bytes differ).
  template <typename T, std::uint32_t N>
  IoStatus prepare(dds_entity_t participant, dds_entity_t topic, const T& probe,
                   SerdataStorage<T, N>& st, exec::EventSink* events) noexcept {
    for (std::uint32_t i = 0; i < N; ++i) st.slots[i] = &st.bytes[i * st.kSlotBytes];
    return prepareSlots(participant, topic, &probe, st.slots, N, st.kSlotBytes, st.magazines,
                        st.kMagazines, events);
  }

  /// Serializes `sample` into a free slot: a serdata holding one reference
  /// (dds_writecdr consumes it), or nullptr when every slot is in use (event
  /// kSerdataPoolExhausted) or the pool is not prepared. No allocation.
  /// Any thread (one at a time per pool: the writer's owner).
  ddsi_serdata* make(const void* sample) noexcept;

  /// Free slots now (Cyclone holds the others).
  std::uint32_t available() noexcept { return freelistCount(m_pool.freelist); }
  std::uint32_t slots() const noexcept { return m_slots; }

 private:
  IoStatus prepareSlots(dds_entity_t participant, dds_entity_t topic, const void* probe,
                        void* const* slots, std::uint32_t n, std::size_t slotBytes,
                        nn_freelistM* mags, std::uint32_t magCount,
                        exec::EventSink* events) noexcept;
  IoStatus bind(const ddsi_serdata* ref, const void* probe) noexcept;
  bool fill(ddsi_serdata_default* d, const void* sample) noexcept;

  serdatapool m_pool{};  ///< Cyclone's pool type: the freelist its free pushes to
  const ddsi_sertype* m_type = nullptr;
  std::uint16_t m_identifier = 0;  ///< CDR header identifier Cyclone writes (CDR_LE here)
  std::size_t m_slotBytes = 0;
  std::uint32_t m_slots = 0;
  bool m_bound = false;
  exec::EventSink* m_events = nullptr;
};

}  // namespace syncarm::io
