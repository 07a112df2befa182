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

Status decode(std::span<const std::uint8_t> in, std::span<CanFrame> out, std::size_t& count,
              std::uint8_t& seq) noexcept {
  count = 0;
  seq = 0;
  if (in.size() < kHeaderSize || in[0] != kVersion || in[1] != kOpData) {
    return Status::kMalformed;
  }
  const std::size_t n = (std::size_t{in[3]} << 8) | in[4];
  if (n > out.size()) {
    return Status::kFull;
  }
  std::size_t pos = kHeaderSize;
  for (std::size_t k = 0; k < n; ++k) {
    if (in.size() - pos < kFrameHeaderSize) {
      return Status::kMalformed;
    }
    CanFrame f{};
    f.id = getU32(&in[pos]);
    const std::uint8_t len = in[pos + 4];
    pos += kFrameHeaderSize;
    if ((len & kFdFlag) != 0 || len > kMaxDlc) {
      return Status::kMalformed;
    }
    f.dlc = len;
    if (!f.isRemote()) {
      if (in.size() - pos < len) {
        return Status::kMalformed;
      }
      for (std::uint8_t i = 0; i < len; ++i) {
        f.data[i] = in[pos + i];
      }
      pos += len;
    }
    out[k] = f;
  }
  if (pos != in.size()) {
    return Status::kMalformed;
  }
  count = n;
  seq = in[2];
  return Status::kOk;
}

}  // namespace syncarm::can::cannelloni
