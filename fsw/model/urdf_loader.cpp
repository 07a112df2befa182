// URDF to RobotModel: parse links and joints into fixed tables, check the
// tree is one serial chain, then walk it from the root lumping fixed links.

#include "fsw/model/urdf_loader.hpp"

#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fsw/model/rotation.hpp"
#include "fsw/model/urdf_parse.hpp"

namespace syncarm::model {
namespace {

using namespace urdf;

constexpr int kMaxLinks = 64;

struct LinkRecord {
  const char* name = nullptr;
  Inertia inertia;  ///< about the link frame's origin, in the link frame
  CollisionList collision;  ///< in the link frame
  int parentJoint = -1;
  int childJoint = -1;
};

struct JointRecord {
  const char* name = nullptr;
  bool fixed = false;
  int parent = -1;
  int child = -1;
  Transform origin;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  JointLimits limits;
};

struct Tables {
  std::array<LinkRecord, kMaxLinks> links;
  std::array<JointRecord, kMaxLinks> joints;
  int linkCount = 0;
  int jointCount = 0;
};


LoadResult parseInertial(const tinyxml2::XMLElement* link, const char* name, Inertia& out) {
  out = Inertia{};
  const tinyxml2::XMLElement* inertial = link->FirstChildElement("inertial");
  if (inertial == nullptr) return {};  // massless frame (checked per body later)
  Transform frame;
  LoadResult r = parseOrigin(inertial, name, frame);
  if (!r.ok()) return r;
  const tinyxml2::XMLElement* mass = inertial->FirstChildElement("mass");
  if (mass == nullptr || mass->Attribute("value") == nullptr) {
    return fail(LoadStatus::kMissingAttribute, "link '%s': <inertial> has no <mass value>", name);
  }
  double m = 0.0;
  if (!parseNumbers<1>(mass->Attribute("value"), &m)) {
    return fail(LoadStatus::kBadNumber, "link '%s': <mass value> is not a number", name);
  }
  if (!(m > 0.0)) return fail(LoadStatus::kBadMass, "link '%s': mass %g kg is not positive", name, m);
  const tinyxml2::XMLElement* in = inertial->FirstChildElement("inertia");
  if (in == nullptr) return fail(LoadStatus::kMissingAttribute, "link '%s': <inertial> has no <inertia>", name);
  static constexpr const char* kKeys[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  double v[6];
  for (int k = 0; k < 6; ++k) {
    const char* t = in->Attribute(kKeys[k]);
    if (t == nullptr) return fail(LoadStatus::kMissingAttribute, "link '%s': <inertia> has no %s", name, kKeys[k]);
    if (!parseNumbers<1>(t, &v[k])) return fail(LoadStatus::kBadNumber, "link '%s': <inertia %s> is not a number", name, kKeys[k]);
  }
  Eigen::Matrix3d Ic;
  Ic << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  const double minEig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ic, Eigen::EigenvaluesOnly).eigenvalues()(0);
  if (!(minEig > 0.0)) {
    return fail(LoadStatus::kBadInertia, "link '%s': <inertia> is not positive definite (smallest eigenvalue %g)", name, minEig);
  }
  out = Inertia::fromCom(m, frame.p, frame.R * Ic * frame.R.transpose());
  return {};
}


int findLink(const Tables& t, const char* name) {
  for (int i = 0; i < t.linkCount; ++i) {
    if (std::strcmp(t.links[i].name, name) == 0) return i;
  }
  return -1;
}

LoadResult parseLinks(const tinyxml2::XMLElement* robot, Tables& t) {
  for (const auto* e = robot->FirstChildElement("link"); e != nullptr; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (name == nullptr) return fail(LoadStatus::kMissingAttribute, "<link> number %d has no name", t.linkCount + 1);
    if (findLink(t, name) >= 0) return fail(LoadStatus::kDuplicateName, "link '%s' is defined twice", name);
    if (t.linkCount == kMaxLinks) return fail(LoadStatus::kTooManyJoints, "more than %d links", kMaxLinks);
    LinkRecord& link = t.links[t.linkCount++];
    link.name = name;
    LoadResult r = parseInertial(e, name, link.inertia);
    if (r.ok()) r = parseCollisions(e, name, link.collision);
    if (!r.ok()) return r;
  }
  return {};
}

LoadResult parseJointLimits(const tinyxml2::XMLElement* e, const char* name, JointLimits& lim) {
  const tinyxml2::XMLElement* limit = e->FirstChildElement("limit");
  if (limit == nullptr) return {};
  bool ok = true;
  lim.lower = attributeOr(limit, "lower", lim.lower, ok);
  lim.upper = attributeOr(limit, "upper", lim.upper, ok);
  lim.velocity = attributeOr(limit, "velocity", lim.velocity, ok);
  lim.effort = attributeOr(limit, "effort", lim.effort, ok);
  if (!ok) return fail(LoadStatus::kBadNumber, "joint '%s': <limit> has a value that is not a number", name);
  return {};
}

LoadResult parseJoint(const tinyxml2::XMLElement* e, Tables& t, JointRecord& j) {
  const char* name = e->Attribute("name");
  const char* type = e->Attribute("type");
  if (name == nullptr) return fail(LoadStatus::kMissingAttribute, "<joint> number %d has no name", t.jointCount + 1);
  if (type == nullptr) return fail(LoadStatus::kMissingAttribute, "joint '%s' has no type", name);
  j.name = name;
  j.fixed = std::strcmp(type, "fixed") == 0;
  if (!j.fixed && std::strcmp(type, "revolute") != 0 && std::strcmp(type, "continuous") != 0) {
    return fail(LoadStatus::kUnknownJointType,
                "joint '%s' has type '%s'; only revolute, continuous and fixed are supported", name, type);
  }
  const auto* parent = e->FirstChildElement("parent");
  const auto* child = e->FirstChildElement("child");
  if (parent == nullptr || parent->Attribute("link") == nullptr) return fail(LoadStatus::kMissingAttribute, "joint '%s' has no <parent link>", name);
  if (child == nullptr || child->Attribute("link") == nullptr) return fail(LoadStatus::kMissingAttribute, "joint '%s' has no <child link>", name);
  j.parent = findLink(t, parent->Attribute("link"));
  j.child = findLink(t, child->Attribute("link"));
  if (j.parent < 0) return fail(LoadStatus::kMissingParent, "joint '%s': parent link '%s' does not exist", name, parent->Attribute("link"));
  if (j.child < 0) return fail(LoadStatus::kMissingChild, "joint '%s': child link '%s' does not exist", name, child->Attribute("link"));
  LoadResult r = parseOrigin(e, name, j.origin);
  if (!r.ok()) return r;
  if (const auto* axis = e->FirstChildElement("axis"); axis != nullptr && !j.fixed) {
    double a[3];
    if (!parseNumbers<3>(axis->Attribute("xyz"), a)) return fail(LoadStatus::kBadNumber, "joint '%s': <axis xyz> is not 3 numbers", name);
    j.axis = Eigen::Vector3d(a[0], a[1], a[2]);
    if (j.axis.norm() < 1e-12) return fail(LoadStatus::kZeroAxis, "joint '%s': <axis xyz> has zero length", name);
    j.axis.normalize();
  }
  return parseJointLimits(e, name, j.limits);
}

LoadResult parseJoints(const tinyxml2::XMLElement* robot, Tables& t) {
  for (const auto* e = robot->FirstChildElement("joint"); e != nullptr; e = e->NextSiblingElement("joint")) {
    if (t.jointCount == kMaxLinks) return fail(LoadStatus::kTooManyJoints, "more than %d joints", kMaxLinks);
    JointRecord& j = t.joints[t.jointCount];
    LoadResult r = parseJoint(e, t, j);
    if (!r.ok()) return r;
    for (int k = 0; k < t.jointCount; ++k) {
      if (std::strcmp(t.joints[k].name, j.name) == 0) return fail(LoadStatus::kDuplicateName, "joint '%s' is defined twice", j.name);
    }
    LinkRecord& parent = t.links[j.parent];
    LinkRecord& child = t.links[j.child];
    if (parent.childJoint >= 0) {
      return fail(LoadStatus::kBranch, "link '%s' has two child joints ('%s', '%s'): only serial chains are supported",
                  parent.name, t.joints[parent.childJoint].name, j.name);
    }
    if (child.parentJoint >= 0) {
      return fail(LoadStatus::kLoop, "link '%s' is the child of two joints ('%s', '%s')", child.name,
                  t.joints[child.parentJoint].name, j.name);
    }
    parent.childJoint = t.jointCount;
    child.parentJoint = t.jointCount;
    ++t.jointCount;
  }
  return {};
}

/// Walks the chain from the root, lumping fixed links into their body.
LoadResult buildModel(const Tables& t, RobotModel& model) {
  int root = -1;
  for (int i = 0; i < t.linkCount; ++i) {
    if (t.links[i].parentJoint >= 0) continue;
    if (root >= 0) {
      return fail(LoadStatus::kSeveralRoots, "links '%s' and '%s' both have no parent joint (disconnected tree)",
                  t.links[root].name, t.links[i].name);
    }
    root = i;
  }
  if (root < 0) return fail(LoadStatus::kLoop, "no root link: the joints form a loop");
  int body = 0;
  Transform linkInBody;  // the current link's frame in the current body's frame
  copyName(t.links[root].name, model.bodyName[0]);
  model.inertia[0] = t.links[root].inertia;
  model.collision[0] = t.links[root].collision;
  const char* lastLink = t.links[root].name;
  for (int j = t.links[root].childJoint; j >= 0; j = t.links[t.joints[j].child].childJoint) {
    const JointRecord& joint = t.joints[j];
    const LinkRecord& child = t.links[joint.child];
    const Transform jointInBody = linkInBody * joint.origin;
    if (joint.fixed) {
      linkInBody = jointInBody;
      model.inertia[body] += child.inertia.toParent(linkInBody);
      if (LoadResult r = appendShapes(model.collision[body], child.collision, linkInBody, child.name); !r.ok()) return r;
    } else {
      if (body == kMaxJoints) return fail(LoadStatus::kTooManyJoints, "more than %d revolute joints", kMaxJoints);
      ++body;
      model.jointPlacement[body] = jointInBody;
      model.axis[body] = joint.axis;
      model.limits[body] = joint.limits;
      model.inertia[body] = child.inertia;
      model.collision[body] = child.collision;
      copyName(child.name, model.bodyName[body]);
      copyName(joint.name, model.jointName[body]);
      linkInBody = Transform{};
    }
    lastLink = child.name;
  }
  if (body == 0) return fail(LoadStatus::kNoJoints, "the chain from '%s' has no revolute joint", t.links[root].name);
  for (int i = 0; i <= body; ++i) {
    if (!(model.inertia[i].m > 0.0)) {
      return fail(LoadStatus::kBadMass, "body '%s' has no mass (no <inertial> on it or its fixed links)",
                  model.bodyName[i].data());
    }
  }
  model.n = body;
  model.eePlacement = linkInBody;
  copyName(lastLink, model.eeName);
  // Body 0's frame B sits at the base's centre of mass (SPART), axes of the root link.
  Inertia& base = model.inertia[0];
  const Eigen::Vector3d c0 = base.h / base.m;
  model.baseInRootLink.p = c0;
  model.jointPlacement[1].p -= c0;
  for (int k = 0; k < model.collision[0].count; ++k) model.collision[0].shape[static_cast<std::size_t>(k)].origin.p -= c0;
  base.Io += base.m * skew(c0) * skew(c0);
  base.h.setZero();
  specializeJoints(model);  // axis-aligned joints take the specialized passes (same bits)
  return {};
}

}  // namespace

LoadResult loadUrdfFile(const char* path, RobotModel& model) {
  model = RobotModel{};
  std::FILE* f = std::fopen(path, "rb");
  if (f == nullptr) return fail(LoadStatus::kFileError, "cannot open URDF file '%s'", path);
  static std::array<char, 1 << 20> text;  // init-time buffer for the file
  const std::size_t n = std::fread(text.data(), 1, text.size() - 1, f);
  const bool tooLong = std::fgetc(f) != EOF;
  std::fclose(f);
  if (tooLong) return fail(LoadStatus::kFileError, "URDF file '%s' is larger than %zu bytes", path, text.size() - 1);
  text[n] = '\0';
  LoadResult r = loadUrdfString(text.data(), model);
  if (!r.ok()) {
    // Prefix the file name, keeping as much of both as fits.
    std::array<char, 256> detail = r.message;
    const int used = std::snprintf(r.message.data(), r.message.size(), "%.120s: ", path);
    std::memcpy(r.message.data() + used, detail.data(), r.message.size() - used - 1);
    r.message.back() = '\0';
  }
  return r;
}

const char* toString(LoadStatus status) {
  switch (status) {
    case LoadStatus::kOk: return "ok";
    case LoadStatus::kFileError: return "file-error";
    case LoadStatus::kXmlError: return "xml-error";
    case LoadStatus::kNotUrdf: return "not-urdf";
    case LoadStatus::kMissingAttribute: return "missing-attribute";
    case LoadStatus::kBadNumber: return "bad-number";
    case LoadStatus::kDuplicateName: return "duplicate-name";
    case LoadStatus::kUnknownJointType: return "unknown-joint-type";
    case LoadStatus::kMissingParent: return "missing-parent";
    case LoadStatus::kMissingChild: return "missing-child";
    case LoadStatus::kBadMass: return "bad-mass";
    case LoadStatus::kBadInertia: return "bad-inertia";
    case LoadStatus::kZeroAxis: return "zero-axis";
    case LoadStatus::kBranch: return "branch";
    case LoadStatus::kLoop: return "loop";
    case LoadStatus::kSeveralRoots: return "several-roots";
    case LoadStatus::kNoJoints: return "no-joints";
    case LoadStatus::kTooManyJoints: return "too-many-joints";
    case LoadStatus::kBadGeometry: return "bad-geometry";
    case LoadStatus::kTooManyShapes: return "too-many-shapes";
  }
  return "unknown";
}

LoadResult loadUrdfString(const char* xml, RobotModel& model) {
  model = RobotModel{};
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml) != tinyxml2::XML_SUCCESS) {
    return fail(LoadStatus::kXmlError, "XML error: %s", doc.ErrorStr());
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return fail(LoadStatus::kNotUrdf, "no <robot> root element");
  static Tables tables;  // large; init-time only, not re-entrant
  tables = Tables{};
  LoadResult r = parseLinks(robot, tables);
  if (r.ok()) r = parseJoints(robot, tables);
  if (r.ok()) r = buildModel(tables, model);
  if (!r.ok()) model = RobotModel{};
  return r;
}

}  // namespace syncarm::model
