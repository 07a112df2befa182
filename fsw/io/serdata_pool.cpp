#include "fsw/io/serdata_pool.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsrt/mh3.h>

#include <algorithm>
#include <cstring>

#include "fsw/io/dds_warmup.hpp"
#include "fsw/io/io_events.hpp"

namespace syncarm::io {

IoStatus SerdataPool::prepareSlots(dds_entity_t participant, dds_entity_t topic,
                                   const void* probe, void* const* slots, std::uint32_t n,
                                   std::size_t slotBytes, nn_freelistM* mags,
                                   std::uint32_t magCount, exec::EventSink* events) noexcept {
  m_events = events;
  m_slotBytes = slotBytes;
  m_slots = n;
  m_bound = false;
  if (n == 0 || slotBytes <= offsetof(ddsi_serdata_default, data) ||
      !freelistInit(m_pool.freelist, slots, n, mags, magCount,
                    offsetof(ddsi_serdata_default, next))) {
    return IoStatus::kBadConfig;
  }
  ddsi_serdata* ref = nullptr;
  if (const IoStatus s = sampleOf(participant, topic, probe, &ref, events); s != IoStatus::kOk)
    return s;
  const IoStatus s = bind(ref, probe);
  ddsi_serdata_unref(ref);
  return s;
}

IoStatus SerdataPool::bind(const ddsi_serdata* ref, const void* probe) noexcept {
  if (ref->ops != &ddsi_serdata_ops_cdr) return IoStatus::kBadConfig;  // not XCDR1 keyed
  const auto* tp = reinterpret_cast<const ddsi_sertype_default*>(ref->type);
  const auto* r = reinterpret_cast<const ddsi_serdata_default*>(ref);
  if ((tp->type.flagset & DDS_TOPIC_FIXED_KEY_XCDR2) == 0 || r->key.buftype != KEYBUFTYPE_STATIC ||
      r->pos > m_slotBytes - offsetof(ddsi_serdata_default, data)) {
    return IoStatus::kBadConfig;
  }
  m_type = ref->type;
  m_identifier = r->hdr.identifier;
  m_bound = true;
  // The probe serialized by us must be the probe serialized by Cyclone.
  ddsi_serdata* mine = make(probe);
  if (mine == nullptr) return IoStatus::kBadConfig;
  const auto* m = reinterpret_cast<const ddsi_serdata_default*>(mine);
  const bool same = m->pos == r->pos && m->hdr.identifier == r->hdr.identifier &&
                    m->hdr.options == r->hdr.options && m->key.keysize == r->key.keysize &&
                    mine->hash == ref->hash && std::memcmp(m->data, r->data, r->pos) == 0 &&
                    std::memcmp(m->key.u.stbuf, r->key.u.stbuf, r->key.keysize) == 0;
  ddsi_serdata_unref(mine);  // back to our freelist through Cyclone's own free
  if (!same) m_bound = false;
  return same ? IoStatus::kOk : IoStatus::kBadConfig;
}

// What serdata_default_from_sample_cdr does (ddsi_serdata_default.c 0.10),
// in a slot of ours.
bool SerdataPool::fill(ddsi_serdata_default* d, const void* sample) noexcept {
  ddsi_serdata_init(&d->c, m_type, SDK_DATA);  // Cyclone's ops: the type's
  d->pos = 0;
  d->size = static_cast<std::uint32_t>(m_slotBytes - offsetof(ddsi_serdata_default, data));
#ifndef DDS_NDEBUG
  d->fixed = false;
#endif
  d->serpool = &m_pool;
  d->next = nullptr;
  d->hdr.identifier = m_identifier;
  d->hdr.options = 0;
  d->key.buftype = KEYBUFTYPE_STATIC;  // never DYNALLOC: Cyclone's free would free it
  d->key.keysize = 0;
  const auto* tp = reinterpret_cast<const ddsi_sertype_default*>(m_type);
  // The slot holds the whole body (a fixed-size type, measured at prepare),
  // so the stream never has to grow (which would realloc the slot).
  dds_ostream_t os;
  dds_ostream_from_serdata_default(&os, d);
  if (!dds_stream_write_sample(&os, sample, tp)) return false;
  dds_ostream_add_to_serdata_default(&os, &d);
  // `size` is the capacity for appends (none after this) and, in Cyclone's
  // free, the pool-or-free test (free above kCyclonePoolMaxBody: fatal for a
  // slot). Reads go by `pos` (to_ser) or are not bounded by `size` (0.10's
  // dds_stream_read trusts data it normalized), so it is capped there.
  d->size = std::min(d->pos, kCyclonePoolMaxBody);
  // The key, as gen_serdata_key does for a fixed key: XCDR2, in the header.
  dds_ostream_t ks;
  ks.m_buffer = d->key.u.stbuf;
  ks.m_size = DDS_FIXED_KEY_MAX_SIZE;
  ks.m_index = 0;
  ks.m_xcdr_version = CDR_ENC_VERSION_2;
  dds_stream_write_key(&ks, static_cast<const char*>(sample), tp);
  d->key.buftype = KEYBUFTYPE_STATIC;
  d->key.keysize = ks.m_index & SERDATA_DEFAULT_KEYSIZE_MASK;
  d->c.hash = ddsrt_mh3(d->key.u.stbuf, d->key.keysize, m_type->serdata_basehash);
  return true;
}

ddsi_serdata* SerdataPool::make(const void* sample) noexcept {
  if (!m_bound) return nullptr;
  auto* d = static_cast<ddsi_serdata_default*>(freelistPop(m_pool.freelist));
  if (d == nullptr) {
    if (m_events != nullptr)
      m_events->report(events::kSerdataPoolExhausted, exec::Severity::kWarningHi,
                       static_cast<std::int32_t>(m_slots), 0);
    return nullptr;
  }
  if (!fill(d, sample)) {
    d->size = 0;
    ddsi_serdata_unref(&d->c);  // back to the pool
    return nullptr;
  }
  return &d->c;
}

}  // namespace syncarm::io
