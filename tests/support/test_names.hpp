#pragma once
// prefixed("D", std::to_string(n)): a literal followed by a string, built by
// appending. Not "D" + std::to_string(n): GCC 12 at -O3 (the release preset)
// raises a false -Wrestrict inside operator+(const char*, std::string&&)
// (GCC bug 105651), and -Werror stays on.

#include <string>
#include <string_view>

namespace syncarm::test {

inline std::string prefixed(std::string_view prefix, std::string_view rest) {
  std::string s(prefix);
  s += rest;
  return s;
}

}  // namespace syncarm::test
