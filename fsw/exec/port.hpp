#pragma once
// Ports with logical-execution-time (LET) semantics (SPEC §7).
//
// A Port<T> is a double-buffered channel with one writer rate group:
//   - the writer's job writes the pending buffer (`out()`/`write()`);
//   - the executive copies pending -> published at the writer's LET deadline
//     (release + RateGroupSpec::deadline; by default its next release),
//     after the job is done;
// An Input<T> is one reader's latch of a port:
//   - the executive copies published -> latch at the reader's release;
//   - the reader's job reads only its latch (`get()`).
// So a value written by a job released at tick r is seen by every reader
// released at or after tick r + deadline(writer), whatever the threads and
// execution times: traces are bit-identical in one thread or several.
// Storage is inline (T by value): declare ports with static storage or as
// members of a statically allocated app. T must be trivially copyable.

#include <cstddef>
#include <cstring>
#include <span>
#include <type_traits>

namespace syncarm::exec {

/// Type-erased side of a port the executive publishes. Driver thread only.
class PortBase {
 public:
  /// Copies pending -> published. Tick driver only, writer job not running.
  virtual void publish() noexcept = 0;
  /// Bytes of the published value (for telemetry and trace hashing).
  /// Driver thread, or any thread while the executive is between ticks.
  virtual std::span<const std::byte> publishedBytes() const noexcept = 0;
  /// Port name (static string).
  const char* name() const noexcept { return m_name; }
  /// Index of the writer rate group, or -1 while unbound. Configure time.
  int writer() const noexcept { return m_writer; }
  /// Records the writer group; false if it already had one. Configure time.
  bool bindWriter(int group) noexcept {
    if (m_writer >= 0) return false;
    m_writer = group;
    return true;
  }

 protected:
  explicit PortBase(const char* name) noexcept : m_name(name) {}
  ~PortBase() = default;

 private:
  const char* m_name;
  int m_writer = -1;
};

/// Type-erased side of an input the executive latches. Driver thread only.
class InputBase {
 public:
  /// Copies the source's published value into the latch. Tick driver only,
  /// reader job not running.
  virtual void latch() noexcept = 0;

 protected:
  ~InputBase() = default;
};

/// A double-buffered LET channel carrying one T, written by one rate group.
template <typename T>
class Port final : public PortBase {
  static_assert(std::is_trivially_copyable_v<T>, "port payloads must be trivially copyable");

 public:
  /// A port whose published and pending values start as `initial`. Init time.
  explicit Port(const char* name, const T& initial = T{}) noexcept
      : PortBase(name), m_pending(initial), m_published(initial) {}

  /// The pending buffer; the writer's job fills it. Writer job's thread only.
  T& out() noexcept { return m_pending; }
  /// Writes the whole pending value. Writer job's thread only.
  void write(const T& v) noexcept { m_pending = v; }
  /// The published value. Driver thread, or between ticks (tests, trace).
  const T& published() const noexcept { return m_published; }
  /// The writer's latest output before publication: lockstep egress only,
  /// after Executive::waitForJob() on the writer group returned kOk.
  const T& pending() const noexcept { return m_pending; }

  void publish() noexcept override { std::memcpy(&m_published, &m_pending, sizeof(T)); }
  std::span<const std::byte> publishedBytes() const noexcept override {
    return std::as_bytes(std::span<const T, 1>(&m_published, 1));
  }

 private:
  T m_pending;
  T m_published;
};

/// One reader's latch of a Port<T>: the value the port had at the reader's release.
template <typename T>
class Input final : public InputBase {
 public:
  /// Latches from `source`; starts with its current published value. Init time.
  explicit Input(const Port<T>& source) noexcept : m_source(&source), m_value(source.published()) {}

  /// The latched value. Reader job's thread only.
  const T& get() const noexcept { return m_value; }

  void latch() noexcept override { std::memcpy(&m_value, &m_source->published(), sizeof(T)); }

 private:
  const Port<T>* m_source;
  T m_value;
};

}  // namespace syncarm::exec
