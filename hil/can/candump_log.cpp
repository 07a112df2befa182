// candump -L log lines <-> CanFrame.
#include "hil/can/candump_log.hpp"

#include <cstdio>

namespace syncarm::hil::candump {

using namespace syncarm::can;  // the frame layout constants

namespace {
int hexValue(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

Status parseLine(std::string_view line, CanFrame& out, std::string_view& ifName) noexcept {
  out = CanFrame{};
  ifName = {};
  // "(timestamp) ifname token"
  const std::size_t close = line.find(") ");
  if (line.empty() || line[0] != '(' || close == std::string_view::npos) {
    return Status::kMalformed;
  }
  std::string_view rest = line.substr(close + 2);
  const std::size_t sp = rest.find(' ');
  if (sp == std::string_view::npos || sp == 0) {
    return Status::kMalformed;
  }
  ifName = rest.substr(0, sp);
  std::string_view tok = rest.substr(sp + 1);
  while (!tok.empty() && (tok.back() == '\n' || tok.back() == '\r' || tok.back() == ' ')) {
    tok.remove_suffix(1);
  }
  const std::size_t hash = tok.find('#');
  if (hash != 3 && hash != 8) {
    return Status::kMalformed;
  }
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < hash; ++i) {
    const int v = hexValue(tok[i]);
    if (v < 0) return Status::kMalformed;
    id = (id << 4) | static_cast<std::uint32_t>(v);
  }
  if (hash == 8 && (id & kErrFlag) == 0) {
    id |= kEffFlag;
  }
  out.id = id;
  std::string_view data = tok.substr(hash + 1);
  if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) {
    out.id |= kRtrFlag;
    out.dlc = data.size() > 1 ? static_cast<std::uint8_t>(hexValue(data[1])) : 0;
    return out.dlc <= kMaxDlc ? Status::kOk : Status::kMalformed;
  }
  if (data.size() % 2 != 0 || data.size() > 2u * kMaxDlc) {
    return Status::kMalformed;
  }
  for (std::size_t i = 0; i < data.size() / 2; ++i) {
    const int hi = hexValue(data[2 * i]);
    const int lo = hexValue(data[2 * i + 1]);
    if (hi < 0 || lo < 0) return Status::kMalformed;
    out.data[i] = static_cast<std::uint8_t>((hi << 4) | lo);
  }
  out.dlc = static_cast<std::uint8_t>(data.size() / 2);
  return Status::kOk;
}

std::size_t formatFrame(const CanFrame& f, char* buf, std::size_t size) noexcept {
  if (buf == nullptr || size < 32) {
    return 0;
  }
  int n = 0;
  if (f.isExtended() || f.isError()) {
    n = std::snprintf(buf, size, "%08X#", f.id & (kEffMask | kErrFlag));
  } else {
    n = std::snprintf(buf, size, "%03X#", f.id & kSffMask);
  }
  if (f.isRemote()) {
    n += std::snprintf(buf + n, size - static_cast<std::size_t>(n), "R");
    return static_cast<std::size_t>(n);
  }
  for (std::uint8_t i = 0; i < f.dlc && i < kMaxDlc; ++i) {
    n += std::snprintf(buf + n, size - static_cast<std::size_t>(n), "%02X", f.data[i]);
  }
  return static_cast<std::size_t>(n);
}

}  // namespace syncarm::hil::candump
