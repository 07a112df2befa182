// libFuzzer target: the CANopen-subset codec, the master and a drive fed
// arbitrary frames, and the cannelloni decoder fed the raw input.
// Input: a sequence of records [id_lo, id_hi|flags, dlc, data...]; a record
// with dlc byte 0xFF is a tick boundary (collect + SYNC). Invariants: every
// decode that succeeds re-encodes to the same frame; the master's samples
// are finite; a drive never applies more than its limit.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fsw/can/cannelloni_codec.hpp"
#include "fsw/can/loop_bus.hpp"
#include "fsw/canopen/master.hpp"
#include "hil/canopen/node.hpp"

namespace can = syncarm::can;
namespace co = syncarm::canopen;
namespace drv = syncarm::hil::canopen;  // the drive side (node)

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void roundTrip(const can::CanFrame& f) {
  std::uint8_t node = 0;
  co::NmtMsg nmt{};
  if (co::decodeNmt(f, nmt) == co::CodecStatus::kOk) check(co::encodeNmt(nmt) == f);
  co::SyncMsg sync{};
  if (co::decodeSync(f, sync) == co::CodecStatus::kOk) check(co::encodeSync(sync) == f);
  co::Tpdo1 t{};
  if (co::decodeTpdo1(f, node, t) == co::CodecStatus::kOk) check(co::encodeTpdo1(node, t) == f);
  co::Rpdo1 r{};
  if (co::decodeRpdo1(f, node, r) == co::CodecStatus::kOk) check(co::encodeRpdo1(node, r) == f);
  co::HeartbeatMsg hb{};
  if (co::decodeHeartbeat(f, node, hb) == co::CodecStatus::kOk)
    check(co::encodeHeartbeat(node, hb) == f);
  co::EmcyMsg e{};
  if (co::decodeEmcy(f, node, e) == co::CodecStatus::kOk) check(co::encodeEmcy(node, e) == f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::array<can::CanFrame, 64> out{};
    std::size_t count = 0;
    can::cannelloni::PacketInfo info;
    if (can::cannelloni::decode(std::span(data, size), out, count, info) == can::Status::kOk &&
        info.fdFrames == 0) {  // FD frames are skipped: only classic packets re-encode
      std::array<std::uint8_t, 64 * 13 + 5> buf{};
      std::size_t n = 0;
      check(can::cannelloni::encode(std::span(out.data(), count), info.seq, buf, n) ==
            can::Status::kOk);
      check(n == size);
      for (std::size_t i = 0; i < n; ++i) check(buf[i] == data[i]);
    }
  }
  can::LoopBus bus;  // a fresh bus per input (about 130 KiB of stack)
  co::Master master(bus.port(0));
  drv::Node node(3, 100.0);
  drv::NodeOutputs out;
  node.boot(out);
  check(master.configure() == co::MasterStatus::kOk);
  (void)master.sendNmt(co::NmtCommand::kStart, 0);
  (void)master.sendSync(0);
  std::uint64_t tick = 0;
  std::size_t pos = 0;
  while (pos + 3 <= size) {
    can::CanFrame f{};
    f.id = static_cast<std::uint32_t>(data[pos]) | (static_cast<std::uint32_t>(data[pos + 1]) << 8);
    // The high bits of the second byte select the EFF/RTR/ERR flags.
    f.id = (f.id & 0x1FFFu) | (static_cast<std::uint32_t>(data[pos + 1] & 0xE0u) << 24);
    const std::uint8_t dlc = data[pos + 2];
    pos += 3;
    if (dlc == 0xFF) {
      (void)master.collect(0);
      (void)master.sendSync(++tick);
      out.count = 0;
      if (node.handle(co::encodeSync({co::syncCounter(tick)}), out) == drv::NodeEvent::kSync) {
        check(std::abs(node.latch()) <= 100.0);
      }
      continue;
    }
    f.dlc = static_cast<std::uint8_t>(dlc % 9);
    for (std::uint8_t i = 0; i < f.dlc && pos < size; ++i) f.data[i] = data[pos++];
    roundTrip(f);
    (void)bus.inject(f);
    out.count = 0;
    (void)node.handle(f, out);
    check(out.count <= out.frames.size());
  }
  (void)master.collect(0);
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    check(std::isfinite(master.joint(i).position) && std::isfinite(master.joint(i).velocity));
  }
  return 0;
}
