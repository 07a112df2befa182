#include "tests/sil/netem/netem_record.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace syncarm::test::netem {

void Record::set(const std::string& key, std::uint64_t v) {
  m_values[key] = std::to_string(v);
}

void Record::set(const std::string& key, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%a", v);  // exact: the bits, not a rounding of them
  m_values[key] = buf;
}

void Record::setText(const std::string& key, const std::string& v) {
  m_values[key] = v;
}

std::string Record::text(const std::string& key) const {
  const auto it = m_values.find(key);
  return it == m_values.end() ? std::string() : it->second;
}

std::uint64_t Record::u(const std::string& key) const {
  return std::strtoull(text(key).c_str(), nullptr, 10);
}

double Record::d(const std::string& key) const {
  return std::strtod(text(key).c_str(), nullptr);
}

bool Record::write(const std::string& path) const {
  std::ofstream out(path);
  for (const auto& [k, v] : m_values) out << k << ' ' << v << '\n';
  return static_cast<bool>(out);
}

bool Record::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) return false;
  m_values.clear();
  for (std::string line; std::getline(in, line);) {
    const auto sp = line.find(' ');
    if (sp != std::string::npos) m_values[line.substr(0, sp)] = line.substr(sp + 1);
  }
  return true;
}

std::vector<std::string> resultKeys() {
  return {"result.state",          "result.steps",         "result.hash",
          "result.success",        "result.entered",       "result.singular",
          "result.first_entry",    "result.longest_inside", "result.total_inside",
          "result.reward_sum",     "result.min_sigma",     "result.final_r_ax",
          "result.final_r_tx",     "result.final_theta"};
}

void putStatus(Record& r, const syncarm_msg_EpisodeStatus& s) {
  r.set("result.state", std::uint64_t{s.state});
  r.set("result.steps", std::uint64_t{s.steps});
  r.set("result.hash", std::uint64_t{s.hash});
  r.set("result.success", std::uint64_t{s.success});
  r.set("result.entered", std::uint64_t{s.entered});
  r.set("result.singular", std::uint64_t{s.singular});
  r.set("result.first_entry", s.first_entry);
  r.set("result.longest_inside", s.longest_inside);
  r.set("result.total_inside", s.total_inside);
  r.set("result.reward_sum", s.reward_sum);
  r.set("result.min_sigma", s.min_sigma);
  r.set("result.final_r_ax", s.final_r_ax);
  r.set("result.final_r_tx", s.final_r_tx);
  r.set("result.final_theta", s.final_theta);
  r.set("resends", std::uint64_t{s.resends});
  r.set("sim_wall_s", s.wall_s);
  r.set("exchange_median_us", s.exchange_median_us);
}

long qdiscDropped(const std::string& path) {
  std::ifstream in(path);
  long total = -1;
  bool inNetem = false;  // the statistics lines follow their "qdisc KIND ..." line
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("qdisc ", 0) == 0) inNetem = line.rfind("qdisc netem ", 0) == 0;
    const auto at = line.find("(dropped ");
    if (!inNetem || at == std::string::npos) continue;
    total = (total < 0 ? 0 : total) + std::strtol(line.c_str() + at + 9, nullptr, 10);
  }
  return total;
}

}  // namespace syncarm::test::netem
