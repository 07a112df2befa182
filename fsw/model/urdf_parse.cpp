// The URDF loader's attribute parsers and its <collision> reader (issue 28).

#include "fsw/model/urdf_parse.hpp"

#include <tinyxml2.h>

#include <cstdarg>
#include <cstdio>

#include "fsw/model/rotation.hpp"

namespace syncarm::model::urdf {

LoadResult fail(LoadStatus status, const char* fmt, ...) {
  LoadResult r;
  r.status = status;
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(r.message.data(), r.message.size(), fmt, args);
  va_end(args);
  return r;
}

void copyName(const char* src, Name& dst) {
  std::snprintf(dst.data(), dst.size(), "%s", src == nullptr ? "" : src);
}

/// Parses exactly N finite numbers from a whitespace-separated attribute.

/// Reads an optional <origin xyz rpy> child; rpy is URDF's fixed-axis X-Y-Z.
LoadResult parseOrigin(const tinyxml2::XMLElement* parent, const char* owner, Transform& out) {
  out = Transform{};
  const tinyxml2::XMLElement* origin = parent->FirstChildElement("origin");
  if (origin == nullptr) return {};
  double xyz[3] = {0, 0, 0};
  double rpy[3] = {0, 0, 0};
  const char* t = origin->Attribute("xyz");
  if (t != nullptr && !parseNumbers<3>(t, xyz)) {
    return fail(LoadStatus::kBadNumber, "%s: <origin xyz=\"%s\"> is not 3 numbers", owner, t);
  }
  t = origin->Attribute("rpy");
  if (t != nullptr && !parseNumbers<3>(t, rpy)) {
    return fail(LoadStatus::kBadNumber, "%s: <origin rpy=\"%s\"> is not 3 numbers", owner, t);
  }
  out.p = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  // URDF: R = Rz(yaw) Ry(pitch) Rx(roll), composed as quaternions as Eigen's
  // AngleAxis products are (fsw/model/rotation.hpp, det::sincos).
  out.R = (axisAngleQuaternion(Eigen::Vector3d::UnitZ(), rpy[2]) *
           axisAngleQuaternion(Eigen::Vector3d::UnitY(), rpy[1]) *
           axisAngleQuaternion(Eigen::Vector3d::UnitX(), rpy[0]))
              .toRotationMatrix();
  return {};
}

double attributeOr(const tinyxml2::XMLElement* e, const char* name, double fallback, bool& ok) {
  const char* t = e->Attribute(name);
  if (t == nullptr) return fallback;
  double v = 0.0;
  ok = ok && parseNumbers<1>(t, &v);
  return v;
}
/// Reads the <geometry> of one <collision>: box, cylinder or sphere into
/// `out`; sets `skip` for a <mesh> (not supported, ignored).
static LoadResult parseGeometry(const tinyxml2::XMLElement* geometry, const char* name, CollisionShape& out,
                         bool& skip) {
  skip = false;
  if (geometry == nullptr) return fail(LoadStatus::kBadGeometry, "link '%s': <collision> has no <geometry>", name);
  double v[3] = {0, 0, 0};
  bool ok = true;
  if (const auto* box = geometry->FirstChildElement("box"); box != nullptr) {
    out.kind = ShapeKind::kBox;
    ok = parseNumbers<3>(box->Attribute("size"), v);
  } else if (const auto* cyl = geometry->FirstChildElement("cylinder"); cyl != nullptr) {
    out.kind = ShapeKind::kCylinder;
    ok = cyl->Attribute("radius") != nullptr && cyl->Attribute("length") != nullptr;
    v[0] = attributeOr(cyl, "radius", 0.0, ok);
    v[1] = attributeOr(cyl, "length", 0.0, ok);
    v[2] = 1.0;  // checked positive below, stored as 0
  } else if (const auto* sph = geometry->FirstChildElement("sphere"); sph != nullptr) {
    out.kind = ShapeKind::kSphere;
    ok = sph->Attribute("radius") != nullptr;
    v[0] = attributeOr(sph, "radius", 0.0, ok);
    v[1] = v[2] = 1.0;
  } else if (geometry->FirstChildElement("mesh") != nullptr) {
    skip = true;
    return {};
  } else {
    return fail(LoadStatus::kBadGeometry, "link '%s': <collision><geometry> is not a box, cylinder, sphere or mesh", name);
  }
  if (!ok) return fail(LoadStatus::kBadNumber, "link '%s': <collision> geometry has a size that is not a number", name);
  if (!(v[0] > 0.0 && v[1] > 0.0 && v[2] > 0.0)) {
    return fail(LoadStatus::kBadGeometry, "link '%s': <collision> geometry size is not positive", name);
  }
  out.size = Eigen::Vector3d(v[0], out.kind == ShapeKind::kSphere ? 0.0 : v[1],
                             out.kind == ShapeKind::kBox ? v[2] : 0.0);
  return {};
}

/// Appends a shape to a list, or fails when it is full.
LoadResult appendShape(CollisionList& list, const CollisionShape& shape, const char* name) {
  if (list.count == kMaxCollisionShapes) {
    return fail(LoadStatus::kTooManyShapes, "body of link '%s': more than %d <collision> solids", name,
                kMaxCollisionShapes);
  }
  list.shape[static_cast<std::size_t>(list.count++)] = shape;
  return {};
}

LoadResult appendShapes(CollisionList& dst, const CollisionList& src, const Transform& frame, const char* name) {
  for (int k = 0; k < src.count; ++k) {
    CollisionShape shape = src.shape[static_cast<std::size_t>(k)];
    shape.origin = frame * shape.origin;
    LoadResult r = appendShape(dst, shape, name);
    if (!r.ok()) return r;
  }
  return {};
}

/// Reads every <collision> of a link (frame: the link's).
LoadResult parseCollisions(const tinyxml2::XMLElement* link, const char* name, CollisionList& out) {
  out = CollisionList{};
  for (const auto* c = link->FirstChildElement("collision"); c != nullptr; c = c->NextSiblingElement("collision")) {
    CollisionShape shape;
    bool skip = false;
    LoadResult r = parseGeometry(c->FirstChildElement("geometry"), name, shape, skip);
    if (!r.ok()) return r;
    if (skip) continue;
    r = parseOrigin(c, name, shape.origin);
    if (!r.ok()) return r;
    copyName(c->Attribute("name"), shape.name);
    r = appendShape(out, shape, name);
    if (!r.ok()) return r;
  }
  return {};
}
}  // namespace syncarm::model::urdf
