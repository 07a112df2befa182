// A process killed while it persists (issue 15, processes that die): a child
// process saves two images alternately, without pause, and is SIGKILLed at a
// seeded random instant, again and again. After each kill the file is one of
// the two images, whole: never torn, never missing, whatever the instant
// (in open, write, fsync, close, rename or the folder's fsync). A leftover
// "<path>.tmp" (killed mid-write) is never read, and the next save replaces it.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "fsw/tables/image_store.hpp"

namespace {

using syncarm::tables::ImageStore;
using syncarm::tables::StoreStatus;

std::vector<std::uint8_t> pattern(std::size_t size, std::uint8_t salt) {
  std::vector<std::uint8_t> v(size);
  for (std::size_t i = 0; i < size; ++i) v[i] = static_cast<std::uint8_t>(i * 131 + salt + i / 251);
  return v;
}

TEST(ImageStoreKill, SigkillAtRandomInstantsOfSavesLeavesTheOldOrTheNewImageWhole) {
  char tmpl[] = "/tmp/syncarm_store_kill_XXXXXX";
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  const std::filesystem::path dir = tmpl;
  const std::string path = (dir / "policy.img").string();
  // Sizes of the shipped image class (~0.7 MB) and a smaller one: a torn or
  // half-renamed file would show as a wrong size or wrong bytes.
  const std::vector<std::uint8_t> a = pattern(700'000, 1), b = pattern(300'000, 2);
  ImageStore store;
  ASSERT_TRUE(store.configure(path.c_str()));
  ASSERT_EQ(store.save(a.data(), a.size()), StoreStatus::kOk);
  constexpr std::uint64_t kSeed = 15;
  std::mt19937_64 rng(kSeed);
  std::uniform_int_distribution<int> delayUs(0, 20'000);
  std::vector<std::uint8_t> got(a.size() + 1);
  int sawA = 0, sawB = 0, tmpLeft = 0;
  constexpr int kKills = 40;
  for (int i = 0; i < kKills; ++i) {
    const int d = delayUs(rng);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {  // the "FSW": persists without pause until killed
      for (std::uint64_t n = 0;; ++n) {
        const std::vector<std::uint8_t>& img = n % 2 == 0 ? b : a;
        if (store.save(img.data(), img.size()) != StoreStatus::kOk) ::_exit(1);
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(d));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int st = 0;
    ASSERT_EQ(::waitpid(pid, &st, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(st)) << "the saver stopped by itself (a save failed): status " << st;
    tmpLeft += std::filesystem::exists(path + ".tmp") ? 1 : 0;
    std::size_t n = 0;
    ASSERT_EQ(store.load(got.data(), got.size(), n), StoreStatus::kOk) << "kill " << i;
    const std::vector<std::uint8_t> file(got.begin(), got.begin() + static_cast<std::ptrdiff_t>(n));
    const bool isA = file == a, isB = file == b;
    EXPECT_TRUE(isA || isB) << "kill " << i << " after " << d << " us: " << n
                            << " bytes, neither image";
    sawA += isA ? 1 : 0;
    sawB += isB ? 1 : 0;
  }
  std::printf(
      "seed %llu, %d kills: file = image A %d times, B %d times; %d kills left a .tmp "
      "(killed mid-write)\n",
      static_cast<unsigned long long>(kSeed), kKills, sawA, sawB, tmpLeft);
  // The next save after a kill mid-write replaces the leftover temp file.
  ASSERT_EQ(store.save(a.data(), a.size()), StoreStatus::kOk);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove_all(dir);
}

}  // namespace
