#include "toolchain/cli/mc/episode_record.hpp"

#include <bit>
#include <cstring>

#include "fsw/nn/crc32c.hpp"

namespace syncarm::tools {
namespace {

static_assert(std::endian::native == std::endian::little, "the frame is written little-endian");

// "SMC2": the payload gained the replay rows (SMC1 frames are refused, not misread).
constexpr std::uint32_t kMagic = 0x3243'4D53;
constexpr std::size_t kHeader = 8;             // magic, payload length
constexpr std::size_t kTrailer = 4;            // CRC-32C
constexpr std::uint32_t kMaxPayload = 64U << 20;

/// Appends fixed-width little-endian fields.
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
  void vec(const gnc::ArmVector& v) {
    for (int i = 0; i < v.size(); ++i) put(v(i));
  }
  void vec3(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) put(v(i));
  }
  void quat(const Eigen::Quaterniond& q) {
    for (double c : {q.w(), q.x(), q.y(), q.z()}) put(c);
  }

 private:
  std::vector<std::uint8_t>& m_out;
};

/// Reads what Writer wrote; `ok` turns false (and stays) past the end.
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
  void vec(gnc::ArmVector& v) {
    for (int i = 0; i < v.size(); ++i) v(i) = get<double>();
  }
  void vec3(Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) v(i) = get<double>();
  }
  void quat(Eigen::Quaterniond& q) {
    const double w = get<double>(), x = get<double>(), y = get<double>(), z = get<double>();
    q = Eigen::Quaterniond(w, x, y, z);
  }
  bool ok() const { return m_ok; }
  bool atEnd() const { return m_at == m_in.size(); }
  std::size_t left() const { return m_in.size() - m_at; }

 private:
  std::span<const std::uint8_t> m_in;
  std::size_t m_at = 0;
  bool m_ok = true;
};

constexpr std::size_t kSeriesRowBytes = 8 * (1 + 4 + 2 * gnc::kArmJoints + 3 + 2);
// tick; r0, q_IB, qm, q_IT, goal, q_IG, ee, q_IEE, r_ax, r_tx, theta; known flag; 3 counters.
constexpr std::size_t kReplayRowBytes =
    8 + 8 * (3 + 4 + gnc::kArmJoints + 4 + 3 + 4 + 3 + 4 + 3) + 1 + 8 * 3;

void putReplay(Writer& w, const std::vector<sim::ReplayRow>& rows) {
  w.put<std::uint64_t>(rows.size());
  for (const sim::ReplayRow& row : rows) {
    w.put(row.tick);
    w.vec3(row.r0);
    w.quat(row.qIB);
    w.vec(row.qm);
    w.quat(row.qIT);
    w.vec3(row.goal);
    w.quat(row.qIG);
    w.vec3(row.ee);
    w.quat(row.qIEE);
    for (double v : {row.rAx, row.rTx, row.theta}) w.put(v);
    w.put<std::uint8_t>(row.saturationKnown);
    w.put(row.saturation.baseTorqueTicks);
    w.put(row.saturation.baseForceTicks);
    w.put(row.saturation.jointTorqueTicks);
  }
}

bool getReplay(Reader& rd, std::vector<sim::ReplayRow>& rows) {
  const auto n = rd.get<std::uint64_t>();
  if (!rd.ok() || n > rd.left() / kReplayRowBytes) return false;
  rows.resize(n);
  for (sim::ReplayRow& row : rows) {
    row.tick = rd.get<std::int64_t>();
    rd.vec3(row.r0);
    rd.quat(row.qIB);
    rd.vec(row.qm);
    rd.quat(row.qIT);
    rd.vec3(row.goal);
    rd.quat(row.qIG);
    rd.vec3(row.ee);
    rd.quat(row.qIEE);
    for (double* v : {&row.rAx, &row.rTx, &row.theta}) *v = rd.get<double>();
    const auto known = rd.get<std::uint8_t>();
    if (known > 1) return false;  // strict: a flag is 0 or 1
    row.saturationKnown = known != 0;
    row.saturation.baseTorqueTicks = rd.get<std::uint64_t>();
    row.saturation.baseForceTicks = rd.get<std::uint64_t>();
    row.saturation.jointTorqueTicks = rd.get<std::uint64_t>();
  }
  return rd.ok();
}

void putPayload(Writer& w, const EpisodeRecord& r) {
  const sim::EpisodeResult& e = r.summary;
  const gnc::SuccessReport& s = e.success;
  w.put(r.index);
  w.put(e.sample.seed);
  w.put(e.sample.graspPointT.x());
  w.put(e.sample.graspPointT.y());
  w.put(e.sample.graspPointT.z());  // replay.json's grasp point
  w.put(e.sample.spinRate);
  w.put(e.sample.spinError);
  w.put<std::uint8_t>(s.success);
  w.put<std::uint8_t>(s.entered);
  w.put<std::uint8_t>(e.terminatedSingular);
  for (double v : {s.firstEntryTime, s.longestInside, s.totalInside, s.final.rAx, s.final.rTx,
                   s.final.rNorm, s.final.theta, e.rewardSum, e.minSigma})
    w.put(v);
  w.put<std::int64_t>(e.steps);
  w.put(e.saturation.baseTorqueTicks);
  w.put(e.saturation.baseForceTicks);
  w.put(e.saturation.jointTorqueTicks);
  w.put(e.saturation.clampedComponents);
  for (double v : r.tightPosition) w.put(v);
  for (double v : r.tightAngle) w.put(v);
  w.put(e.hash);
  w.put<std::uint64_t>(r.series.size());
  for (const sim::SeriesRow& row : r.series) {
    for (double v : {row.t, row.errors.rAx, row.errors.rTx, row.errors.rNorm, row.errors.theta})
      w.put(v);
    w.vec(row.qm);
    w.vec(row.command);
    for (int i = 0; i < 3; ++i) w.put(row.baseAttitudeError(i));
    w.put(row.reward);
    w.put(row.sigmaMin);
  }
  putReplay(w, r.replay);
}

bool getPayload(Reader& rd, EpisodeRecord& r) {
  sim::EpisodeResult& e = r.summary;
  gnc::SuccessReport& s = e.success;
  r.index = rd.get<std::uint64_t>();
  e.sample.seed = rd.get<std::uint64_t>();
  e.sample.graspPointT.x() = rd.get<double>();
  e.sample.graspPointT.y() = rd.get<double>();
  e.sample.graspPointT.z() = rd.get<double>();
  e.sample.spinRate = rd.get<double>();
  e.sample.spinError = rd.get<double>();
  s.success = rd.get<std::uint8_t>() != 0;
  s.entered = rd.get<std::uint8_t>() != 0;
  e.terminatedSingular = rd.get<std::uint8_t>() != 0;
  for (double* v : {&s.firstEntryTime, &s.longestInside, &s.totalInside, &s.final.rAx,
                    &s.final.rTx, &s.final.rNorm, &s.final.theta, &e.rewardSum, &e.minSigma})
    *v = rd.get<double>();
  e.steps = static_cast<int>(rd.get<std::int64_t>());
  e.saturation.baseTorqueTicks = rd.get<std::uint64_t>();
  e.saturation.baseForceTicks = rd.get<std::uint64_t>();
  e.saturation.jointTorqueTicks = rd.get<std::uint64_t>();
  e.saturation.clampedComponents = rd.get<std::uint64_t>();
  for (double& v : r.tightPosition) v = rd.get<double>();
  for (double& v : r.tightAngle) v = rd.get<double>();
  e.hash = rd.get<std::uint64_t>();
  const auto rows = rd.get<std::uint64_t>();
  if (!rd.ok() || rows > rd.left() / kSeriesRowBytes) return false;
  r.series.resize(rows);
  for (sim::SeriesRow& row : r.series) {
    for (double* v : {&row.t, &row.errors.rAx, &row.errors.rTx, &row.errors.rNorm,
                      &row.errors.theta})
      *v = rd.get<double>();
    rd.vec(row.qm);
    rd.vec(row.command);
    for (int i = 0; i < 3; ++i) row.baseAttitudeError(i) = rd.get<double>();
    row.reward = rd.get<double>();
    row.sigmaMin = rd.get<double>();
  }
  return getReplay(rd, r.replay) && rd.ok() && rd.atEnd();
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
  putPayload(w, r);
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
  if (!getPayload(rd, r)) return DecodeStatus::kBadLength;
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
