#include "toolchain/cli/mc/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

namespace syncarm::tools {
namespace {

namespace fs = std::filesystem;

std::string journalDir(const std::string& dir) { return dir + "/journal"; }

std::vector<std::uint8_t> readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool sameRecord(const EpisodeRecord& a, const EpisodeRecord& b) {
  std::vector<std::uint8_t> x, y;
  encodeRecord(a, x);
  encodeRecord(b, y);
  return x == y;
}

}  // namespace

JournalWriter::JournalWriter(const std::string& dir, const std::string& tag) {
  fs::create_directories(journalDir(dir));
  for (int n = 0; n < 100000 && m_file == nullptr; ++n) {
    const std::string path = journalDir(dir) + "/" + tag + "." + std::to_string(n) + ".bin";
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0 && errno == EEXIST) continue;
    if (fd < 0) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
    m_file = ::fdopen(fd, "wb");
    if (m_file == nullptr) {
      ::close(fd);
      throw std::runtime_error("cannot open " + path);
    }
    m_path = path;
  }
  if (m_file == nullptr) throw std::runtime_error("no free journal name in " + journalDir(dir));
}

JournalWriter::~JournalWriter() { std::fclose(m_file); }

void JournalWriter::append(const EpisodeRecord& r) {
  m_buffer.clear();
  encodeRecord(r, m_buffer);
  if (std::fwrite(m_buffer.data(), 1, m_buffer.size(), m_file) != m_buffer.size() ||
      std::fflush(m_file) != 0) {
    throw std::runtime_error("cannot write " + m_path + ": " + std::strerror(errno));
  }
}

JournalContents readJournal(const std::string& dir) {
  JournalContents c;
  std::map<std::uint64_t, EpisodeRecord> byIndex;
  const fs::path jd = journalDir(dir);
  if (!fs::exists(jd)) return c;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(jd)) {
    if (e.is_regular_file() && e.path().extension() == ".bin") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& p : files) {
    ++c.files;
    const std::vector<std::uint8_t> bytes = readAll(p);
    std::span<const std::uint8_t> rest(bytes);
    while (!rest.empty()) {
      EpisodeRecord r;
      std::size_t used = 0;
      const DecodeStatus s = decodeRecord(rest, r, used);
      if (s == DecodeStatus::kTruncated) {
        ++c.tornTails;
        break;
      }
      if (s != DecodeStatus::kOk) {
        throw std::runtime_error(p.string() + ": damaged record at byte " +
                                 std::to_string(bytes.size() - rest.size()) + " (" +
                                 decodeStatusName(s) + ")");
      }
      rest = rest.subspan(used);
      const auto [it, inserted] = byIndex.try_emplace(r.index, std::move(r));
      if (inserted) continue;
      if (!sameRecord(it->second, r)) {
        throw std::runtime_error(p.string() + ": episode " + std::to_string(r.index) +
                                 " recorded twice with different results");
      }
      ++c.duplicates;
    }
  }
  c.records.reserve(byIndex.size());
  for (auto& [index, r] : byIndex) c.records.push_back(std::move(r));
  return c;
}

void clearJournal(const std::string& dir) { fs::remove_all(journalDir(dir)); }

}  // namespace syncarm::tools
