#pragma once
// A fresh folder under /tmp for one test, removed with the object: the
// table service's persisted last-good image lives there (tests/unit/fsw/io,
// tests/unit/fsw/app). Test code: may allocate.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace syncarm::test {

class ScratchDir {
 public:
  ScratchDir() {
    char tmpl[] = "/tmp/syncarm_test_XXXXXX";
    EXPECT_NE(::mkdtemp(tmpl), nullptr);
    m_dir = tmpl;
    m_image = (m_dir / "policy.img").string();
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(m_dir, ec);  // best effort: a leftover /tmp folder is harmless
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  /// Path of the persisted last-good image (the table service's store).
  const char* imagePath() const noexcept { return m_image.c_str(); }

 private:
  std::filesystem::path m_dir;
  std::string m_image;
};

}  // namespace syncarm::test
