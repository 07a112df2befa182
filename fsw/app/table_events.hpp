#pragma once
// Forwards the table service's events into the executive's event log
// (range event_range::kTables), severities mapped.
#include "fsw/exec/event_sink.hpp"
#include "fsw/tables/events.hpp"

namespace syncarm::app {

/// tables::Event {id, severity, arg0, arg1} -> exec event kTables + id
/// (info -> ActivityLo, warnings as such).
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

}  // namespace syncarm::app
