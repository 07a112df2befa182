#include "toolchain/cli/image/image_writer.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fsw/nn/crc32c.hpp"
#include "fsw/nn/key_file.hpp"

namespace syncarm::image {
namespace {

/// Creates `path` (it must not exist) with mode `mode` and writes `text`.
void writeNewFile(const std::filesystem::path& path, const std::string& text, mode_t mode) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) {
    throw std::runtime_error("cannot create " + path.string() + ": " + std::strerror(errno) +
                             (errno == EEXIST ? " (keygen never overwrites a key)" : ""));
  }
  // The mode is exact whatever the umask (0600 stays 0600, 0644 is not narrowed).
  const bool ok = ::fchmod(fd, mode) == 0 &&
                  ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const bool closed = ::close(fd) == 0;
  if (!ok || !closed) throw std::runtime_error("cannot write " + path.string());
}

void initSodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium initialisation failed");
}

std::vector<std::uint8_t> fromHex(const std::string& hex) {
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    throw std::runtime_error(std::string("not a hex digit: '") + c + "'");
  };
  if (hex.size() % 2 != 0) throw std::runtime_error("odd-length hex string");
  std::vector<std::uint8_t> out(hex.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = static_cast<std::uint8_t>(nibble(hex[2 * i]) * 16 + nibble(hex[2 * i + 1]));
  }
  return out;
}

std::vector<std::uint8_t> readHexFile(const std::filesystem::path& path, std::size_t bytes) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open key file " + path.string());
  std::string line;
  std::getline(in, line);
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  std::vector<std::uint8_t> v = fromHex(line);
  if (v.size() != bytes) {
    throw std::runtime_error(path.string() + ": expected " + std::to_string(bytes) + " key bytes");
  }
  return v;
}

nn::Activation activationFromName(const std::string& name) {
  if (name == "tanh") return nn::Activation::kTanh;
  if (name == "identity" || name == "linear") return nn::Activation::kIdentity;
  throw std::runtime_error("unknown activation '" + name + "' (tanh, identity)");
}

std::vector<float> floatArray(const nlohmann::json& j, const char* key, std::size_t n) {
  const std::vector<float> v = j.at(key).get<std::vector<float>>();
  if (v.size() != n) {
    throw std::runtime_error(std::string("manifest: '") + key + "' needs " + std::to_string(n) +
                             " values, has " + std::to_string(v.size()));
  }
  return v;
}

}  // namespace

void putU16(std::vector<std::uint8_t>& b, std::size_t at, std::uint16_t v) {
  b.at(at) = static_cast<std::uint8_t>(v);
  b.at(at + 1) = static_cast<std::uint8_t>(v >> 8);
}

void putU32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.at(at + i) = static_cast<std::uint8_t>(v >> (8 * i));
}

void putF32(std::vector<std::uint8_t>& b, std::size_t at, float v) {
  putU32(b, at, std::bit_cast<std::uint32_t>(v));
}

std::size_t paramCountFor(const std::vector<std::uint16_t>& dims) {
  std::size_t n = 0;
  for (std::size_t l = 0; l + 1 < dims.size(); ++l)
    n += std::size_t{dims[l]} * dims[l + 1] + dims[l + 1];
  return n;
}

std::vector<std::uint8_t> packImage(const PolicySpec& s) {
  const std::size_t layers = s.dims.size() < 2 ? 0 : s.dims.size() - 1;
  if (layers == 0 || layers > nn::kMaxLayers) throw std::runtime_error("1..7 layers needed");
  if (s.activations.size() != layers) throw std::runtime_error("one activation per layer needed");
  if (s.params.size() != paramCountFor(s.dims))
    throw std::runtime_error("parameter count mismatch");
  if (s.obsOffset.size() != s.dims[0] || s.obsScale.size() != s.dims[0]) {
    throw std::runtime_error("observation offset/scale must have dims[0] values");
  }
  if (s.modelId.empty() || s.modelId.size() > nn::kModelIdSize) {
    throw std::runtime_error("model id must be 1..32 characters");
  }
  const std::size_t payload = 4 * (2 * std::size_t{s.dims[0]} + s.params.size());
  std::vector<std::uint8_t> b(nn::kHeaderSize + payload + nn::kTrailerSize, 0);
  std::memcpy(b.data() + nn::off::kMagic, nn::kImageMagic.data(), nn::kImageMagic.size());
  putU16(b, nn::off::kFormatVersion, nn::kImageFormatVersion);
  putU16(b, nn::off::kHeaderSize, nn::kHeaderSize);
  putU32(b, nn::off::kTotalSize, static_cast<std::uint32_t>(b.size()));
  std::memcpy(b.data() + nn::off::kModelId, s.modelId.data(), s.modelId.size());
  putU32(b, nn::off::kImageVersion, s.imageVersion);
  b[nn::off::kLayerCount] = static_cast<std::uint8_t>(layers);
  b[nn::off::kMeanCount] = static_cast<std::uint8_t>(nn::kActionDim);
  for (std::size_t i = 0; i <= layers; ++i) putU16(b, nn::off::kDims + 2 * i, s.dims[i]);
  for (std::size_t i = 0; i < layers; ++i) {
    b[nn::off::kActivations + i] = static_cast<std::uint8_t>(s.activations[i]);
  }
  putF32(b, nn::off::kActionScale, s.actionScale);
  std::size_t at = nn::kHeaderSize;
  for (float v : s.obsOffset) putF32(b, (at += 4) - 4, v);
  for (float v : s.obsScale) putF32(b, (at += 4) - 4, v);
  for (float v : s.params) putF32(b, (at += 4) - 4, v);
  updateCrc(b);
  return b;
}

void updateCrc(std::vector<std::uint8_t>& image) {
  if (image.size() < nn::kHeaderSize + nn::kTrailerSize)
    throw std::runtime_error("image too short");
  const std::size_t crcAt = image.size() - nn::kTrailerSize;
  putU32(image, crcAt, nn::crc32c(image.data(), crcAt));
}

void signImage(std::vector<std::uint8_t>& image, const KeyPair& key) {
  initSodium();
  if (image.size() < nn::kHeaderSize + nn::kTrailerSize)
    throw std::runtime_error("image too short");
  std::memcpy(image.data() + nn::off::kKeyId, key.publicKey.data(), nn::kKeyIdSize);
  updateCrc(image);
  const std::size_t sigAt = image.size() - nn::kSignatureSize;
  crypto_sign_detached(image.data() + sigAt, nullptr, image.data(), sigAt, key.secretKey.data());
}

KeyPair generateKeyPair() {
  initSodium();
  KeyPair k;
  crypto_sign_keypair(k.publicKey.data(), k.secretKey.data());
  return k;
}

void writeKeyPair(const KeyPair& key, const std::filesystem::path& secretPath,
                  const std::filesystem::path& publicPath) {
  // Never over an existing key (a lost secret key cannot be made again); the
  // secret file readable by its owner only (docs/key-custody.md).
  writeNewFile(secretPath, toHex(key.secretKey.data(), key.secretKey.size()) + "\n", 0600);
  try {
    writeNewFile(publicPath, toHex(key.publicKey.data(), key.publicKey.size()) + "\n", 0644);
  } catch (...) {
    std::filesystem::remove(secretPath);  // no half pair left behind
    throw;
  }
}

KeyPair readSecretKey(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> v = readHexFile(path, 64);
  KeyPair k;
  std::memcpy(k.secretKey.data(), v.data(), 64);
  std::memcpy(k.publicKey.data(), v.data() + 32, 32);  // libsodium: seed || pk
  return k;
}

std::array<std::uint8_t, nn::kPublicKeySize> readPublicKey(const std::filesystem::path& path) {
  // The flight's reader (fsw/nn/key_file.hpp): ground and flight accept the same files.
  std::array<std::uint8_t, nn::kPublicKeySize> pk{};
  switch (nn::readPublicKeyFile(path.c_str(), pk)) {
    case nn::KeyFileStatus::kOk:
      return pk;
    case nn::KeyFileStatus::kBadArgument:
    case nn::KeyFileStatus::kCannotOpen:
      throw std::runtime_error("cannot open key file " + path.string());
    case nn::KeyFileStatus::kReadError:
      throw std::runtime_error("cannot read key file " + path.string());
    case nn::KeyFileStatus::kBadLength:
      throw std::runtime_error(path.string() + ": expected " + std::to_string(nn::kPublicKeySize) +
                               " key bytes");
    case nn::KeyFileStatus::kBadHex:
      break;
  }
  throw std::runtime_error(path.string() + ": not a hex key");
}

PolicySpec readManifest(const std::filesystem::path& manifest) {
  std::ifstream in(manifest);
  if (!in) throw std::runtime_error("cannot open manifest " + manifest.string());
  const nlohmann::json j = nlohmann::json::parse(in);
  if (j.at("format").get<std::string>() != "syncarm-policy-weights/1") {
    throw std::runtime_error("manifest format must be \"syncarm-policy-weights/1\"");
  }
  PolicySpec s;
  s.modelId = j.at("model_id").get<std::string>();
  s.imageVersion = j.at("image_version").get<std::uint32_t>();
  s.actionScale = j.at("action_scale_rad_s").get<float>();
  for (const auto& layer : j.at("layers")) {
    const auto in_ = layer.at("in").get<std::uint16_t>();
    if (s.dims.empty()) s.dims.push_back(in_);
    if (s.dims.back() != in_) throw std::runtime_error("manifest: layer inputs must chain");
    s.dims.push_back(layer.at("out").get<std::uint16_t>());
    s.activations.push_back(activationFromName(layer.at("activation").get<std::string>()));
  }
  if (s.dims.empty()) throw std::runtime_error("manifest: no layers");
  s.obsOffset = floatArray(j, "obs_offset", s.dims[0]);
  s.obsScale = floatArray(j, "obs_scale", s.dims[0]);
  const std::vector<std::uint8_t> raw =
      readFile(manifest.parent_path() / j.at("weights").get<std::string>());
  if (raw.size() != 4 * paramCountFor(s.dims)) {
    throw std::runtime_error("weights file has " + std::to_string(raw.size()) +
                             " bytes, dims need " + std::to_string(4 * paramCountFor(s.dims)));
  }
  s.params.resize(raw.size() / 4);
  for (std::size_t i = 0; i < s.params.size(); ++i) s.params[i] = nn::readF32(raw.data() + 4 * i);
  return s;
}

std::vector<std::uint8_t> readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeFile(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string toHex(const std::uint8_t* data, std::size_t size) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < size; ++i) {
    s += kDigits[data[i] >> 4];
    s += kDigits[data[i] & 0xF];
  }
  return s;
}

}  // namespace syncarm::image
