#pragma once
// Runs a campaign's pending episodes over every rank of the world, each rank
// on its own --jobs threads. Rank 0 hands out episode indices one at a time
// (dynamic balancing: a slow episode holds up one thread, not a whole static
// share) and receives every finished record; the results do not depend on
// which rank or thread ran an episode (sim/mc/campaign.hpp).

#include <functional>
#include <vector>

#include "toolchain/cli/mc/episode_record.hpp"
#include "toolchain/cli/mc/mpi_world.hpp"

namespace syncarm::tools {

/// Called on rank 0 for every finished episode, one call at a time.
using RecordSink = std::function<void(EpisodeRecord&&)>;

/// What rank 0 spent on the other ranks (the scaling model's constants).
struct DispatchStats {
  int remoteRecords = 0;             ///< episodes received from other ranks
  std::uint64_t bytesReceived = 0;   ///< their framed records
  double serviceSeconds = 0.0;       ///< rank 0's main thread: receive, decode, sink, reply
};

/// `pending`: the indices to run (rank 0's list counts; other ranks pass
/// any). Returns when every pending episode is in the sink (rank 0) or when
/// rank 0 has no more work (other ranks). Throws on a local failure.
DispatchStats dispatchEpisodes(const World& world, const sim::ScenarioConfig& cfg,
                      const sim::EpisodeConfig& ec, const sim::CampaignSpec& spec,
                      const sim::GuidanceFactory& makeGuidance, const std::vector<int>& pending,
                      const RecordSink& sink);

}  // namespace syncarm::tools
