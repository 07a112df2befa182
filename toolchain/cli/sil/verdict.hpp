#pragma once
// The launcher's verdict (issue 15): the SIL episode against the in-process
// reference runner, field by field, to the bit. Over DDS joints the
// reference is exact; over the CAN joint path it is the reference with the
// CAN codec's quantization (canJointQuantization()), which the SIL equals to
// the bit as well (tests/sil/can). So "bit-identical" only when every
// compared field is equal to the bit, "differs" otherwise, with each
// differing field and both values. Ground side.
#include <string>
#include <vector>

#include "sim/mc/episode.hpp"
#include "syncarm.h"

namespace syncarm::tools {

/// The CAN joint path as the reference runner's joint-path model: TPDO1
/// position and rate, RPDO1 torque, each rounded through the codec's counts
/// (fsw/canopen/codec.hpp), saturating as the drives do.
sim::JointPathModel canJointQuantization();

/// One field where the SIL and the reference differ, both values printed
/// exactly (doubles with 17 significant digits, the hash in hex).
struct Difference {
  std::string field;
  std::string sil;
  std::string reference;
};

/// Every compared field that differs: state hash, agent steps, success,
/// entered, first entry, longest and total inside, reward sum, min sigma,
/// final r~_ax, r~_tx, theta~, singular stop. Empty: bit-identical.
std::vector<Difference> compareWithReference(const syncarm_msg_EpisodeStatus& s,
                                             const sim::EpisodeResult& ref);

/// The verdict lines: "SIL == <what> (bits)  bit-identical", or "... differs"
/// followed by one line per difference. `quantized`: the reference is the
/// CAN-quantized one.
std::string verdictText(const std::vector<Difference>& d, bool quantized);

}  // namespace syncarm::tools
