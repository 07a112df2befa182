#pragma once
// The flight side's writer (issue 30): Writer<T>'s job, but each sample goes
// out as a serdata of the writer's own fixed pool (serdata_pool.hpp) through
// dds_writecdr, so a write allocates nothing on the calling thread. Same
// topic, same sertype, same QoS, same bytes on the wire as Writer<T>.
#include <dds/dds.h>

#include <cstdint>

#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/serdata_pool.hpp"

namespace syncarm::io {

/// A writer of T (an idlc-generated fixed-size keyed struct) over N
/// preallocated serdata. N bounds the samples Cyclone may hold at once: for
/// a RELIABLE writer its history depth per instance x the instances, plus
/// those in flight; for BEST_EFFORT the few in flight.
template <typename T, std::uint32_t N>
class PooledWriter {
 public:
  /// Creates the writer on `topic` with `profile` and binds the pool
  /// (`probe`: any valid T; it is written once on the private init
  /// partition, never on the ICD's). Init time. Returns kOk, kDdsError,
  /// kBadConfig (SerdataPool::prepare).
  IoStatus prepare(DdsDomain& d, dds_entity_t topic, QosProfile profile, const T& probe) noexcept {
    m_domain = &d;
    m_writer = d.writer(topic, profile);
    if (m_writer < 0) return IoStatus::kDdsError;
    return m_pool.prepare(d.participant(), topic, probe, m_storage, d.events());
  }
  /// Publishes one sample. Returns kOk, kNotPrepared, kPoolExhausted (event
  /// kSerdataPoolExhausted), kDdsError (event kDdsCallFailed). Owner thread.
  IoStatus write(const T& sample) noexcept {
    if (m_writer <= 0 || m_domain == nullptr) return IoStatus::kNotPrepared;
    ddsi_serdata* sd = m_pool.make(&sample);
    if (sd == nullptr) return IoStatus::kPoolExhausted;
    // dds_writecdr takes over the reference, on success and on the errors
    // past the writer lookup (a lookup failure means a deleted writer: the
    // slot then stays taken, harmlessly).
    return ddsOk(dds_writecdr(m_writer, sd), 21, m_domain->events()) ? IoStatus::kOk
                                                                     : IoStatus::kDdsError;
  }
  /// Readers matched so far (-1 on error).
  int matched() const noexcept { return matchedReaders(m_writer); }
  dds_entity_t entity() const noexcept { return m_writer; }
  SerdataPool& pool() noexcept { return m_pool; }

 private:
  using Storage = SerdataStorage<T, N>;
  DdsDomain* m_domain = nullptr;
  dds_entity_t m_writer = 0;
  SerdataPool m_pool;
  Storage m_storage{};
};

}  // namespace syncarm::io
