#include "fsw/io/dds_warmup.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include "fsw/io/dds_endpoint.hpp"

namespace syncarm::io {

namespace {

/// A publisher or subscriber on the private partition; < 0 on error.
dds_entity_t privateScope(dds_entity_t participant, bool publisher) noexcept {
  dds_qos_t* q = dds_create_qos();
  const char* parts[] = {kInitPartition};
  dds_qset_partition(q, 1, parts);
  const dds_entity_t e = publisher ? dds_create_publisher(participant, q, nullptr)
                                   : dds_create_subscriber(participant, q, nullptr);
  dds_delete_qos(q);
  return e;
}

}  // namespace

IoStatus sampleOf(dds_entity_t participant, dds_entity_t topic, const void* sample,
                  ddsi_serdata** out, exec::EventSink* events) noexcept {
  *out = nullptr;
  const dds_entity_t pub = privateScope(participant, true);
  if (!ddsOk(pub, 40, events)) return IoStatus::kDdsError;
  const dds_entity_t sub = privateScope(participant, false);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t w = sub < 0 ? sub : dds_create_writer(pub, topic, q, nullptr);
  const dds_entity_t r = w < 0 ? w : dds_create_reader(sub, topic, q, nullptr);
  dds_delete_qos(q);
  IoStatus s = ddsOk(r, 41, events) ? IoStatus::kOk : IoStatus::kDdsError;
  // A local reader gets the sample inside dds_write (local delivery).
  if (s == IoStatus::kOk && !ddsOk(dds_write(w, sample), 42, events)) s = IoStatus::kDdsError;
  if (s == IoStatus::kOk) {
    dds_sample_info_t info;
    const dds_return_t n = dds_takecdr(r, out, 1, &info, DDS_ANY_STATE);
    if (!ddsOk(n, 43, events)) s = IoStatus::kDdsError;
    if (n != 1 && s == IoStatus::kOk) {
      (void)ddsOk(DDS_RETCODE_NO_DATA, 43, events);  // no sample: reported as the take failing
      s = IoStatus::kDdsError;
    }
  }
  (void)dds_delete(pub);  // init-time clean-up: a failure leaves an idle entity
  if (sub > 0) (void)dds_delete(sub);
  return s;
}

IoStatus reserveWhcNodes(dds_entity_t participant, dds_entity_t topic, const void* sample,
                         std::uint32_t nodes, exec::EventSink* events) noexcept {
  const dds_entity_t pub = privateScope(participant, true);
  if (!ddsOk(pub, 44, events)) return IoStatus::kDdsError;
  // TRANSIENT_LOCAL with no reader: the history keeps every sample (and its
  // node) up to the depth, where a volatile one would drop it at once.
  const auto depth = static_cast<std::int32_t>(nodes);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED,
                              DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  const dds_entity_t w = dds_create_writer(pub, topic, q, nullptr);
  dds_delete_qos(q);
  IoStatus s = ddsOk(w, 45, events) ? IoStatus::kOk : IoStatus::kDdsError;
  for (std::uint32_t i = 0; i < nodes && s == IoStatus::kOk; ++i) {
    if (!ddsOk(dds_write(w, sample), 46, events)) s = IoStatus::kDdsError;
  }
  // The unregister drops the instance's whole history: every node is
  // pushed to the freelist (none is freed), plus the unregister's own.
  if (s == IoStatus::kOk && !ddsOk(dds_unregister_instance(w, sample), 47, events))
    s = IoStatus::kDdsError;
  (void)dds_delete(pub);  // init-time clean-up, as above
  return s;
}

}  // namespace syncarm::io
