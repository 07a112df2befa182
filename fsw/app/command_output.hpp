#pragma once
// The command output component (I/O thread, lockstep egress): one tick's
// actuator frame to the simulator (BaseWrench over DDS) and the joint
// drives (the joint bus). A frame without a valid command sends nothing.
#include <cstdint>

#include "fsw/app/gnc_ports.hpp"
#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/io_config.hpp"
#include "fsw/io/pooled_writer.hpp"
#include "fsw/io/joint_bus.hpp"
#include "fsw/io/topics.hpp"

namespace syncarm::app {

class CommandOutput {
 public:
  /// The wrench writer and the joint bus. Init time. Returns kOk or kDdsError.
  io::IoStatus prepare(io::DdsDomain& d, const io::Topics& t, std::uint32_t runId,
                       io::JointBus& bus) noexcept;
  /// Sends `a` (the answer to the tick it names; `last`: the episode's last
  /// tick). `resend`: the peer asked again for a tick already answered.
  /// Failures are logged by the transports; the simulator resends the tick.
  void send(const ActuatorFrame& a, bool last, bool resend) noexcept;

 private:
  io::PooledWriter<syncarm_msg_BaseWrench, io::kStreamPool> m_wrench;
  io::JointBus* m_bus = nullptr;
  std::uint32_t m_runId = 0;
  syncarm_msg_BaseWrench m_out{};
};

}  // namespace syncarm::app
