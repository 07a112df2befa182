#include "toolchain/cli/tap/json_line.hpp"

#include <cmath>
#include <cstdio>

namespace syncarm::tap {

std::string jsonQuote(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      q += buf;
    } else {
      q += c;
    }
  }
  return q + "\"";
}

void JsonLine::key(const char* k) {
  if (!m_first) m_text += ',';
  m_first = false;
  m_text += jsonQuote(k);
  m_text += ':';
}

void JsonLine::appendNumber(double v) {
  if (!std::isfinite(v)) {
    m_text += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  m_text += buf;
}

JsonLine& JsonLine::str(const char* k, const std::string& value) {
  key(k);
  m_text += jsonQuote(value);
  return *this;
}

JsonLine& JsonLine::num(const char* k, double value) {
  key(k);
  appendNumber(value);
  return *this;
}

JsonLine& JsonLine::num(const char* k, std::uint64_t value) {
  key(k);
  m_text += std::to_string(value);
  return *this;
}

JsonLine& JsonLine::num(const char* k, std::int64_t value) {
  key(k);
  m_text += std::to_string(value);
  return *this;
}

JsonLine& JsonLine::flag(const char* k, bool value) {
  key(k);
  m_text += value ? "true" : "false";
  return *this;
}

JsonLine& JsonLine::strings(const char* k, const char* const* values, int n) {
  key(k);
  m_text += '[';
  for (int i = 0; i < n; ++i) {
    if (i > 0) m_text += ',';
    m_text += jsonQuote(values[i]);
  }
  m_text += ']';
  return *this;
}

}  // namespace syncarm::tap
