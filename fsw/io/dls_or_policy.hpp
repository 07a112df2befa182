#pragma once
// Small glue of the flight app: the guidance law chosen at init (DLS
// baseline or the network) and the bridge that forwards table-service
// events into the executive's event log (range event_range::kTables).
#include "fsw/exec/event_sink.hpp"
#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/io/policy_guidance.hpp"
#include "fsw/tables/events.hpp"

namespace syncarm::io {

/// Forwards tables::Event {id, severity, arg0, arg1} as exec events
/// kTables + id, severity mapped (info -> ActivityLo, warnings as such).
class TableEventBridge final : public tables::EventSink {
 public:
  explicit TableEventBridge(exec::EventSink& out) noexcept : m_out(out) {}
  void report(const tables::Event& e) noexcept override {
    const exec::Severity s =
        e.severity == tables::EventSeverity::kInfo        ? exec::Severity::kActivityLo
        : e.severity == tables::EventSeverity::kWarningLo ? exec::Severity::kWarningLo
                                                          : exec::Severity::kWarningHi;
    m_out.report(static_cast<exec::EventId>(exec::event_range::kTables + static_cast<int>(e.id)), s,
                 static_cast<std::int32_t>(e.arg0), static_cast<std::int32_t>(e.arg1));
  }

 private:
  exec::EventSink& m_out;
};

/// Holds both laws (static storage, no heap) and exposes the chosen one.
struct DlsOrPolicy {
  explicit DlsOrPolicy(const tables::TableService& t) noexcept : policy(t) {}
  gnc::DlsGuidance dls;
  PolicyGuidance policy;
};

}  // namespace syncarm::io
