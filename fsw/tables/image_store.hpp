#pragma once
// Persistence of the last good policy image: write "<path>.tmp", fsync,
// rename over <path>, fsync the directory, so a power cut leaves either the
// old or the new file, never a torn one. POSIX calls only; no allocation.

#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/tables/tables_config.hpp"

namespace syncarm::tables {

enum class [[nodiscard]] StoreStatus : std::uint8_t{
    kOk = 0,
    kNoPath,    ///< configure() not called or the path was too long
    kMissing,   ///< no file at the path
    kTooLarge,  ///< the file is bigger than the caller's buffer
    kIoError,   ///< open/read/write/fsync/rename failed (lastErrno() says why)
};

class ImageStore {
 public:
  /// Sets the file path (copied). Returns false when it does not fit kPathCapacity.
  [[nodiscard]] bool configure(const char* path) noexcept;
  /// Atomically replaces the file with `size` bytes at `data`.
  StoreStatus save(const std::uint8_t* data, std::size_t size) noexcept;
  /// Reads the whole file into `buffer` (capacity bytes); size out.
  StoreStatus load(std::uint8_t* buffer, std::size_t capacity, std::size_t& size) noexcept;
  /// errno of the last kIoError.
  int lastErrno() const noexcept { return m_errno; }

 private:
  StoreStatus fail() noexcept;
  std::array<char, kPathCapacity> m_path{};
  std::array<char, kPathCapacity> m_tmp{};
  int m_errno = 0;
};

}  // namespace syncarm::tables
