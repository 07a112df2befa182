#pragma once
// Declared job time for the executive's timing tests: an exec::JobTimer whose
// clock is a per-thread counter that a task advances by the cost it declares.
// The executive reads a job's start and every task end on the thread that runs
// the job (its group's thread, or the driver in Threading::kSingle), so a
// job's measured execution time is exactly what its tasks declared; a job
// that declares nothing costs 0 however long the host made it wait. Budget
// overruns then follow from the test's logic, never from the machine's load.

#include <cstdint>

#include "fsw/exec/job_timer.hpp"

namespace syncarm::test {

class DeclaredJobTime final : public exec::JobTimer {
 public:
  /// This thread's declared time, ns.
  std::int64_t nowNs() const noexcept override { return t_ns; }
  /// Declares that the calling task spent `ns` more. Call from step().
  static void spend(std::int64_t ns) noexcept { t_ns += ns; }

 private:
  static inline thread_local std::int64_t t_ns = 0;  // constant-initialized: no heap
};

/// The one declared clock the rig configures by default.
inline const DeclaredJobTime kDeclaredJobTime{};

}  // namespace syncarm::test
