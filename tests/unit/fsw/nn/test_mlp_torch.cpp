// The flight MLP against PyTorch (a different tool): the default-size random
// network is written as a weights manifest (the neutral format the training
// exporter will write), torch_reference.py rebuilds it with torch.nn layers
// in float64, and both run the same 1 000 observations. Agreement 1e-5.
// Skipped when /usr/bin/python3 has no torch (toolchain/bootstrap --python).
#include <gtest/gtest.h>
#include <sodium.h>
#include <stdlib.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "fsw/nn/mlp.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace {

using namespace syncarm;

void writeFloats(const std::filesystem::path& p, const std::vector<float>& v) {
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(4 * v.size()));
}

void writeManifest(const std::filesystem::path& dir, const image::PolicySpec& s) {
  nlohmann::json j;
  j["format"] = "syncarm-policy-weights/1";
  j["model_id"] = s.modelId;
  j["image_version"] = s.imageVersion;
  j["action_scale_rad_s"] = s.actionScale;
  for (std::size_t l = 0; l + 1 < s.dims.size(); ++l) {
    j["layers"].push_back(
        {{"in", s.dims[l]},
         {"out", s.dims[l + 1]},
         {"activation", s.activations[l] == nn::Activation::kTanh ? "tanh" : "identity"}});
  }
  j["obs_offset"] = s.obsOffset;
  j["obs_scale"] = s.obsScale;
  j["weights"] = "weights.f32";
  std::ofstream(dir / "policy.json") << j.dump();
  writeFloats(dir / "weights.f32", s.params);
}

TEST(MlpTorch, AgreesWithPyTorchOn1000Observations) {
  if (std::system("/usr/bin/python3 -c 'import torch' >/dev/null 2>&1") != 0) {
    FAIL() << "cannot run: no PyTorch in /usr/bin/python3 (python3-torch: toolchain/bootstrap --python)";
  }
  ASSERT_GE(sodium_init(), 0);
  char tmpl[] = "/tmp/syncarm_torch_XXXXXX";
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  const std::filesystem::path dir = tmpl;
  const image::PolicySpec spec = test::defaultSpec(99);
  writeManifest(dir, spec);
  // The image goes through the real manifest reader, as the CLI's pack would.
  const std::vector<std::uint8_t> img = test::signedImage(image::readManifest(dir / "policy.json"));
  nn::ImageLayout layout;
  ASSERT_EQ(nn::verifyImage(img.data(), img.size(), test::trustedKeys(), layout),
            nn::ImageStatus::kOk);
  auto model = std::make_unique<nn::MlpModel>();
  nn::loadModel(img.data(), layout, *model);

  std::mt19937 rng(2024);
  std::vector<std::array<float, nn::kObsDim>> obs(1000);
  std::vector<float> flat;
  for (auto& o : obs) {
    o = test::randomObservation(rng);
    flat.insert(flat.end(), o.begin(), o.end());
  }
  writeFloats(dir / "obs.f32", flat);
  const std::string cmd = std::string("/usr/bin/python3 ") + SYNCARM_TORCH_REFERENCE + " " +
                          (dir / "policy.json").string() + " " + (dir / "obs.f32").string() + " " +
                          (dir / "ref.f64").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::vector<double> ref(obs.size() * nn::kActionDim);
  std::ifstream(dir / "ref.f64", std::ios::binary)
      .read(reinterpret_cast<char*>(ref.data()), static_cast<std::streamsize>(8 * ref.size()));
  std::filesystem::remove_all(dir);

  nn::MlpData data;
  double worst = 0.0;
  for (std::size_t n = 0; n < obs.size(); ++n) {
    std::array<float, nn::kActionDim> a{};
    ASSERT_EQ(nn::evaluate(*model, data, obs[n], a), nn::EvalStatus::kOk);
    for (std::size_t i = 0; i < nn::kActionDim; ++i) {
      worst = std::max(worst, std::abs(double{data.mean[i]} - ref[n * nn::kActionDim + i]));
    }
  }
  EXPECT_LE(worst, 1e-5);
  std::printf("torch golden: max |mean - torch float64| = %.3g over 1000 observations\n", worst);
}

}  // namespace
