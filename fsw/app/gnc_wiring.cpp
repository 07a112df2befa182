#include "fsw/app/gnc_wiring.hpp"

namespace syncarm::app {

exec::Status connectGncGroups(exec::Executive& ex, ControlTask& control, GuidanceTask& guidance,
                              const GncPortRefs& ports) noexcept {
  using exec::kControl, exec::kGuidance;
  return exec::firstError({
      ex.addExternalInput(ports.nav),
      ex.addTask(kControl, control),
      ex.addInput(kControl, control.navIn),
      ex.addInput(kControl, control.ratesIn),
      ex.addOutput(kControl, ports.actuators),
      ex.addOutput(kControl, ports.controlStatus),
      ex.addTask(kGuidance, guidance),
      ex.addInput(kGuidance, guidance.navIn),
      ex.addOutput(kGuidance, ports.rates),
      ex.addOutput(kGuidance, ports.guidanceStatus),
  });
}

}  // namespace syncarm::app
