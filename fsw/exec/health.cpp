#include "fsw/exec/health.hpp"

namespace syncarm::exec {

void JitterHistogram::add(std::int64_t ns) noexcept {
  if (ns < 0) ns = 0;
  m_max = ns > m_max ? ns : m_max;
  ++m_count;
  const std::int64_t bin = ns / kJitterBinNs;
  if (bin >= static_cast<std::int64_t>(m_bins.size())) {
    ++m_overflow;
    return;
  }
  ++m_bins[static_cast<std::size_t>(bin)];
}

std::int64_t JitterHistogram::percentileNs(double p) const noexcept {
  if (m_count == 0) return 0;
  if (p >= 1.0) return m_max;
  // Rank of the sample we need, 1-based: ceil(p * count), at least 1.
  const double want = p * static_cast<double>(m_count);
  std::uint64_t rank = static_cast<std::uint64_t>(want);
  if (static_cast<double>(rank) < want) ++rank;
  if (rank == 0) rank = 1;
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < m_bins.size(); ++i) {
    seen += m_bins[i];
    if (seen >= rank) {
      const std::int64_t edge = static_cast<std::int64_t>(i + 1) * kJitterBinNs;
      return edge < m_max ? edge : m_max;
    }
  }
  return m_max;
}

GroupTelemetry toTelemetry(const GroupHealth& h) noexcept {
  auto u32 = [](std::uint64_t v) { return static_cast<std::uint32_t>(v); };
  auto us = [](double ns) { return static_cast<std::int32_t>(ns / 1000.0); };
  return GroupTelemetry{u32(h.releases),
                        u32(h.completions),
                        u32(h.budgetOverruns),
                        u32(h.deadlineMisses),
                        u32(h.skippedReleases),
                        u32(h.watchdogTrips),
                        us(h.exec.meanNs()),
                        us(static_cast<double>(h.exec.maxNs)),
                        us(static_cast<double>(h.releaseJitter.maxNs))};
}

}  // namespace syncarm::exec
