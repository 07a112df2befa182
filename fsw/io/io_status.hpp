#pragma once
// Statuses of the I/O adapters (STYLE §7-8): every DDS return code maps to one
// of these; bad samples from outside are counted and reported as events.
#include <cstdint>

namespace syncarm::io {

/// Result of an adapter call. Each function lists the values it returns.
enum class [[nodiscard]] IoStatus : std::uint8_t{
    kOk = 0,
    kTimeout,      ///< nothing arrived within the wait bound
    kDdsError,     ///< a DDS call returned an error (code in the event)
    kBadConfig,    ///< a domain id out of 0..232, an entity not created
    kNotPrepared,  ///< a call before prepare()
    kPoolExhausted,  ///< every serdata of a writer's pool is in use (sample not sent)
};

/// Printable name ("kTimeout", ...). Never null.
const char* toString(IoStatus s) noexcept;

}  // namespace syncarm::io
