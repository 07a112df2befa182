#include "toolchain/cli/mc/episode_record.hpp"

#include <bit>
#include <cstring>

#include "fsw/nn/crc32c.hpp"

namespace syncarm::tools {
namespace {

static_assert(std::endian::native == std::endian::little, "the frame is written little-endian");

// "SMC4": the payload gained the joint-limit truth and the run-time
// assurance counters (SMC3 and older frames are refused, not misread).
constexpr std::uint32_t kMagic = 0x3443'4D53;
constexpr std::size_t kHeader = 8;             // magic, payload length
constexpr std::size_t kTrailer = 4;            // CRC-32C
constexpr std::uint32_t kMaxPayload = 64U << 20;

/// Appends fixed-width little-endian fields. Writer and Reader share one
/// field list (payload() below), so the two directions cannot drift apart.
class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : m_out(out) {}
  template <typename T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t at = m_out.size();
    m_out.resize(at + sizeof v);
    std::memcpy(m_out.data() + at, &v, sizeof v);
  }
  template <typename T>
  void field(const T& v) {
    put(v);
  }
  void field(const bool& b) { put<std::uint8_t>(b ? 1 : 0); }
  void field(const int& v) { put<std::int64_t>(v); }
  template <int N>
  void field(const Eigen::Matrix<double, N, 1>& v) {
    for (int i = 0; i < N; ++i) put(v(i));
  }
  void field(const Eigen::Quaterniond& q) {
    for (double c : {q.w(), q.x(), q.y(), q.z()}) put(c);
  }
  /// A row count, then each row.
  template <typename Row, typename Each>
  void rows(const std::vector<Row>& v, std::size_t, Each each) {
    put<std::uint64_t>(v.size());
    for (const Row& row : v) each(row);
  }

 private:
  std::vector<std::uint8_t>& m_out;
};

/// Reads what Writer wrote; `ok` turns false (and stays) past the end, on a
/// flag other than 0 or 1, or on a row count the bytes left cannot hold.
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : m_in(in) {}
  template <typename T>
  T get() {
    T v{};
    if (m_at + sizeof v > m_in.size()) {
      m_ok = false;
      return v;
    }
    std::memcpy(&v, m_in.data() + m_at, sizeof v);
    m_at += sizeof v;
    return v;
  }
  template <typename T>
  void field(T& v) {
    v = get<T>();
  }
  void field(bool& b) {
    const auto u = get<std::uint8_t>();
    if (u > 1) m_ok = false;
    b = u != 0;
  }
  void field(int& v) { v = static_cast<int>(get<std::int64_t>()); }
  template <int N>
  void field(Eigen::Matrix<double, N, 1>& v) {
    for (int i = 0; i < N; ++i) v(i) = get<double>();
  }
  void field(Eigen::Quaterniond& q) {
    const double w = get<double>(), x = get<double>(), y = get<double>(), z = get<double>();
    q = Eigen::Quaterniond(w, x, y, z);
  }
  template <typename Row, typename Each>
  void rows(std::vector<Row>& v, std::size_t rowBytes, Each each) {
    const auto n = get<std::uint64_t>();
    if (!m_ok || n > left() / rowBytes) {
      m_ok = false;
      return;
    }
    v.resize(n);
    for (Row& row : v) each(row);
  }
  bool ok() const { return m_ok; }
  bool atEnd() const { return m_at == m_in.size(); }
  std::size_t left() const { return m_in.size() - m_at; }

 private:
  std::span<const std::uint8_t> m_in;
  std::size_t m_at = 0;
  bool m_ok = true;
};

constexpr std::size_t kSeriesRowBytes = 8 * (1 + 4 + 2 * gnc::kArmJoints + 3 + 3);
// tick; r0, q_IB, qm, q_IT, goal, q_IG, ee, q_IEE, r_ax, r_tx, theta; known flag; 3 counters;
// clearance and its two place names.
constexpr std::size_t kReplayRowBytes =
    8 + 8 * (3 + 4 + gnc::kArmJoints + 4 + 3 + 4 + 3 + 4 + 3) + 1 + 8 * 3 + 8 + 2 * sizeof(sim::PlaceName);

/// One replay row's fields, in order (docs/icd/mc-journal.md).
template <typename Io, typename Row>
void replayRowFields(Io& io, Row& row) {
  io.field(row.tick);
  io.field(row.r0);
  io.field(row.qIB);
  io.field(row.qm);
  io.field(row.qIT);
  io.field(row.goal);
  io.field(row.qIG);
  io.field(row.ee);
  io.field(row.qIEE);
  for (auto* v : {&row.rAx, &row.rTx, &row.theta}) io.field(*v);
  io.field(row.saturationKnown);
  io.field(row.saturation.baseTorqueTicks);
  io.field(row.saturation.baseForceTicks);
  io.field(row.saturation.jointTorqueTicks);
  io.field(row.clearance);
  io.field(row.clearancePart);
  io.field(row.clearanceBody);
}

/// The payload's fields in order (docs/icd/mc-journal.md): Io is Writer with
/// a const record or Reader with a record to fill.
template <typename Io, typename Record>
void payloadFields(Io& io, Record& r) {
  auto& e = r.summary;
  auto& s = e.success;
  io.field(r.index);
  io.field(e.sample.seed);
  io.field(e.sample.graspPointT);  // x, y, z (z: replay.json's grasp point)
  io.field(e.sample.spinRate);
  io.field(e.sample.spinError);
  io.field(s.success);
  io.field(s.entered);
  io.field(e.terminatedSingular);
  io.field(e.terminatedCollision);
  auto& c = e.clearance;
  for (auto* v : {&c.minClearance, &c.t, &c.contactT}) io.field(*v);
  io.field(c.part);
  io.field(c.body);
  io.field(c.contact);
  io.field(c.selfContact);
  for (auto& v : c.groupMin) io.field(v);
  io.field(c.fclCalls);
  auto& jl = e.jointLimits;
  io.field(jl.ticksOutside);
  io.field(jl.minMargin);
  auto& g = e.rta;
  io.field(g.guarded);
  for (auto* v : {&g.toRecovery, &g.toPrimary, &g.toHold, &g.recoverySteps, &g.fired, &g.holdFired})
    io.field(*v);
  io.field(g.firstSwitchStep);
  for (auto* v : {&s.firstEntryTime, &s.longestInside, &s.totalInside, &s.final.rAx, &s.final.rTx,
                  &s.final.rNorm, &s.final.theta, &e.rewardSum, &e.minSigma})
    io.field(*v);
  io.field(e.steps);
  io.field(e.saturation.baseTorqueTicks);
  io.field(e.saturation.baseForceTicks);
  io.field(e.saturation.jointTorqueTicks);
  io.field(e.saturation.clampedComponents);
  for (auto& v : r.tightPosition) io.field(v);
  for (auto& v : r.tightAngle) io.field(v);
  io.field(e.hash);
  io.rows(r.series, kSeriesRowBytes, [&io](auto& row) {
    for (auto* v : {&row.t, &row.errors.rAx, &row.errors.rTx, &row.errors.rNorm, &row.errors.theta})
      io.field(*v);
    io.field(row.qm);
    io.field(row.command);
    io.field(row.baseAttitudeError);
    io.field(row.reward);
    io.field(row.sigmaMin);
    io.field(row.minClearance);
  });
  io.rows(r.replay, kReplayRowBytes, [&io](auto& row) { replayRowFields(io, row); });
}

std::uint32_t load32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

EpisodeRecord makeRecord(std::uint64_t index, const sim::EpisodeResult& r,
                         std::vector<sim::SeriesRow> series, std::vector<sim::ReplayRow> replay,
                         const sim::EpisodeConfig& ec) {
  EpisodeRecord rec;
  rec.index = index;
  for (std::size_t w = 0; w < kHoldWindowCount; ++w) {
    const int steps = holdSteps(ec, kHoldWindows[w]);
    rec.tightPosition[w] = sim::tightestPosition(r, steps, ec.thresholds.angle);
    rec.tightAngle[w] = sim::tightestAngle(r, steps, ec.thresholds.position);
  }
  rec.summary = r;
  rec.summary.posErr.clear();
  rec.summary.posErr.shrink_to_fit();
  rec.summary.angErr.clear();
  rec.summary.angErr.shrink_to_fit();
  rec.series = std::move(series);
  rec.replay = std::move(replay);
  return rec;
}

void encodeRecord(const EpisodeRecord& r, std::vector<std::uint8_t>& out) {
  const std::size_t start = out.size();
  Writer w(out);
  w.put(kMagic);
  w.put<std::uint32_t>(0);  // length, patched below
  payloadFields(w, r);
  const std::size_t payload = out.size() - start - kHeader;
  const auto length = static_cast<std::uint32_t>(payload);
  std::memcpy(out.data() + start + 4, &length, sizeof length);
  w.put(nn::crc32c(out.data() + start + kHeader, payload));
}

DecodeStatus decodeRecord(std::span<const std::uint8_t> in, EpisodeRecord& r, std::size_t& used) {
  used = 0;
  if (in.size() < kHeader) return DecodeStatus::kTruncated;
  if (load32(in.data()) != kMagic) return DecodeStatus::kBadMagic;
  const std::uint32_t length = load32(in.data() + 4);
  if (length > kMaxPayload) return DecodeStatus::kBadLength;
  if (in.size() < kHeader + length + kTrailer) return DecodeStatus::kTruncated;
  const std::uint8_t* payload = in.data() + kHeader;
  if (nn::crc32c(payload, length) != load32(payload + length)) return DecodeStatus::kBadCrc;
  Reader rd({payload, length});
  r = EpisodeRecord{};
  payloadFields(rd, r);
  if (!rd.ok() || !rd.atEnd()) return DecodeStatus::kBadLength;
  used = kHeader + length + kTrailer;
  return DecodeStatus::kOk;
}

const char* decodeStatusName(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kOk: return "ok";
    case DecodeStatus::kTruncated: return "truncated frame";
    case DecodeStatus::kBadMagic: return "bad magic";
    case DecodeStatus::kBadLength: return "bad length";
    case DecodeStatus::kBadCrc: return "CRC mismatch";
  }
  return "unknown";
}

std::uint64_t campaignHash(std::span<const EpisodeRecord> records) {
  std::vector<std::uint64_t> hashes;
  hashes.reserve(records.size());
  for (const EpisodeRecord& r : records) hashes.push_back(r.summary.hash);
  return sim::campaignHash(hashes);
}

}  // namespace syncarm::tools
