#include "fsw/tables/table_service.hpp"

#include <sodium.h>

#include <cstring>

#include "fsw/nn/crc32c.hpp"

namespace syncarm::tables {

TableStatus TableService::configure(const Config& config) noexcept {
  m_configured = false;
  if (config.keys.count == 0 || config.keys.count > nn::TrustedKeys::kCapacity) {
    return TableStatus::kNotConfigured;
  }
  if (!m_store.configure(config.persistPath) || sodium_init() < 0)
    return TableStatus::kNotConfigured;
  m_config = config;
  m_configured = true;
  return TableStatus::kOk;
}

TableStatus TableService::boot() noexcept {
  if (!m_configured) return TableStatus::kNotConfigured;
  m_uploading = false;
  m_swapPending = false;
  m_previousValid = false;
  m_received = 0;
  Slot& slot = m_slots[m_active];
  slot.valid = false;
  std::size_t size = 0;
  const StoreStatus st = m_store.load(slot.bytes.data(), slot.bytes.size(), size);
  TableStatus s = TableStatus::kOk;
  nn::ImageLayout layout;
  if (st == StoreStatus::kMissing) {
    s = TableStatus::kNoImage;
  } else if (st == StoreStatus::kTooLarge) {
    s = TableStatus::kImageSizeMismatch;
  } else if (st != StoreStatus::kOk) {
    s = TableStatus::kStoreError;
  } else {
    s = fromImageStatus(nn::verifyImage(slot.bytes.data(), size, m_config.keys, layout));
  }
  if (s != TableStatus::kOk) {
    ++m_counts[static_cast<std::size_t>(s)];
    emit(EventId::kBootHold, EventSeverity::kWarningHi, static_cast<std::uint32_t>(s), 0);
    return s;
  }
  nn::loadModel(slot.bytes.data(), layout, slot.model);
  slot.size = static_cast<std::uint32_t>(size);
  slot.valid = true;
  emit(EventId::kBootLoaded, EventSeverity::kInfo, layout.imageVersion, 0);
  return TableStatus::kOk;
}

TableStatus TableService::beginUpload(std::uint32_t size) noexcept {
  if (!m_configured) return TableStatus::kNotConfigured;
  if (m_swapPending) return reject(TableStatus::kSwapPending, EventId::kUploadRejected, size);
  if (size == 0 || size > nn::kMaxImageSize) {
    return reject(TableStatus::kBadUploadSize, EventId::kUploadRejected, size);
  }
  standby().valid = false;
  standby().size = 0;
  m_previousValid = false;
  m_uploading = true;
  m_uploadSize = size;
  m_received = 0;
  return TableStatus::kOk;
}

TableStatus TableService::writeChunk(std::uint32_t offset, const std::uint8_t* data,
                                     std::uint32_t length, std::uint32_t crc) noexcept {
  if (!m_configured) return TableStatus::kNotConfigured;
  const EventId ev = EventId::kChunkRejected;
  if (!m_uploading) return reject(TableStatus::kNoUpload, ev, offset);
  if (length == 0 || length > kMaxChunkSize || data == nullptr) {
    return reject(TableStatus::kChunkBadLength, ev, offset);
  }
  // 64-bit sum: offset + length cannot wrap.
  if (std::uint64_t{offset} + length > m_uploadSize)
    return reject(TableStatus::kChunkPastEnd, ev, offset);
  if (offset < m_received) return reject(TableStatus::kChunkOverlap, ev, offset);
  if (offset > m_received) return reject(TableStatus::kChunkOutOfOrder, ev, offset);
  if (nn::crc32c(data, length) != crc) return reject(TableStatus::kChunkBadCrc, ev, offset);
  std::memcpy(standby().bytes.data() + offset, data, length);
  m_received += length;
  return TableStatus::kOk;
}

TableStatus TableService::commit() noexcept {
  if (!m_configured) return TableStatus::kNotConfigured;
  const EventId ev = EventId::kCommitRejected;
  if (m_swapPending) return reject(TableStatus::kSwapPending, ev, 0);
  if (!m_uploading) return reject(TableStatus::kNoUpload, ev, 0);
  if (m_received != m_uploadSize) return reject(TableStatus::kIncomplete, ev, 0);
  Slot& slot = standby();
  nn::ImageLayout layout;
  const TableStatus s =
      fromImageStatus(nn::verifyImage(slot.bytes.data(), m_uploadSize, m_config.keys, layout));
  if (s != TableStatus::kOk) return reject(s, ev, 0);
  if (layout.imageVersion <= activeVersion()) {
    return reject(TableStatus::kOlderVersion, ev, layout.imageVersion);
  }
  nn::loadModel(slot.bytes.data(), layout, slot.model);
  slot.size = m_uploadSize;
  slot.valid = true;
  m_uploading = false;
  m_swapPending = true;
  emit(EventId::kCommitAccepted, EventSeverity::kInfo, layout.imageVersion, activeVersion());
  persist(slot);
  return TableStatus::kOk;
}

TableStatus TableService::rollback() noexcept {
  if (!m_configured) return TableStatus::kNotConfigured;
  if (m_swapPending) return reject(TableStatus::kSwapPending, EventId::kRollbackRejected, 0);
  if (!m_previousValid || !standby().valid) {
    return reject(TableStatus::kNoPrevious, EventId::kRollbackRejected, 0);
  }
  m_uploading = false;
  m_swapPending = true;
  emit(EventId::kRollbackRequested, EventSeverity::kInfo, standby().model.imageVersion,
       activeVersion());
  persist(standby());
  return TableStatus::kOk;
}

void TableService::onGuidanceRelease() noexcept {
  if (!m_swapPending) return;
  const std::uint32_t before = activeVersion();
  m_previousValid = m_slots[m_active].valid;
  m_active = 1 - m_active;
  m_swapPending = false;
  emit(EventId::kSwapped, EventSeverity::kInfo, activeVersion(), before);
}

const nn::MlpModel* TableService::activeModel() const noexcept {
  const Slot& slot = m_slots[m_active];
  return slot.valid ? &slot.model : nullptr;
}

std::uint32_t TableService::activeVersion() const noexcept {
  const Slot& slot = m_slots[m_active];
  return slot.valid ? slot.model.imageVersion : 0;
}

std::uint32_t TableService::count(TableStatus s) const noexcept {
  const auto i = static_cast<std::size_t>(s);
  return i < m_counts.size() ? m_counts[i] : 0;
}

TableStatus TableService::reject(TableStatus s, EventId id, std::uint32_t arg1) noexcept {
  std::uint32_t& n = m_counts[static_cast<std::size_t>(s)];
  ++n;
  // Throttle: a flood of bad chunks must not flood the event log.
  if (n <= kEventThrottleBurst || n % kEventThrottlePeriod == 0) {
    emit(id, EventSeverity::kWarningLo, static_cast<std::uint32_t>(s), arg1);
  }
  return s;
}

void TableService::emit(EventId id, EventSeverity sev, std::uint32_t arg0,
                        std::uint32_t arg1) noexcept {
  if (m_config.events != nullptr) m_config.events->report(Event{id, sev, arg0, arg1});
}

void TableService::persist(const Slot& slot) noexcept {
  if (m_store.save(slot.bytes.data(), slot.size) != StoreStatus::kOk) {
    // The image in RAM is good and stays armed; only the boot copy is stale.
    emit(EventId::kPersistFailed, EventSeverity::kWarningHi,
         static_cast<std::uint32_t>(m_store.lastErrno()), slot.model.imageVersion);
  }
}

}  // namespace syncarm::tables
