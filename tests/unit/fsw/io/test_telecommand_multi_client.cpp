// Three ground clients and 10,000 random telecommands (seeded: the same
// stream every run), interleaved, with resends, reused seqs carrying other
// commands, stale seqs, PINGs, malformed fields and source 0, checked one by
// one against a reference model written here from docs/icd/dds.md
// § Telecommands (a std::map per source, its own field checks and its own
// digest from the ICD's byte layout). A wrong ack is one that names another
// source, seq, kind or digest, a resend answered with anything but the
// original ack, a status other than the model's, an execution the model did
// not expect, or a wrong last_seq. The test asserts 0 wrong acks, and that
// every case occurred often enough to mean something.
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <string>

#include "tests/unit/fsw/io/telecommand_fixture.hpp"

namespace syncarm::io::test {
namespace {

/// What the model keeps of a command: the fields that make it "the same command".
struct Cmd {
  std::uint32_t source = 0, seq = 0, arg0 = 0, crc = 0, length = 0;
  std::uint8_t kind = 0;
  std::vector<std::uint8_t> data;  // data[0 .. length)
  bool operator==(const Cmd&) const = default;
};

struct ModelSource {
  std::uint32_t lastSeq = 0;  // 0: nothing executed yet
  Cmd last;
  syncarm_msg_TelecommandAck lastAck{};
};

// ICD § Telecommands, field checks in the ICD's order (status numbers of the ICD).
std::uint16_t modelFieldStatus(const Cmd& c) {
  constexpr std::uint16_t kOk = 0, kKind = 3, kArg = 4, kLen = 5;
  if (c.length > 4096) return kLen;
  switch (c.kind) {
    case 1:  // MODE
      if (c.arg0 > 2 || c.crc != 0) return kArg;
      return c.length == 0 ? kOk : kLen;
    case 2:  // BEGIN_UPLOAD
      if (c.crc != 0) return kArg;
      return c.length == 0 ? kOk : kLen;
    case 3:  // CHUNK: the table service's checks
      return kOk;
    case 4:
    case 5:
    case 6:
    case 7:
      if (c.arg0 != 0 || c.crc != 0) return kArg;
      return c.length == 0 ? kOk : kLen;
    default:
      return kKind;
  }
}

// ICD § Digest: CRC-32C of run_id, source, seq, arg0, crc, length (LE), kind, data.
std::uint32_t modelDigest(std::uint32_t runId, const Cmd& c) {
  std::vector<std::uint8_t> b;
  for (const std::uint32_t v : {runId, c.source, c.seq, c.arg0, c.crc, c.length}) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  b.push_back(c.kind);
  b.insert(b.end(), c.data.begin(), c.data.end());
  return nn::crc32c(b.data(), b.size());
}

class TelecommandMultiClient : public TelecommandFixture {
 protected:
  std::uint64_t rnd() { return m_rng(); }
  bool chance(int percent) { return static_cast<int>(rnd() % 100) < percent; }

  /// A random command (kind, arguments, data), sometimes malformed.
  Cmd randomCommand(std::uint32_t source, std::uint32_t seq) {
    static constexpr std::uint8_t kKinds[] = {1, 1, 1, 1, 2, 3, 3, 4, 5, 6, 0, 8, 200};
    Cmd c;
    c.source = source;
    c.seq = seq;
    c.kind = kKinds[rnd() % std::size(kKinds)];
    if (c.kind == 1) c.arg0 = static_cast<std::uint32_t>(rnd() % 4);  // 3: bad
    if (c.kind == 2) c.arg0 = 64 + static_cast<std::uint32_t>(rnd() % 4000);
    if (c.kind == 3) {
      c.length = 1 + static_cast<std::uint32_t>(rnd() % 16);
      for (std::uint32_t i = 0; i < c.length; ++i)
        c.data.push_back(static_cast<std::uint8_t>(rnd()));
      c.crc = chance(80) ? nn::crc32c(c.data.data(), c.data.size()) : 0x1234u;
    }
    if (chance(4)) c.crc ^= 0x00010000u;                             // a CRC where none goes
    if (chance(3)) c.arg0 += 1;                                      // an argument where none goes
    if (c.kind != 3 && chance(4)) c.length = chance(50) ? 8 : 5000;  // data where none goes
    // The data a command carries: data[0 .. min(length, 4096)) (ICD § Digest).
    if (c.kind != 3) c.data.assign(std::min<std::uint32_t>(c.length, 4096), 0xC3);
    return c;
  }

  void toSample(const Cmd& c, syncarm_msg_Telecommand& tc) const {
    makeTc(tc, kRunId, c.seq, TcKind::kMode, c.arg0, c.source);
    tc.kind = c.kind;
    tc.crc = c.crc;
    tc.length = c.length;
    std::copy(c.data.begin(), c.data.end(), tc.data);
  }

  /// The model's answer: the status (nullopt: executed, its status not
  /// predicted beyond ok / mode-rejected / table-rejected) and whether the
  /// command is a resend of the source's last executed one.
  struct Prediction {
    std::optional<std::uint16_t> status;
    bool resend = false;
  };
  static Prediction predict(const Cmd& c, bool known, const ModelSource& ms) {
    const std::uint32_t last = known ? ms.lastSeq : 0;
    if (c.source == 0) return {8, false};  // bad-source
    if (c.kind == 7) return {modelFieldStatus(c), false};
    if (known && c.seq == last && c.seq != 0) {
      const bool same = c == ms.last;
      return {same ? ms.lastAck.status : std::uint16_t{10}, same};  // 10: seq-reused
    }
    if (c.seq == 0) return {1, false};
    if (c.seq < last) return {2, false};
    if (modelFieldStatus(c) != 0) return {modelFieldStatus(c), false};
    return {};
  }
  static const char* caseName(const Cmd& c, const Prediction& p) {
    if (c.source == 0) return "bad-source";
    if (c.kind == 7) return "ping";
    if (p.resend) return "resend";
    if (!p.status) return "executed";
    if (*p.status == 10) return "seq-reused";
    if (*p.status == 2) return "stale";
    return *p.status == 1 ? "bad-seq" : "bad-field";
  }

  /// One command through handler and model; true when the ack is right.
  bool step(const Cmd& c) {
    toSample(c, m_tc);
    const std::uint32_t acc = m_rig->handler.accepted(), rej = m_rig->handler.rejected();
    const std::size_t evs = m_rig->events.size();
    std::memset(&m_ack, 0x5A, sizeof(m_ack));
    const TcResult r = send(m_tc);

    const bool known = c.source != 0 && m_model.count(c.source) != 0;
    ModelSource ms = known ? m_model[c.source] : ModelSource{};
    const std::uint32_t last = known ? ms.lastSeq : 0;
    const Prediction want = predict(c, known, ms);
    const std::optional<std::uint16_t> status = want.status;
    const bool resend = want.resend, executes = !status.has_value();
    ++m_cases[caseName(c, want)];

    bool ok = r.reply && m_ack.run_id == kRunId && m_ack.source == c.source && m_ack.seq == c.seq &&
              m_ack.kind == c.kind && m_ack.digest == modelDigest(kRunId, c);
    if (resend) {
      ok = ok && std::memcmp(&m_ack, &ms.lastAck, sizeof(m_ack)) == 0 && !r.modeCommanded &&
           !r.shutdown && m_rig->handler.accepted() == acc && m_rig->handler.rejected() == rej &&
           m_rig->events.size() == evs;
    } else if (executes) {
      const std::uint16_t s = m_ack.status;
      const bool table = c.kind >= 2 && c.kind <= 5;
      ok = ok && (s == 0 || (c.kind == 1 && s == 6) || (table && s == 7)) &&
           m_ack.accepted == (s == 0 ? 1 : 0) && m_ack.last_seq == c.seq &&
           r.modeCommanded == (c.kind == 1 && s == 0) && r.shutdown == (c.kind == 6 && s == 0) &&
           m_rig->events.size() == evs + 1;
      ms.lastSeq = c.seq;
      ms.last = c;
      ms.lastAck = m_ack;
      if (r.modeCommanded) tick();
    } else {
      const bool source = *status == 8 || *status == 10;
      ok = ok && m_ack.status == *status && m_ack.accepted == (*status == 0 ? 1 : 0) &&
           m_ack.last_seq == last && !r.modeCommanded && !r.shutdown &&
           (*status == 0 ? m_rig->handler.rejected() == rej
                         : m_rig->handler.rejected() == rej + 1) &&
           m_rig->handler.accepted() == acc &&
           m_rig->events.size() == evs + (*status == 0 ? 0
                                          : source     ? 2
                                                       : 1);
    }
    if (executes) m_model[c.source] = ms;  // a source is known once it has executed a command
    return ok;
  }

  std::mt19937_64 m_rng{20261216};
  std::map<std::uint32_t, ModelSource> m_model;
  std::map<std::string, int> m_cases;
};

TEST_F(TelecommandMultiClient, ThreeClientsTenThousandRandomCommandsZeroWrongAcks) {
  constexpr std::uint32_t kSources[] = {0x11, 0x2222, 0x7FFFFFFF};
  std::map<std::uint32_t, Cmd> lastSent;
  std::map<std::uint32_t, std::uint32_t> highestSent;
  int wrong = 0;
  for (int i = 0; i < 10'000; ++i) {
    const std::uint32_t src = chance(2) ? 0 : kSources[rnd() % 3];
    const auto known = m_model.find(src);
    const std::uint32_t last = known != m_model.end() ? known->second.lastSeq : 0;
    const int pick = static_cast<int>(rnd() % 100);
    Cmd c;
    if (pick < 20 && lastSent.count(src) != 0) {
      c = lastSent[src];  // a resend of exactly what was sent last
    } else if (pick < 32 && last > 0) {
      c = randomCommand(src, last);  // the last executed seq, (almost always) another command
    } else if (pick < 40 && last > 0) {
      c = randomCommand(src, static_cast<std::uint32_t>(rnd() % last));  // stale (0: bad-seq)
    } else if (pick < 43) {
      c = randomCommand(src, 0);  // bad-seq (a PING's seq 0 is another case)
    } else if (pick < 49) {
      c = randomCommand(src, static_cast<std::uint32_t>(rnd() % 3 == 0 ? 0 : rnd() % 1000));
      c.kind = 7;
      c.arg0 = chance(90) ? 0 : 1;
      if (chance(90)) c.crc = 0;
      if (chance(90)) {
        c.length = 0;
        c.data.clear();
      }
    } else {
      c = randomCommand(
          src, std::max(last, highestSent[src]) + 1 + static_cast<std::uint32_t>(rnd() % 2));
    }
    lastSent[src] = c;
    highestSent[src] = std::max(highestSent[src], c.seq);
    if (!step(c)) {
      ++wrong;
      if (wrong <= 5) {
        ADD_FAILURE() << "command " << i << ": source " << c.source << " seq " << c.seq << " kind "
                      << int(c.kind) << " arg0 " << c.arg0 << " length " << c.length
                      << " -> ack source " << m_ack.source << " seq " << m_ack.seq << " kind "
                      << int(m_ack.kind) << " status " << m_ack.status << " (" << m_ack.reason
                      << ") last_seq " << m_ack.last_seq;
      }
    }
  }
  EXPECT_EQ(wrong, 0);
  std::string summary;
  for (const auto& [name, n] : m_cases) summary += name + " " + std::to_string(n) + ", ";
  std::printf("[multi-client] 10000 commands, %d wrong acks: %s\n", wrong, summary.c_str());
  // Every case occurred often enough to mean something.
  for (const char* k : {"executed", "resend", "seq-reused", "stale", "bad-seq", "bad-field", "ping",
                        "bad-source"}) {
    EXPECT_GE(m_cases[k], 100) << k;
  }
  EXPECT_EQ(m_model.size(), 3u);
}

}  // namespace
}  // namespace syncarm::io::test
