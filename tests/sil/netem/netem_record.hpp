#pragma once
// One SIL run under one network condition, as a file of "key value" lines
// (doubles as C99 hex floats, so a comparison is bit for bit). Each run is a
// process of its own inside its own network namespace (guest_netem.sh); the
// comparison test reads every run's file afterwards.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "fsw/io/topics.hpp"

namespace syncarm::test::netem {

class Record {
 public:
  void set(const std::string& key, std::uint64_t v);
  void set(const std::string& key, double v);
  void setText(const std::string& key, const std::string& v);
  bool has(const std::string& key) const { return m_values.count(key) != 0; }
  /// The raw text of `key` ("" when missing): what equality compares.
  std::string text(const std::string& key) const;
  std::uint64_t u(const std::string& key) const;
  double d(const std::string& key) const;
  /// Writes the file; false on an I/O error.
  bool write(const std::string& path) const;
  /// Reads a file written by write(); false when it cannot be read.
  bool read(const std::string& path);

 private:
  std::map<std::string, std::string> m_values;
};

/// The end-of-episode result of the sim, every field that must equal the
/// clean run's ("result.*"), plus resends and wall time.
void putStatus(Record& r, const syncarm_msg_EpisodeStatus& s);
/// The "result.*" keys putStatus writes.
std::vector<std::string> resultKeys();

/// The packets netem dropped, from `tc -s qdisc show dev lo` output saved at
/// `path` (" Sent ... (dropped N, ..." under "qdisc netem ..."); -1 when the
/// file has no netem qdisc.
long qdiscDropped(const std::string& path);

}  // namespace syncarm::test::netem
