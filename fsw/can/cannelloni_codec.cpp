// cannelloni v2 encoder/decoder (format only; written from the format document).
#include "fsw/can/cannelloni_codec.hpp"

namespace syncarm::can::cannelloni {

namespace {
void putU32(std::uint8_t* p, std::uint32_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v >> 24);
  p[1] = static_cast<std::uint8_t>(v >> 16);
  p[2] = static_cast<std::uint8_t>(v >> 8);
  p[3] = static_cast<std::uint8_t>(v);
}
std::uint32_t getU32(const std::uint8_t* p) noexcept {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

/// Encoded size of the frame at `pos` (`fd` set for a CAN FD frame), or 0
/// when it does not fit in `in` or its length is invalid.
std::size_t frameSize(std::span<const std::uint8_t> in, std::size_t pos, bool& fd) noexcept {
  fd = false;
  if (pos > in.size() || in.size() - pos < kFrameHeaderSize) {
    return 0;
  }
  const std::uint32_t id = getU32(&in[pos]);
  const std::uint8_t len = in[pos + 4];
  fd = (len & kFdFlag) != 0;
  const std::uint8_t payload = len & static_cast<std::uint8_t>(~kFdFlag);
  if (payload > (fd ? kMaxFdLen : kMaxDlc)) {
    return 0;
  }
  // RTR frames carry no data bytes (as cannelloni's own parser, FD included).
  const std::size_t size =
      kFrameHeaderSize + (fd ? kFdFlagsSize : 0u) + ((id & kRtrFlag) != 0 ? 0u : payload);
  return in.size() - pos < size ? 0 : size;
}
}  // namespace

Status encode(std::span<const CanFrame> frames, std::uint8_t seq, std::span<std::uint8_t> out,
              std::size_t& size) noexcept {
  size = 0;
  if (frames.size() > 0xFFFFu) {
    return Status::kBadArgument;
  }
  std::size_t need = kHeaderSize;
  for (const CanFrame& f : frames) {
    if (f.dlc > kMaxDlc) {
      return Status::kBadArgument;
    }
    need += kFrameHeaderSize + (f.isRemote() ? 0u : f.dlc);
  }
  if (out.size() < need) {
    return Status::kFull;
  }
  std::uint8_t* p = out.data();
  p[0] = kVersion;
  p[1] = kOpData;
  p[2] = seq;
  p[3] = static_cast<std::uint8_t>(frames.size() >> 8);
  p[4] = static_cast<std::uint8_t>(frames.size());
  p += kHeaderSize;
  for (const CanFrame& f : frames) {
    putU32(p, f.id);
    p[4] = f.dlc;
    p += kFrameHeaderSize;
    if (!f.isRemote()) {
      for (std::uint8_t i = 0; i < f.dlc; ++i) {
        *p++ = f.data[i];
      }
    }
  }
  size = need;
  return Status::kOk;
}

Status check(std::span<const std::uint8_t> in, PacketInfo& info) noexcept {
  info = PacketInfo{};
  if (in.size() < kHeaderSize || in[0] != kVersion || in[1] != kOpData) {
    return Status::kMalformed;
  }
  const std::size_t n = (std::size_t{in[3]} << 8) | in[4];
  std::size_t pos = kHeaderSize;
  std::size_t fdFrames = 0;
  for (std::size_t k = 0; k < n; ++k) {  // bounded: n <= 65535, each frame >= 5 bytes
    bool fd = false;
    const std::size_t size = frameSize(in, pos, fd);
    if (size == 0) {
      return Status::kMalformed;
    }
    fdFrames += fd ? 1u : 0u;
    pos += size;
  }
  if (pos != in.size()) {
    return Status::kMalformed;
  }
  info.seq = in[2];
  info.frames = n;
  info.fdFrames = fdFrames;
  return Status::kOk;
}

Status readFrame(std::span<const std::uint8_t> in, std::size_t& pos, CanFrame& out) noexcept {
  out = CanFrame{};
  bool fd = false;
  const std::size_t size = frameSize(in, pos, fd);
  if (size == 0) {
    return Status::kMalformed;
  }
  const std::size_t at = pos;
  pos += size;
  if (fd) {
    return Status::kUnsupported;
  }
  out.id = getU32(&in[at]);
  out.dlc = in[at + 4];
  if (!out.isRemote()) {
    for (std::uint8_t i = 0; i < out.dlc; ++i) {
      out.data[i] = in[at + kFrameHeaderSize + i];
    }
  }
  return Status::kOk;
}

Status decode(std::span<const std::uint8_t> in, std::span<CanFrame> out, std::size_t& count,
              PacketInfo& info) noexcept {
  count = 0;
  const Status c = check(in, info);
  if (c != Status::kOk) {
    return c;
  }
  if (info.frames - info.fdFrames > out.size()) {
    return Status::kFull;
  }
  std::size_t pos = kHeaderSize;
  std::size_t n = 0;
  for (std::size_t k = 0; k < info.frames; ++k) {
    CanFrame f{};
    const Status s = readFrame(in, pos, f);
    if (s == Status::kOk) {
      out[n++] = f;
    } else if (s != Status::kUnsupported) {
      return Status::kMalformed;  // unreachable after check(); kept for safety
    }
  }
  count = n;
  return Status::kOk;
}

}  // namespace syncarm::can::cannelloni
