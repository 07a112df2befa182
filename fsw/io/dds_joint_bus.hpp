#pragma once
// The joint bus over DDS (first transport): JointState in, JointTorques out,
// both keyed on the run id (docs/icd/dds.md). Every JointState is checked at
// this edge (docs/icd/inputs.md): another run is dropped; a NaN, an infinity
// or a value beyond the joint's limits is reported and, for the FSW
// (BadSample::kAnswerFaulted), still answers its tick, with the joint's last
// good value, its `missing` bit set and the bus faulted (the FSW holds,
// joint-bus) until a good sample comes. The bridge's drives (hil/bridge)
// keep the default kDrop: a drive without a valid reading does not answer.
#include <array>
#include <cstdint>
#include <limits>

#include "fsw/exec/event_sink.hpp"
#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/io_config.hpp"
#include "fsw/io/joint_bus.hpp"
#include "fsw/io/pooled_writer.hpp"
#include "fsw/io/topics.hpp"

namespace syncarm::io {

/// What a joint state may hold, per joint: position in [lower, upper] rad,
/// |rate| <= rate rad/s (the controller's URDF limits, app::jointRangeOf).
/// Default: no bound beyond being finite.
struct JointRange {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  std::array<double, 7> lower{-kInf, -kInf, -kInf, -kInf, -kInf, -kInf, -kInf};
  std::array<double, 7> upper{kInf, kInf, kInf, kInf, kInf, kInf, kInf};
  std::array<double, 7> rate{kInf, kInf, kInf, kInf, kInf, kInf, kInf};
};

/// Why a JointState sample is refused (an events::RejectReason), 0 when it
/// is accepted: another run (kWrongRun, `badJoints` 0), else a non-finite
/// value (kNonFinite) before one beyond `range` (kOutOfRange); `badJoints`
/// bit i: joint i's position or rate is one of them.
int checkJointState(const syncarm_msg_JointState& s, std::uint32_t runId, const JointRange& range,
                    std::uint32_t& badJoints) noexcept;

/// What pollStates does with a sample of the run that has a bad value.
enum class BadSample : std::uint8_t {
  kDrop,           ///< no measurement (the sample is lost)
  kAnswerFaulted,  ///< a measurement with the bad joints missing, the bus faulted
};

class DdsJointBus final : public JointBus {
 public:
  /// `events`: where rejections go before prepare() (unit tests); prepare
  /// takes the domain's sink when it has one.
  explicit DdsJointBus(exec::EventSink* events = nullptr) noexcept : m_events(events) {}
  /// Creates the reader (attached to the domain's waitset) and the writer.
  /// Returns kOk or kDdsError.
  IoStatus prepare(DdsDomain& d, const Topics& t, std::uint32_t runId) noexcept;
  /// The bounds each sample is checked against, and what a bad one gets.
  /// Init time (default: finite only, kDrop).
  void setRange(const JointRange& range, BadSample onBad) noexcept {
    m_range = range;
    m_onBad = onBad;
  }
  IoStatus sendTorques(const JointCommand& cmd) noexcept override;
  IoStatus pollStates(JointMeasurement& out) noexcept override;
  /// pollStates' step for one sample: true with `out` filled (with
  /// kAnswerFaulted, bad joints keep their last good value, `missing` bits
  /// set), false when dropped (another run; a bad value with kDrop). Counts
  /// and reports every rejection. I/O thread.
  bool accept(const syncarm_msg_JointState& s, JointMeasurement& out) noexcept;
  std::uint32_t rejected() const noexcept override { return m_rejected; }
  /// The newest sample had a bad value (cleared by the next good one).
  bool faulted() const noexcept override { return m_badJoints != 0; }
  std::uint8_t faultBits() const noexcept override { return m_badJoints; }
  /// The run whose samples are taken (prepare sets it; unit tests without DDS).
  void setRunId(std::uint32_t runId) noexcept { m_runId = runId; }

 private:
  exec::EventSink* m_events = nullptr;
  std::uint32_t m_runId = 0;
  JointRange m_range;
  BadSample m_onBad = BadSample::kDrop;
  Reader<syncarm_msg_JointState> m_reader;
  PooledWriter<syncarm_msg_JointTorques, kStreamPool> m_writer;
  syncarm_msg_JointTorques m_out{};
  std::array<double, 7> m_lastQm{}, m_lastQmdot{};  ///< the last good value of each joint
  std::uint8_t m_badJoints = 0;
  std::uint32_t m_rejected = 0;
};

}  // namespace syncarm::io
