#pragma once
// One JSON object on one line, built field by field (ground side: allocates).
// Numbers print with %.17g, so a double read back is the same double; a
// non-finite double (JSON has no NaN or Inf) prints as null.
#include <cstdint>
#include <string>

namespace syncarm::tap {

class JsonLine {
 public:
  JsonLine() : m_text("{") {}
  JsonLine& str(const char* key, const std::string& value);
  JsonLine& num(const char* key, double value);
  JsonLine& num(const char* key, std::uint64_t value);
  JsonLine& num(const char* key, std::int64_t value);
  JsonLine& num(const char* key, std::uint32_t value) { return num(key, std::uint64_t{value}); }
  JsonLine& num(const char* key, std::int32_t value) { return num(key, std::int64_t{value}); }
  JsonLine& num(const char* key, std::uint8_t value) { return num(key, std::uint64_t{value}); }
  JsonLine& flag(const char* key, bool value);
  /// An array of n strings.
  JsonLine& strings(const char* key, const char* const* values, int n);
  /// An array of n doubles (or integers when T is integral).
  template <typename T>
  JsonLine& array(const char* key, const T* values, int n) {
    this->key(key);
    m_text += '[';
    for (int i = 0; i < n; ++i) {
      if (i > 0) m_text += ',';
      appendNumber(values[i]);
    }
    m_text += ']';
    return *this;
  }
  /// The object, closed, with a trailing newline.
  std::string line() const { return m_text + "}\n"; }

 private:
  void key(const char* k);
  void appendNumber(double v);
  void appendNumber(std::uint32_t v) { m_text += std::to_string(v); }
  void appendNumber(std::int32_t v) { m_text += std::to_string(v); }
  std::string m_text;
  bool m_first = true;
};

/// `s` as a JSON string literal (quotes, escapes).
std::string jsonQuote(const std::string& s);

}  // namespace syncarm::tap
