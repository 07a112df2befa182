#include "toolchain/cli/mc/campaign_manifest.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "fsw/nn/crc32c.hpp"

namespace syncarm::tools {
namespace {

namespace fs = std::filesystem;

std::string manifestPath(const std::string& dir) { return dir + "/campaign.json"; }

nlohmann::json toJson(const CampaignManifest& m) {
  return {{"guidance", m.guidance},          {"campaign", m.campaign},
          {"seed", m.seed},                  {"episodes", m.episodes},
          {"series_episodes", m.seriesEpisodes}, {"series_stride", m.seriesStride},
          {"plant_substeps", m.plantSubsteps},   {"config_crc32c", m.configCrc},
          {"image_crc32c", m.imageCrc},          {"flight_crc32c", m.flightCrc},
          {"rta", m.rta},                        {"policy_noise", m.policyNoise}};
}

void writeTo(const std::string& path, const CampaignManifest& m) {
  std::ofstream out(path);
  out << toJson(m).dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

std::uint32_t fileCrc(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                        std::istreambuf_iterator<char>()};
  return nn::crc32c(bytes.data(), bytes.size());
}

void checkManifest(const std::string& dir, const CampaignManifest& m) {
  std::ifstream in(manifestPath(dir));
  if (!in) throw std::runtime_error(manifestPath(dir) + " is missing: no campaign started in " + dir);
  nlohmann::json disk;
  try {
    disk = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(manifestPath(dir) + ": " + e.what());
  }
  const nlohmann::json want = toJson(m);
  for (const auto& [key, value] : want.items()) {
    if (!disk.contains(key) || disk[key] != value) {
      throw std::runtime_error(dir + " holds another campaign: " + key + " is " +
                               (disk.contains(key) ? disk[key].dump() : "missing") +
                               " there, " + value.dump() + " in this run");
    }
  }
}

void claimManifest(const std::string& dir, const CampaignManifest& m) {
  fs::create_directories(dir);
  const std::string tmp = manifestPath(dir) + ".tmp." + std::to_string(::getpid());
  writeTo(tmp, m);
  // link() fails if the name exists: exactly one process's manifest wins.
  if (::link(tmp.c_str(), manifestPath(dir).c_str()) != 0 && errno != EEXIST) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot create " + manifestPath(dir));
  }
  std::remove(tmp.c_str());
  checkManifest(dir, m);
}

void writeManifest(const std::string& dir, const CampaignManifest& m) {
  fs::create_directories(dir);
  writeTo(manifestPath(dir), m);
}

}  // namespace syncarm::tools
