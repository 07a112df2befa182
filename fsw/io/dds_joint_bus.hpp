#pragma once
// The joint bus over DDS (first transport): JointState in, JointTorques out,
// both keyed on the run id (docs/icd/dds.md).
#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/joint_bus.hpp"
#include "fsw/io/topics.hpp"

namespace syncarm::io {

class DdsJointBus final : public JointBus {
 public:
  /// Creates the reader (attached to the domain's waitset) and the writer.
  /// Returns kOk or kDdsError.
  IoStatus prepare(DdsDomain& d, const Topics& t, std::uint32_t runId) noexcept;
  IoStatus sendTorques(const JointCommand& cmd) noexcept override;
  IoStatus pollStates(JointMeasurement& out) noexcept override;
  std::uint32_t rejected() const noexcept override { return m_rejected; }

 private:
  DdsDomain* m_domain = nullptr;
  std::uint32_t m_runId = 0;
  Reader<syncarm_msg_JointState> m_reader;
  Writer<syncarm_msg_JointTorques> m_writer;
  syncarm_msg_JointTorques m_out{};
  std::uint32_t m_rejected = 0;
};

}  // namespace syncarm::io
