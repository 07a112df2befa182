// Public key files: one line of hex, read without heap or exceptions.
#include "fsw/nn/key_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstring>

namespace syncarm::nn {
namespace {

/// Hex digits of a key, plus room to see that a first line is too long.
constexpr std::size_t kHexDigits = 2 * kPublicKeySize;
constexpr std::size_t kBufferSize = kHexDigits + 64;

int nibble(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// Up to kBufferSize bytes of the file into `buf`; `size` the bytes read.
KeyFileStatus readHead(const char* path, std::array<char, kBufferSize>& buf,
                       std::size_t& size) noexcept {
  size = 0;
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return KeyFileStatus::kCannotOpen;
  KeyFileStatus s = KeyFileStatus::kOk;
  while (size < buf.size()) {
    const ssize_t got = ::read(fd, buf.data() + size, buf.size() - size);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      s = KeyFileStatus::kReadError;
      break;
    }
    if (got == 0) break;
    size += static_cast<std::size_t>(got);
  }
  (void)::close(fd);  // read-only: nothing is lost if close fails
  return s;
}

}  // namespace

const char* toString(KeyFileStatus s) noexcept {
  switch (s) {
    case KeyFileStatus::kOk:
      return "ok";
    case KeyFileStatus::kBadArgument:
      return "bad-argument";
    case KeyFileStatus::kCannotOpen:
      return "cannot-open";
    case KeyFileStatus::kReadError:
      return "read-error";
    case KeyFileStatus::kBadLength:
      return "bad-length";
    case KeyFileStatus::kBadHex:
      return "bad-hex";
  }
  return "unknown";
}

KeyFileStatus readPublicKeyFile(const char* path,
                                std::array<std::uint8_t, kPublicKeySize>& key) noexcept {
  key.fill(0);
  if (path == nullptr || path[0] == '\0') return KeyFileStatus::kBadArgument;
  std::array<char, kBufferSize> buf{};
  std::size_t size = 0;
  const KeyFileStatus r = readHead(path, buf, size);
  if (r != KeyFileStatus::kOk) return r;
  std::size_t line = 0;
  while (line < size && buf[line] != '\n') ++line;
  // The ground writer's tolerance: trailing CR and spaces.
  while (line > 0 && (buf[line - 1] == '\r' || buf[line - 1] == ' ')) --line;
  if (line != kHexDigits) return KeyFileStatus::kBadLength;
  std::array<std::uint8_t, kPublicKeySize> k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    const int hi = nibble(buf[2 * i]);
    const int lo = nibble(buf[2 * i + 1]);
    if (hi < 0 || lo < 0) return KeyFileStatus::kBadHex;
    k[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  key = k;
  return KeyFileStatus::kOk;
}

const CommittedTestKey* findCommittedTestKey(
    const std::array<std::uint8_t, kPublicKeySize>& key) noexcept {
  for (const CommittedTestKey& t : kCommittedTestKeys) {
    if (std::memcmp(t.publicKey.data(), key.data(), kPublicKeySize) == 0) return &t;
  }
  return nullptr;
}

std::array<char, 2 * kKeyIdSize + 1> keyIdHex(
    const std::array<std::uint8_t, kPublicKeySize>& key) noexcept {
  constexpr char kDigits[] = "0123456789abcdef";
  const std::array<std::uint8_t, kKeyIdSize> id = keyIdOf(key);
  std::array<char, 2 * kKeyIdSize + 1> out{};
  for (std::size_t i = 0; i < kKeyIdSize; ++i) {
    out[2 * i] = kDigits[id[i] >> 4];
    out[2 * i + 1] = kDigits[id[i] & 0x0F];
  }
  return out;
}

}  // namespace syncarm::nn
