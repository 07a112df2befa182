#include "fsw/tables/image_store.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace syncarm::tables {
namespace {

bool writeAll(int fd, const std::uint8_t* data, std::size_t size) noexcept {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// fsync of the folder holding `path`, so the rename itself is durable.
bool syncParent(const char* path) noexcept {
  std::array<char, kPathCapacity> dir{};
  std::snprintf(dir.data(), dir.size(), "%s", path);
  char* slash = std::strrchr(dir.data(), '/');
  if (slash == nullptr) {
    dir[0] = '.';
    dir[1] = '\0';
  } else if (slash == dir.data()) {
    slash[1] = '\0';
  } else {
    *slash = '\0';
  }
  const int fd = ::open(dir.data(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

bool ImageStore::configure(const char* path) noexcept {
  m_path[0] = '\0';
  if (path == nullptr || std::strlen(path) + 5 > kPathCapacity || path[0] == '\0') return false;
  std::snprintf(m_path.data(), m_path.size(), "%s", path);
  std::snprintf(m_tmp.data(), m_tmp.size(), "%s.tmp", path);
  return true;
}

StoreStatus ImageStore::fail() noexcept {
  m_errno = errno;
  return StoreStatus::kIoError;
}

StoreStatus ImageStore::save(const std::uint8_t* data, std::size_t size) noexcept {
  if (m_path[0] == '\0') return StoreStatus::kNoPath;
  const int fd = ::open(m_tmp.data(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return fail();
  if (!writeAll(fd, data, size) || ::fsync(fd) != 0) {
    const StoreStatus s = fail();
    ::close(fd);
    ::unlink(m_tmp.data());
    return s;
  }
  if (::close(fd) != 0) return fail();
  if (::rename(m_tmp.data(), m_path.data()) != 0) return fail();
  if (!syncParent(m_path.data())) return fail();
  return StoreStatus::kOk;
}

StoreStatus ImageStore::load(std::uint8_t* buffer, std::size_t capacity,
                             std::size_t& size) noexcept {
  size = 0;
  if (m_path[0] == '\0') return StoreStatus::kNoPath;
  const int fd = ::open(m_path.data(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return errno == ENOENT ? StoreStatus::kMissing : fail();
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const StoreStatus s = fail();
    ::close(fd);
    return s;
  }
  if (st.st_size < 0 || static_cast<std::size_t>(st.st_size) > capacity) {
    ::close(fd);
    return StoreStatus::kTooLarge;
  }
  std::size_t done = 0;
  while (done < static_cast<std::size_t>(st.st_size)) {
    const ssize_t n = ::read(fd, buffer + done, static_cast<std::size_t>(st.st_size) - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  size = done;
  return StoreStatus::kOk;
}

}  // namespace syncarm::tables
