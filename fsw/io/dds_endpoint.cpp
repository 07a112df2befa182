#include "fsw/io/dds_endpoint.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>

#include "fsw/exec/rt_thread.hpp"
#include "fsw/io/io_config.hpp"

namespace syncarm::io {

const char* toString(IoStatus s) noexcept {
  switch (s) {
    case IoStatus::kOk:
      return "kOk";
    case IoStatus::kTimeout:
      return "kTimeout";
    case IoStatus::kDdsError:
      return "kDdsError";
    case IoStatus::kBadConfig:
      return "kBadConfig";
    case IoStatus::kNotPrepared:
      return "kNotPrepared";
    case IoStatus::kPoolExhausted:
      return "kPoolExhausted";
  }
  return "unknown";
}

bool ddsOk(dds_return_t rc, int site, exec::EventSink* events) noexcept {
  if (rc >= 0) return true;
  if (events != nullptr)
    events->report(events::kDdsCallFailed, exec::Severity::kWarningHi, site, rc);
  return false;
}

DdsDomain::~DdsDomain() {
  // Deleting the participant deletes every entity under it.
  if (m_participant > 0)
    (void)dds_delete(m_participant);  // teardown: nothing left to do on failure
}

IoStatus DdsDomain::prepare(std::uint32_t domainId, exec::EventSink* events) noexcept {
  m_events = events;
  if (domainId > kMaxDomainId) return IoStatus::kBadConfig;
  // The launcher's config (CYCLONEDDS_URI) with our receive-buffer sizing
  // after it (io_config.hpp, kDdsSizingXml). A domain this process already
  // created keeps its config (PRECONDITION_NOT_MET): a second DdsDomain joins it.
  const char* uri = std::getenv("CYCLONEDDS_URI");
  std::array<char, 4096> cfg{};
  const int n = std::snprintf(cfg.data(), cfg.size(), "%s%s%s", uri != nullptr ? uri : "",
                              uri != nullptr && uri[0] != '\0' ? "," : "", kDdsSizingXml);
  if (n < 0 || static_cast<std::size_t>(n) >= cfg.size()) return IoStatus::kBadConfig;
  const dds_entity_t dom = dds_create_domain(static_cast<dds_domainid_t>(domainId), cfg.data());
  if (dom < 0 && dom != DDS_RETCODE_PRECONDITION_NOT_MET) {
    (void)ddsOk(dom, 9, events);
    return IoStatus::kDdsError;
  }
  m_participant = dds_create_participant(static_cast<dds_domainid_t>(domainId), nullptr, nullptr);
  if (!ddsOk(m_participant, 1, events)) return IoStatus::kDdsError;
  m_waitset = dds_create_waitset(m_participant);
  if (!ddsOk(m_waitset, 2, events)) return IoStatus::kDdsError;
  return IoStatus::kOk;
}

dds_entity_t DdsDomain::topic(const dds_topic_descriptor_t* desc, const char* name) noexcept {
  const dds_entity_t t = dds_create_topic(m_participant, desc, name, nullptr, nullptr);
  (void)ddsOk(t, 3, m_events);  // the caller checks the entity
  return t;
}

namespace {

/// The ICD's QoS for a profile; the caller deletes it.
dds_qos_t* makeQos(QosProfile p) noexcept {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  switch (p) {
    case QosProfile::kStream:
      dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      break;
    case QosProfile::kCommand:
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, kCommandDepth);
      break;
    case QosProfile::kTelemetry:
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, kTelemetryDepth);
      break;
  }
  return q;
}

}  // namespace

dds_entity_t DdsDomain::reader(dds_entity_t topic, QosProfile profile) noexcept {
  dds_qos_t* q = makeQos(profile);
  const dds_entity_t r = dds_create_reader(m_participant, topic, q, nullptr);
  dds_delete_qos(q);
  (void)ddsOk(r, 4, m_events);  // the caller checks the entity
  return r;
}

dds_entity_t DdsDomain::writer(dds_entity_t topic, QosProfile profile) noexcept {
  dds_qos_t* q = makeQos(profile);
  const dds_entity_t w = dds_create_writer(m_participant, topic, q, nullptr);
  dds_delete_qos(q);
  (void)ddsOk(w, 5, m_events);  // the caller checks the entity
  return w;
}

IoStatus DdsDomain::attach(dds_entity_t reader) noexcept {
  const dds_entity_t cond = dds_create_readcondition(reader, DDS_ANY_STATE);
  if (!ddsOk(cond, 6, m_events)) return IoStatus::kDdsError;
  return ddsOk(dds_waitset_attach(m_waitset, cond, reader), 7, m_events) ? IoStatus::kOk
                                                                         : IoStatus::kDdsError;
}

IoStatus DdsDomain::setSpin(std::int64_t spinNs) noexcept {
  if (spinNs < 0 || spinNs > kMaxSpinNs) return IoStatus::kBadConfig;
  m_spinNs = spinNs;
  return IoStatus::kOk;
}

IoStatus DdsDomain::wait(std::int64_t timeoutNs) noexcept {
  if (m_spinNs > 0 && timeoutNs > 0) {
    // Bounded: a poll takes well over 10 ns, so the budget ends the loop
    // first; the iteration cap only guards against a stalled clock.
    const std::int64_t start = exec::monotonicNs();
    const std::int64_t budget = m_spinNs < timeoutNs ? m_spinNs : timeoutNs;
    std::int64_t spent = 0;
    for (std::int64_t i = 0; i < kMaxSpinNs / 10 && spent < budget; ++i) {
      const dds_return_t k = dds_waitset_wait(m_waitset, nullptr, 0, 0);
      if (!ddsOk(k, 8, m_events)) return IoStatus::kDdsError;
      if (k > 0) return IoStatus::kOk;
      spent = exec::monotonicNs() - start;
    }
    if (spent >= timeoutNs) return IoStatus::kTimeout;
    timeoutNs -= spent;
  }
  const dds_return_t n = dds_waitset_wait(m_waitset, nullptr, 0, timeoutNs);
  if (!ddsOk(n, 8, m_events)) return IoStatus::kDdsError;
  return n > 0 ? IoStatus::kOk : IoStatus::kTimeout;
}

}  // namespace syncarm::io
