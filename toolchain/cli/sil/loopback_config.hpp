#pragma once
// The SIL's Cyclone DDS configuration (ground side: may allocate and throw):
// loopback only, so parallel runs and the host's network never meet.
#include <string>

namespace syncarm::ground {

/// Loopback-only Cyclone config (shared/notes/cyclonedds.md), as XML text.
std::string loopbackConfigXml();
/// Writes it to `path` and sets CYCLONEDDS_URI for this process and its children.
void useLoopbackConfig(const std::string& path);

}  // namespace syncarm::ground
