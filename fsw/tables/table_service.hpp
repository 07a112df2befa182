#pragma once
// The policy-image table service (SPEC §9): two slots in static storage,
// chunked upload into the standby slot, commit (full verification), swap at
// the next guidance release, rollback, persistence of the last good image
// and boot from it.
//
// Thread context: one thread (the executive) calls every member; commands
// (beginUpload/writeChunk/commit/rollback/boot) are not real-time, while
// onGuidanceRelease() and activeModel() are O(1) and real-time safe. Nothing
// allocates after configure(). A TableService is ~3.6 MB: give it static
// storage.

#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/nn/mlp.hpp"
#include "fsw/nn/policy_image.hpp"
#include "fsw/tables/events.hpp"
#include "fsw/tables/image_store.hpp"
#include "fsw/tables/tables_config.hpp"

namespace syncarm::tables {

/// Every outcome of a table-service call (STYLE §8); the image reasons map
/// one to one from nn::ImageStatus.
enum class [[nodiscard]] TableStatus : std::uint8_t{
    kOk = 0,          kNotConfigured,
    kSwapPending,      ///< a committed or rollback swap awaits the guidance release
    kBadUploadSize,    ///< beginUpload size 0 or above nn::kMaxImageSize
    kNoUpload,         ///< chunk or commit without beginUpload
    kChunkBadLength,   ///< chunk length 0 or above kMaxChunkSize
    kChunkPastEnd,     ///< offset + length beyond the announced size
    kChunkOverlap,     ///< offset below the bytes already received
    kChunkOutOfOrder,  ///< offset above the bytes received (a gap)
    kChunkBadCrc,      ///< CRC-32C of the chunk data does not match
    kIncomplete,       ///< commit before every byte arrived
    kOlderVersion,     ///< image version not greater than the active one
    kNoPrevious,       ///< rollback with no previous image kept
    kNoImage,          ///< boot: no persisted image
    kStoreError,       ///< boot: the persisted image could not be read
    kImageTruncated,  kImageBadMagic,      kImageBadFormatVersion,
    kImageBadHeader,  kImageSizeMismatch,  kImageBadCrc,
    kImageUnknownKey, kImageBadSignature,  kImageBadDims,
    kImageWrongShape, kImageBadActivation, kImageBadActionScale,
    kImageBadValue,   kImageBadVersion,
    kCount_,  ///< number of statuses (not a status)
};

/// The TableStatus for an image rejection (kOk for kOk).
TableStatus fromImageStatus(nn::ImageStatus s) noexcept;
/// Short stable name, for ground printouts.
const char* toString(TableStatus s) noexcept;

class TableService {
 public:
  struct Config {
    nn::TrustedKeys keys;               ///< trusted signing keys (build- or init-time)
    const char* persistPath = nullptr;  ///< last good image file (copied)
    EventSink* events = nullptr;        ///< must outlive the service
  };

  /// Init: stores the config, runs sodium_init. Returns kOk, or
  /// kNotConfigured (empty or oversize key set, path missing or longer than
  /// kPathCapacity - 5, sodium_init failed); then every other call answers
  /// kNotConfigured.
  TableStatus configure(const Config& config) noexcept;

  /// Start-up only: forgets any upload, armed swap or previous image, then
  /// loads and verifies the persisted image into the active slot (no
  /// version rule). kOk (kBootLoaded event): a policy is active. Otherwise no
  /// policy, guidance holds (HOLD, joint-rate command 0), kBootHold event:
  /// kNoImage (no file), kStoreError (read failed), kImageSizeMismatch (file
  /// over capacity), or any kImage* status. kNotConfigured.
  TableStatus boot() noexcept;

  /// Starts an upload of `size` bytes into the standby slot, discarding what
  /// it held (so rollback then has no previous image). kOk, kBadUploadSize
  /// (0 or > nn::kMaxImageSize), kSwapPending, kNotConfigured.
  TableStatus beginUpload(std::uint32_t size) noexcept;
  /// One chunk: bytes [offset, offset + length) of the image, in order, with
  /// the CRC-32C of those bytes. A rejected chunk changes nothing. kOk,
  /// kNoUpload, kChunkBadLength, kChunkPastEnd, kChunkOverlap,
  /// kChunkOutOfOrder, kChunkBadCrc (checked in that order), kNotConfigured.
  TableStatus writeChunk(std::uint32_t offset, const std::uint8_t* data, std::uint32_t length,
                         std::uint32_t crc) noexcept;
  /// Verifies the standby image (size, CRC, key, signature, structure, dims,
  /// version > active), packs it, persists it, and arms the swap. kOk,
  /// kSwapPending, kNoUpload, kIncomplete, any kImage* status (from
  /// nn::verifyImage), kOlderVersion, kNotConfigured. Not real-time: for the
  /// default image ~4 ms CPU to verify, ~0.4 ms to pack (bench_nn), + fsync.
  TableStatus commit() noexcept;
  /// Arms a swap back to the image that was active before the last swap and
  /// persists it. kOk, kSwapPending, kNoPrevious, kNotConfigured.
  TableStatus rollback() noexcept;
  /// The guidance rate group's release: performs an armed swap. Real-time.
  void onGuidanceRelease() noexcept;

  /// The active policy, or nullptr (HOLD). Valid until the next release.
  const nn::MlpModel* activeModel() const noexcept;
  /// Image version of the active policy (0: none).
  std::uint32_t activeVersion() const noexcept;
  bool swapPending() const noexcept { return m_swapPending; }
  std::uint32_t bytesReceived() const noexcept { return m_received; }
  /// Rejections and failures per status, never throttled.
  std::uint32_t count(TableStatus s) const noexcept;

 private:
  struct Slot {
    alignas(64) std::array<std::uint8_t, nn::kMaxImageSize> bytes{};
    std::uint32_t size = 0;
    bool valid = false;  ///< bytes verified and model packed
    nn::MlpModel model;
  };

  Slot& standby() noexcept { return m_slots[1 - m_active]; }
  TableStatus reject(TableStatus s, EventId id, std::uint32_t arg1) noexcept;
  void emit(EventId id, EventSeverity sev, std::uint32_t arg0, std::uint32_t arg1) noexcept;
  void persist(const Slot& slot) noexcept;

  Config m_config{};
  bool m_configured = false;
  std::array<Slot, kSlotCount> m_slots{};
  std::size_t m_active = 0;  ///< index of the active slot (meaningful if valid)
  bool m_uploading = false;
  std::uint32_t m_uploadSize = 0;
  std::uint32_t m_received = 0;
  bool m_swapPending = false;
  bool m_previousValid = false;  ///< standby holds the image active before the last swap
  ImageStore m_store;
  std::array<std::uint32_t, static_cast<std::size_t>(TableStatus::kCount_)> m_counts{};
};

}  // namespace syncarm::tables
