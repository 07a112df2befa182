#include "toolchain/cli/sil/result_file.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace syncarm::tools {
namespace {

/// `s` as a JSON string literal (paths and field names: quotes, backslashes, control bytes).
std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof(b), "\\u%04x", c);
      o += b;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

/// A hash as a quoted 16-digit hex string (as the table prints it; no JSON number holds 64 bits).
std::string hexHash(std::uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof(b), "\"%016llx\"", static_cast<unsigned long long>(v));
  return b;
}

std::string exact(double v) {
  char b[40];
  std::snprintf(b, sizeof(b), "%.17g", v);
  return b;
}

}  // namespace

std::string resultJson(const RunInfo& info, const syncarm_msg_EpisodeStatus& r,
                       std::uint64_t tmHash, std::size_t frames, const sim::EpisodeResult* ref,
                       const std::vector<Difference>& differences) {
  std::string j = "{\n";
  const auto field = [&](const char* k, const std::string& v, bool last = false) {
    j += std::string("  ") + quoted(k) + ": " + v + (last ? "\n" : ",\n");
  };
  field("fsw_arch", quoted(info.fswArch));
  field("fsw_emulated", info.fswEmulated ? "true" : "false");
  field("fsw_command", quoted(info.fswCommand));
  field("joint_bus", quoted(info.jointBus));
  field("seed", std::to_string(info.seed));
  field("campaign", quoted(info.campaign));
  field("guidance", quoted(info.guidance));
  field("episode_state", quoted(r.state == 2 ? "done" : "aborted"));
  field("steps", std::to_string(r.steps));
  field("state_hash", hexHash(r.hash));
  field("reward_sum", exact(r.reward_sum));
  field("success", r.success != 0 ? "true" : "false");
  field("telemetry_hash", hexHash(tmHash));
  field("telemetry_frames", std::to_string(frames));
  field("wall_s", exact(r.wall_s));
  field("resends", std::to_string(r.resends));
  if (ref != nullptr) {
    field("reference_state_hash", hexHash(ref->hash));
    field("reference_steps", std::to_string(ref->steps));
  } else {
    field("reference_state_hash", "null");
    field("reference_steps", "null");
  }
  field("verdict", quoted(ref == nullptr        ? "none"
                          : differences.empty() ? "bit-identical"
                                                : "differs"));
  std::string d = "[";
  for (std::size_t i = 0; i < differences.size(); ++i) {
    const Difference& x = differences[i];
    d += (i == 0 ? "\n    {" : ",\n    {") + quoted("field") + ": " + quoted(x.field) + ", " +
         quoted("sil") + ": " + quoted(x.sil) + ", " + quoted("reference") + ": " +
         quoted(x.reference) + "}";
  }
  d += differences.empty() ? "]" : "\n  ]";
  field("differences", d, true);
  return j + "}\n";
}

void writeResultJson(const std::string& path, const RunInfo& info,
                     const syncarm_msg_EpisodeStatus& r, std::uint64_t tmHash, std::size_t frames,
                     const sim::EpisodeResult* ref) {
  const std::vector<Difference> d =
      ref != nullptr ? compareWithReference(r, *ref) : std::vector<Difference>{};
  std::ofstream f(path);
  if (!(f << resultJson(info, r, tmHash, frames, ref, d)))
    throw std::runtime_error("cannot write " + path);
}

}  // namespace syncarm::tools
