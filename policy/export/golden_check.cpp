// syncarm-policy-check: does the flight engine (fsw/nn) reproduce the PyTorch
// actor? Loads a policy image the way syncarm mc does (sim::loadPolicy: the
// flight acceptance check with --public, structure only without), evaluates
// every observation of a golden file written by policy/export/export.py, and
// compares the engine's unclipped mean (MlpData::mean) with PyTorch's.
//
//   syncarm-policy-check --image P.img --golden P.golden.bin [--public K.pub] [--tol 1e-5]
//
// Exit codes: 0 every |engine - torch| <= tol; 1 a mismatch or a rejected
// image; 2 usage or I/O error. Ground tool: exceptions are caught in main.

#include <sodium.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "sim/mc/policy_law.hpp"
#include "toolchain/cli/image/image_writer.hpp"

namespace {

using namespace syncarm;

struct Golden {
  std::uint32_t count = 0;
  std::vector<float> obs;   ///< count x 32
  std::vector<float> mean;  ///< count x 7
};

Golden readGolden(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  const std::vector<char> b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  Golden g;
  std::uint32_t hdr[3] = {0, 0, 0};
  if (b.size() < sizeof(hdr)) throw std::runtime_error(path + ": truncated");
  std::memcpy(hdr, b.data(), sizeof(hdr));  // little-endian host (x86-64, aarch64)
  if (hdr[1] != nn::kObsDim || hdr[2] != nn::kActionDim) throw std::runtime_error(path + ": bad dims");
  g.count = hdr[0];
  const std::size_t no = std::size_t{g.count} * nn::kObsDim, nm = std::size_t{g.count} * nn::kActionDim;
  if (b.size() != sizeof(hdr) + 4 * (no + nm)) throw std::runtime_error(path + ": size mismatch");
  g.obs.resize(no);
  g.mean.resize(nm);
  std::memcpy(g.obs.data(), b.data() + sizeof(hdr), 4 * no);
  std::memcpy(g.mean.data(), b.data() + sizeof(hdr) + 4 * no, 4 * nm);
  return g;
}

int run(const std::string& image, const std::string& golden, const std::string& pub, double tol) {
  nn::TrustedKeys keys;
  if (!pub.empty()) {
    if (sodium_init() < 0) throw std::runtime_error("sodium_init failed");
    keys.keys[0] = image::readPublicKey(pub);
    keys.count = 1;
  }
  const auto model = sim::loadPolicy(image, pub.empty() ? nullptr : &keys);
  const Golden g = readGolden(golden);
  auto data = std::make_unique<nn::MlpData>();
  std::array<float, nn::kObsDim> obs{};
  std::array<float, nn::kActionDim> action{};
  double worst = 0.0;
  std::uint32_t bad = 0;
  for (std::uint32_t i = 0; i < g.count; ++i) {
    std::memcpy(obs.data(), &g.obs[std::size_t{i} * nn::kObsDim], sizeof(obs));
    if (nn::evaluate(*model, *data, obs, action) != nn::EvalStatus::kOk) ++bad;
    for (std::size_t j = 0; j < nn::kActionDim; ++j) {
      const double d = std::fabs(static_cast<double>(data->mean[j]) -
                                 static_cast<double>(g.mean[std::size_t{i} * nn::kActionDim + j]));
      if (!(d <= tol)) ++bad;
      worst = std::max(worst, std::isnan(d) ? INFINITY : d);
    }
  }
  std::printf("%s: %u observations, max |engine - torch| = %.3g (tol %.1g): %s\n", image.c_str(),
              g.count, worst, tol, bad == 0 ? "OK" : "MISMATCH");
  return bad == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"syncarm-policy-check: flight engine vs PyTorch golden outputs"};
  std::string image, golden, pub;
  double tol = 1e-5;
  app.add_option("--image", image, "policy image")->required();
  app.add_option("--golden", golden, "golden file from policy/export/export.py")->required();
  app.add_option("--public", pub, "trusted public key (full flight acceptance check)");
  app.add_option("--tol", tol, "max abs difference of the mean outputs")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return run(image, golden, pub, tol);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "syncarm-policy-check: %s\n", e.what());
    return std::strstr(e.what(), "rejected") != nullptr ? 1 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "syncarm-policy-check: %s\n", e.what());
    return 2;
  }
}
