#include "toolchain/cli/mc/episode_dispatch.hpp"

#include <chrono>
#include <exception>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>

#if SYNCARM_MC_MPI
#include <mpi.h>
#endif

namespace syncarm::tools {
namespace {

/// Rank 0's work list and record sink, shared by its own threads and its MPI server.
class Coordinator {
 public:
  Coordinator(const std::vector<int>& pending, const RecordSink& sink)
      : m_pending(pending), m_sink(sink) {}
  int next() {
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_at < m_pending.size() ? m_pending[m_at++] : -1;
  }
  void finished(EpisodeRecord&& r) {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_sink(std::move(r));
  }

 private:
  std::mutex m_mutex;
  const std::vector<int>& m_pending;
  std::size_t m_at = 0;
  const RecordSink& m_sink;
};

void runLocal(const sim::ScenarioConfig& cfg, const sim::EpisodeConfig& ec,
              const sim::CampaignSpec& spec, const sim::GuidanceFactory& makeGuidance,
              Coordinator& c) {
  sim::runEpisodes(
      cfg, ec, spec, makeGuidance, [&c] { return c.next(); },
      [&](int i, sim::EpisodeResult&& r, std::vector<sim::SeriesRow>&& series,
          std::vector<sim::ReplayRow>&& replay) {
        c.finished(makeRecord(static_cast<std::uint64_t>(i), r, std::move(series),
                              std::move(replay), ec));
      });
}

#if SYNCARM_MC_MPI
constexpr int kTagRequest = 1;  // rank > 0 -> 0: the last record (or nothing), asking for work
constexpr int kTagAssign = 2;   // 0 -> rank: the next index, -1 for none
// MPI's blocking calls spin on a core; the ranks share cores (oversubscribed),
// so waits poll with a short sleep instead. Episodes take ~1 s: 0.5 ms is noise.
constexpr auto kPoll = std::chrono::microseconds(500);

void waitFor(MPI_Request& req) {
  int done = 0;
  for (MPI_Test(&req, &done, MPI_STATUS_IGNORE); !done; MPI_Test(&req, &done, MPI_STATUS_IGNORE)) {
    std::this_thread::sleep_for(kPoll);
  }
}

/// Rank 0's main thread: answers every remote thread until each has had its -1.
void serveRemotes(Coordinator& c, int remoteThreads, DispatchStats& stats) {
  using Clock = std::chrono::steady_clock;
  std::vector<std::uint8_t> bytes;
  for (int byes = 0; byes < remoteThreads;) {
    MPI_Status st;
    int any = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &any, &st);
    if (!any) {
      std::this_thread::sleep_for(kPoll);
      continue;
    }
    const Clock::time_point t0 = Clock::now();
    int count = 0;
    MPI_Get_count(&st, MPI_BYTE, &count);
    bytes.resize(static_cast<std::size_t>(count));
    MPI_Recv(bytes.data(), count, MPI_BYTE, st.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (count > 0) {
      EpisodeRecord r;
      std::size_t used = 0;
      const DecodeStatus s = decodeRecord(bytes, r, used);
      if (s != DecodeStatus::kOk || used != bytes.size()) {
        throw std::runtime_error("bad record from rank " + std::to_string(st.MPI_SOURCE) + " (" +
                                 decodeStatusName(s) + ")");
      }
      c.finished(std::move(r));
      ++stats.remoteRecords;
      stats.bytesReceived += static_cast<std::uint64_t>(count);
    }
    const int index = c.next();
    MPI_Send(&index, 1, MPI_INT, st.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD);
    if (index < 0) ++byes;
    stats.serviceSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
}

/// A rank > 0: its threads take turns to hand in a record and fetch the next index.
void runRemote(const sim::ScenarioConfig& cfg, const sim::EpisodeConfig& ec,
               const sim::CampaignSpec& spec, const sim::GuidanceFactory& makeGuidance) {
  std::mutex mpiMutex;
  thread_local std::vector<std::uint8_t> handIn;  // this thread's finished record, framed
  auto next = [&]() {
    const std::lock_guard<std::mutex> lock(mpiMutex);
    MPI_Send(handIn.data(), static_cast<int>(handIn.size()), MPI_BYTE, 0, kTagRequest,
             MPI_COMM_WORLD);
    handIn.clear();
    int index = -1;
    MPI_Request req;
    MPI_Irecv(&index, 1, MPI_INT, 0, kTagAssign, MPI_COMM_WORLD, &req);
    waitFor(req);
    return index;
  };
  auto done = [&](int i, sim::EpisodeResult&& r, std::vector<sim::SeriesRow>&& series,
                  std::vector<sim::ReplayRow>&& replay) {
    encodeRecord(
        makeRecord(static_cast<std::uint64_t>(i), r, std::move(series), std::move(replay), ec),
        handIn);
  };
  sim::runEpisodes(cfg, ec, spec, makeGuidance, next, done);
}
#endif

}  // namespace

DispatchStats dispatchEpisodes(const World& world, const sim::ScenarioConfig& cfg,
                      const sim::EpisodeConfig& ec, const sim::CampaignSpec& spec,
                      const sim::GuidanceFactory& makeGuidance, const std::vector<int>& pending,
                      const RecordSink& sink) {
  // runEpisodes starts min(jobs, episodes) threads: the count rank 0 waits for.
  sim::CampaignSpec threads = spec;
  threads.jobs = std::max(1, std::min(spec.jobs, spec.episodes));
  DispatchStats stats;
  if (world.size == 1) {
    Coordinator c(pending, sink);
    runLocal(cfg, ec, threads, makeGuidance, c);
    return stats;
  }
#if SYNCARM_MC_MPI
  // Every thread of a rank > 0 gets one -1 at the end: rank 0 counts them.
  int jobs = threads.jobs;
  std::vector<int> jobsPerRank(static_cast<std::size_t>(world.size));
  MPI_Gather(&jobs, 1, MPI_INT, jobsPerRank.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (world.rank != 0) {
    runRemote(cfg, ec, threads, makeGuidance);
    return stats;
  }
  Coordinator c(pending, sink);
  std::exception_ptr localFailure;
  std::thread local([&] {
    try {
      runLocal(cfg, ec, threads, makeGuidance, c);
    } catch (...) {
      localFailure = std::current_exception();
    }
  });
  try {
    serveRemotes(c, std::accumulate(jobsPerRank.begin() + 1, jobsPerRank.end(), 0), stats);
  } catch (...) {
    local.join();
    throw;
  }
  local.join();
  if (localFailure) std::rethrow_exception(localFailure);
  return stats;
#else
  (void)ec;
  throw std::runtime_error("a world of several ranks without MPI");
#endif
}

}  // namespace syncarm::tools
