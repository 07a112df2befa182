#pragma once
// The campaign journal: finished episodes stream to DIR/journal/*.bin as
// framed records (episode_record.hpp), one flush per episode, so a killed
// process or rank loses at most the episodes still running. `--resume`,
// `--shard` and `--merge` read it back. Each writer opens a file of its own
// that did not exist before: a torn tail stays at the end of its file.

#include <cstdio>
#include <string>
#include <vector>

#include "toolchain/cli/mc/episode_record.hpp"

namespace syncarm::tools {

class JournalWriter {
 public:
  /// Creates DIR/journal/TAG.N.bin, N the first number not taken. Throws on failure.
  JournalWriter(const std::string& dir, const std::string& tag);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  /// Writes and flushes one record. Throws std::runtime_error on a write error.
  void append(const EpisodeRecord& r);
  const std::string& path() const { return m_path; }

 private:
  std::string m_path;
  std::FILE* m_file = nullptr;
  std::vector<std::uint8_t> m_buffer;
};

struct JournalContents {
  std::vector<EpisodeRecord> records;  ///< sorted by index, one per index
  int files = 0;
  int tornTails = 0;   ///< files whose last frame was cut short (a killed writer)
  int duplicates = 0;  ///< records found twice (identical bytes)
};

/// Reads every DIR/journal/*.bin. A cut-short last frame is dropped and
/// counted; any other damage, or two different records of one episode,
/// throws std::runtime_error naming the file.
JournalContents readJournal(const std::string& dir);

/// Removes DIR/journal (a fresh campaign in an old folder).
void clearJournal(const std::string& dir);

}  // namespace syncarm::tools
