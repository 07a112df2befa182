// syncarm-image: ground tool for policy images (SPEC §9).
//   keygen  --secret FILE --public FILE
//   pack    --manifest FILE --out FILE [--image-version N]
//   sign    --key SECRET --in FILE --out FILE
//   inspect FILE
//   verify  --public FILE [--public FILE ...] FILE
// Reached as `toolchain/syncarm image ...`. Exit 0 on success, 1 on a rejected
// image, 2 on a usage or I/O error.

#include <sodium.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>

#include "fsw/nn/crc32c.hpp"
#include "fsw/nn/key_file.hpp"
#include "fsw/nn/policy_image.hpp"
#include "toolchain/cli/image/image_writer.hpp"

namespace {

using namespace syncarm;

const char* activationName(nn::Activation a) {
  return a == nn::Activation::kTanh ? "tanh" : "identity";
}

void printLayout(const nn::ImageLayout& l) {
  std::printf("model id       %s\n", l.modelId.data());
  std::printf("image version  %u\n", l.imageVersion);
  std::printf("total size     %u bytes\n", l.totalSize);
  std::printf("key id         %s\n", image::toHex(l.keyId.data(), l.keyId.size()).c_str());
  std::printf("layers         %u:", l.layerCount);
  for (std::size_t i = 0; i <= l.layerCount; ++i) std::printf(" %u", l.dims[i]);
  std::printf("\nactivations   ");
  for (std::size_t i = 0; i < l.layerCount; ++i)
    std::printf(" %s", activationName(l.activations[i]));
  std::printf("\nmean outputs   %u\nparameters     %u\n", l.meanCount, l.paramCount);
  std::printf("action scale   %.9g rad/s (%.6g deg/s)\n", static_cast<double>(l.actionScale),
              static_cast<double>(l.actionScale) * 180.0 / 3.14159265358979323846);
}

int inspect(const std::string& path) {
  const std::vector<std::uint8_t> img = image::readFile(path);
  nn::ImageLayout l;
  const nn::ImageStatus s = nn::parseLayout(img.data(), img.size(), l);
  if (s != nn::ImageStatus::kOk) {
    std::printf("structure      REJECTED: %s\n", nn::toString(s));
    return 1;
  }
  printLayout(l);
  const std::size_t crcAt = img.size() - nn::kTrailerSize;
  const bool crcOk = nn::crc32c(img.data(), crcAt) == nn::readU32(img.data() + crcAt);
  std::printf("crc32c         %08x (%s)\n", nn::readU32(img.data() + crcAt), crcOk ? "ok" : "BAD");
  return crcOk ? 0 : 1;
}

int verify(const std::vector<std::string>& publicKeys, const std::string& path) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium initialisation failed");
  nn::TrustedKeys keys;
  for (const std::string& k : publicKeys) {
    if (keys.count == nn::TrustedKeys::kCapacity) throw std::runtime_error("too many keys");
    keys.keys[keys.count++] = image::readPublicKey(k);
  }
  const std::vector<std::uint8_t> img = image::readFile(path);
  nn::ImageLayout l;
  const nn::ImageStatus s = nn::verifyImage(img.data(), img.size(), keys, l);
  if (s != nn::ImageStatus::kOk) {
    std::printf("%s: REJECTED (%s)\n", path.c_str(), nn::toString(s));
    return 1;
  }
  printLayout(l);
  std::printf("%s: OK (signature, CRC and structure verified)\n", path.c_str());
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"syncarm-image: build, sign, inspect and verify policy images"};
  app.require_subcommand(1);
  std::string secret, pub, manifest, in, out, file;
  std::vector<std::string> pubs;
  std::uint32_t version = 0;
  auto* keygen = app.add_subcommand("keygen", "create an Ed25519 key pair (hex files)");
  keygen->add_option("--secret", secret, "secret key file to create (mode 0600; never overwritten)")
      ->required();
  keygen->add_option("--public", pub, "public key file to create (never overwritten)")->required();
  auto* pack = app.add_subcommand("pack", "JSON manifest + raw float32 weights -> unsigned image");
  pack->add_option("--manifest", manifest, "weights manifest (docs/icd/policy-image.md)")
      ->required();
  pack->add_option("--out", out, "image file to write")->required();
  pack->add_option("--image-version", version, "override the manifest's image_version");
  auto* sign = app.add_subcommand("sign", "set the key id, CRC and Ed25519 signature");
  sign->add_option("--key", secret, "secret key file")->required();
  sign->add_option("--in", in, "image to sign")->required();
  sign->add_option("--out", out, "signed image to write")->required();
  auto* insp = app.add_subcommand("inspect", "print an image's header and check its CRC");
  insp->add_option("image", file, "image file")->required();
  auto* ver = app.add_subcommand("verify", "run the flight acceptance check on an image");
  ver->add_option("--public", pubs, "trusted public key file(s)")->required();
  ver->add_option("image", file, "image file")->required();
  CLI11_PARSE(app, argc, argv);

  if (*keygen) {
    const image::KeyPair k = image::generateKeyPair();
    image::writeKeyPair(k, secret, pub);
    std::printf("wrote %s (secret key, mode 0600: keep it off the repository) and %s\n",
                secret.c_str(), pub.c_str());
    std::printf("key id %s, public key %s\n", nn::keyIdHex(k.publicKey).data(),
                image::toHex(k.publicKey.data(), k.publicKey.size()).c_str());
  } else if (*pack) {
    image::PolicySpec spec = image::readManifest(manifest);
    if (version != 0) spec.imageVersion = version;
    const std::vector<std::uint8_t> img = image::packImage(spec);
    image::writeFile(out, img);
    std::printf("wrote %s (%zu bytes, unsigned)\n", out.c_str(), img.size());
  } else if (*sign) {
    std::vector<std::uint8_t> img = image::readFile(in);
    image::signImage(img, image::readSecretKey(secret));
    image::writeFile(out, img);
    std::printf("wrote %s (signed)\n", out.c_str());
  } else if (*insp) {
    return inspect(file);
  } else if (*ver) {
    return verify(pubs, file);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "syncarm-image: error: %s\n", e.what());
    return 2;
  }
}
