#pragma once
// Internal to the URDF loader (urdf_loader.cpp, urdf_parse.cpp): the
// attribute parsers and the <collision> reader. Init time only, no heap.

#include <cmath>
#include <cstdlib>

#include "fsw/model/robot_model.hpp"
#include "fsw/model/urdf_loader.hpp"

namespace tinyxml2 {
class XMLElement;
}  // namespace tinyxml2

namespace syncarm::model::urdf {

/// A failed load with a printf-style message.
LoadResult fail(LoadStatus status, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
/// Copies a name (NULL: "") into fixed storage, truncating.
void copyName(const char* src, Name& dst);

/// Parses exactly N finite numbers from a whitespace-separated attribute.
template <int N>
bool parseNumbers(const char* text, double* out) {
  if (text == nullptr) return false;
  const char* p = text;
  for (int i = 0; i < N; ++i) {
    char* end = nullptr;
    out[i] = std::strtod(p, &end);
    if (end == p || !std::isfinite(out[i])) return false;
    p = end;
  }
  while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
  return *p == '\0';
}

/// Reads an optional <origin xyz rpy> child; rpy is URDF's fixed-axis X-Y-Z.
LoadResult parseOrigin(const tinyxml2::XMLElement* parent, const char* owner, Transform& out);
/// An optional numeric attribute (fallback when absent); `ok` false when it does not parse.
double attributeOr(const tinyxml2::XMLElement* e, const char* name, double fallback, bool& ok);
/// Appends a shape to a list; kTooManyShapes when it is full (`name`: the link, for the message).
LoadResult appendShape(CollisionList& list, const CollisionShape& shape, const char* name);
/// Appends every shape of `src`, its origin mapped by `frame` (a fixed link lumped into its body).
LoadResult appendShapes(CollisionList& dst, const CollisionList& src, const Transform& frame, const char* name);
/// Reads every <collision> of a link (box, cylinder, sphere; <mesh> skipped), in the link's frame.
LoadResult parseCollisions(const tinyxml2::XMLElement* link, const char* name, CollisionList& out);

}  // namespace syncarm::model::urdf
