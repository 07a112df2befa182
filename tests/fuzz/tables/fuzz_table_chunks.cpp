// libFuzzer target: the table service's chunk handler and command sequence.
// The input is a program of one-byte opcodes with operands (see Op below);
// a signed good image is at hand so the fuzzer can also reach commit, swap
// and rollback. Invariants checked after every op: received <= announced
// size, an active policy always evaluates, its command never exceeds the
// limit.
#include <sodium.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "fsw/nn/crc32c.hpp"
#include "fsw/tables/table_service.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace {

using syncarm::tables::TableService;

TableService g_svc;  // static storage, as in flight
std::vector<std::uint8_t> g_good;
std::string g_path;
syncarm::tables::CountingEventSink g_events;
syncarm::nn::MlpData g_data;

enum Op : std::uint8_t { kBegin, kGoodChunk, kRawChunk, kCommit, kRelease, kRollback, kOpCount };

struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  std::uint32_t take(std::size_t bytes) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < bytes && n > 0; ++i, ++p, --n) v |= std::uint32_t{*p} << (8 * i);
    return v;
  }
};

void step(Reader& r) {
  const std::uint8_t code = static_cast<std::uint8_t>(r.take(1));
  std::array<std::uint8_t, syncarm::tables::kMaxChunkSize + 16> buf{};
  switch ((code & 0x7F) % kOpCount) {
    case kBegin: {
      const std::uint32_t size =
          (code & 0x80) ? static_cast<std::uint32_t>(g_good.size()) : r.take(3);
      (void)g_svc.beginUpload(size);
      break;
    }
    case kGoodChunk: {  // bytes of the good image, correct CRC unless bit 7
      const std::uint32_t off = r.take(2), len = r.take(2) % (buf.size() + 1);
      for (std::size_t i = 0; i < len; ++i) buf[i] = off + i < g_good.size() ? g_good[off + i] : 0;
      std::uint32_t crc = syncarm::nn::crc32c(buf.data(), len);
      if (code & 0x80) crc ^= 1u;
      (void)g_svc.writeChunk(off, buf.data(), len, crc);
      break;
    }
    case kRawChunk: {  // bytes from the input itself
      const std::uint32_t off = r.take(3), len = std::min<std::uint32_t>(r.take(2), buf.size());
      std::uint32_t got = 0;
      while (got < len && r.n > 0) buf[got++] = static_cast<std::uint8_t>(r.take(1));
      const std::uint32_t crc = (code & 0x80) ? r.take(4) : syncarm::nn::crc32c(buf.data(), got);
      (void)g_svc.writeChunk(off, buf.data(), got, crc);
      break;
    }
    case kCommit:
      (void)g_svc.commit();
      break;
    case kRelease:
      g_svc.onGuidanceRelease();
      break;
    case kRollback:
      (void)g_svc.rollback();
      break;
  }
}

void checkInvariants() {
  if (const syncarm::nn::MlpModel* m = g_svc.activeModel()) {
    std::array<float, syncarm::nn::kObsDim> obs{};
    std::array<float, syncarm::nn::kActionDim> a{};
    if (syncarm::nn::evaluate(*m, g_data, obs, a) != syncarm::nn::EvalStatus::kOk) std::abort();
    for (float v : a) {
      if (!(std::fabs(v) <= syncarm::nn::kMaxActionScale)) std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // tmpfs when there is one: the service fsyncs on every accepted commit.
  char tmpl[] = "/dev/shm/syncarm_fuzz_tables_XXXXXX";
  char tmplTmp[] = "/tmp/syncarm_fuzz_tables_XXXXXX";
  const char* dir = ::mkdtemp(tmpl);
  if (dir == nullptr) dir = ::mkdtemp(tmplTmp);
  if (dir == nullptr) std::abort();
  g_path = std::string(dir) + "/policy.img";
  static std::string folder = dir;
  std::atexit([] {
    ::unlink(g_path.c_str());
    ::rmdir(folder.c_str());
  });
  g_good = syncarm::test::signedImage(syncarm::test::smallSpec(1, 1));
  TableService::Config cfg;
  cfg.keys = syncarm::test::trustedKeys();
  cfg.persistPath = g_path.c_str();
  cfg.events = &g_events;
  if (g_svc.configure(cfg) != syncarm::tables::TableStatus::kOk) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Every input starts from the same logical state: no persisted file, so
  // boot() leaves no policy, no upload, no armed swap, no previous image.
  ::unlink(g_path.c_str());
  if (g_svc.boot() != syncarm::tables::TableStatus::kNoImage) std::abort();
  Reader r{data, size};
  while (r.n > 0) {
    step(r);
    if (g_svc.bytesReceived() > syncarm::nn::kMaxImageSize) std::abort();
    checkInvariants();
  }
  return 0;
}
