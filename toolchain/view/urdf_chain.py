"""The serial chain of a URDF, as the replay page draws it (toolchain/view/README.md).

read_chain(path) returns a JSON-able dict:
  root: the root link's name; ee: the last link of the chain (fixed joints included,
  docs/conventions.md "EE");
  base_in_root: B's origin (the base CoM: root link plus links fixed to it) in the root
  link frame, like RobotModel::baseInRootLink (fsw/model/urdf_loader.cpp);
  base_box: [a, b, c], the box with the base body's mass and principal inertia;
  joints: from the root outwards, each {name, type ("revolute"|"fixed"), xyz, rpy, axis,
  parent, child}; the i-th non-fixed joint takes qm_i;
  links: {name: {"visuals": [{xyz, rpy, box|cylinder|sphere}], "radius": r}} with
  visuals from <visual> (else <collision>); r, for links without either, is the radius of
  the solid cylinder along the link that has the link's inertia (0.05 m if none).
Raises UrdfError with a message naming the file and the problem.
"""
import math
import xml.etree.ElementTree as ET

MOVING = ("revolute", "continuous")


class UrdfError(Exception):
    pass


def _vec(text, n, where):
    try:
        v = [float(x) for x in (text or "").split()]
    except ValueError:
        v = []
    if len(v) != n:
        raise UrdfError(f"{where}: expected {n} numbers, got '{text}'")
    return v


def _origin(el, where):
    o = el.find("origin") if el is not None else None
    if o is None:
        return [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    return _vec(o.get("xyz", "0 0 0"), 3, where + " origin xyz"), _vec(o.get("rpy", "0 0 0"), 3, where + " origin rpy")


def _geometry(g, where):
    for kind, keys in (("box", ("size",)), ("cylinder", ("radius", "length")), ("sphere", ("radius",))):
        e = g.find(kind)
        if e is not None:
            if kind == "box":
                return {"box": _vec(e.get("size"), 3, where + " box size")}
            return {kind: {k: float(e.get(k, "0")) for k in keys}}
    return None  # a mesh or nothing: the caller draws the link's stand-in cylinder


def _visuals(link, name):
    out = []
    for tag in ("visual", "collision"):
        for v in link.findall(tag):
            g = v.find("geometry")
            geom = _geometry(g, f"link '{name}' {tag}") if g is not None else None
            if geom:
                xyz, rpy = _origin(v, f"link '{name}' {tag}")
                out.append(dict(xyz=xyz, rpy=rpy, **geom))
        if out:
            return out
    return out


def _inertial(link, name):
    i = link.find("inertial")
    if i is None:
        return 0.0, [0.0] * 3, [0.0] * 3
    m = i.find("mass")
    mass = float(m.get("value", "0")) if m is not None else 0.0
    com, _ = _origin(i, f"link '{name}' inertial")
    t = i.find("inertia")
    diag = [float(t.get(k, "0")) for k in ("ixx", "iyy", "izz")] if t is not None else [0.0] * 3
    return mass, com, diag


def _link_radius(mass, diag):
    # The smallest diagonal term is the axial one of a slender link: I = m r^2 / 2.
    axial = min(diag)
    return math.sqrt(2.0 * axial / mass) if mass > 0 and axial > 0 else 0.05


def _box(mass, diag):
    # Solid box: Ixx = m (b^2 + c^2) / 12, ..., solved for the edges.
    if mass <= 0:
        return [1.0, 1.0, 1.0]
    ixx, iyy, izz = diag
    edges = [6.0 / mass * (iyy + izz - ixx), 6.0 / mass * (ixx + izz - iyy), 6.0 / mass * (ixx + iyy - izz)]
    return [math.sqrt(e) if e > 0 else 0.5 for e in edges]


def _rpy(rpy):
    """URDF's fixed-axis roll-pitch-yaw: R = Rz(y) Ry(p) Rx(r), row-major 3x3."""
    cr, sr = math.cos(rpy[0]), math.sin(rpy[0])
    cp, sp = math.cos(rpy[1]), math.sin(rpy[1])
    cy, sy = math.cos(rpy[2]), math.sin(rpy[2])
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def _mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def _apply(r, v):
    return [sum(r[i][k] * v[k] for k in range(3)) for i in range(3)]


def read_chain(path):
    try:
        robot = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise UrdfError(f"cannot read URDF '{path}': {e}") from e
    links = {l.get("name"): l for l in robot.findall("link")}
    joints = []
    by_parent = {}
    for j in robot.findall("joint"):
        kind = j.get("type", "")
        name = j.get("name", "?")
        if kind not in MOVING and kind != "fixed":
            raise UrdfError(f"URDF '{path}': joint '{name}' is '{kind}'; the chain takes revolute and fixed joints")
        parent, child = j.find("parent").get("link"), j.find("child").get("link")
        xyz, rpy = _origin(j, f"joint '{name}'")
        ax = j.find("axis")
        axis = _vec(ax.get("xyz"), 3, f"joint '{name}' axis") if ax is not None else [1.0, 0.0, 0.0]
        rec = dict(name=name, type="fixed" if kind == "fixed" else "revolute", xyz=xyz, rpy=rpy,
                   axis=axis, parent=parent, child=child)
        if parent in by_parent:
            raise UrdfError(f"URDF '{path}': link '{parent}' has two child joints (not a serial chain)")
        by_parent[parent] = rec
    children = {r["child"] for r in by_parent.values()}
    roots = [n for n in links if n not in children]
    if len(roots) != 1:
        raise UrdfError(f"URDF '{path}': expected one root link, found {roots}")
    root = link = roots[0]
    # Base body: the root link and the links fixed to it before the first moving joint.
    mass, com, diag = _inertial(links[root], root)
    m_sum, c_sum = mass, [mass * c for c in com]
    rot, pos, moving_seen = _rpy([0.0, 0.0, 0.0]), [0.0, 0.0, 0.0], False
    while link in by_parent:
        j = by_parent[link]
        joints.append(j)
        link = j["child"]
        if link not in links:
            raise UrdfError(f"URDF '{path}': joint '{j['name']}' names a missing link '{link}'")
        moving_seen = moving_seen or j["type"] == "revolute"
        if not moving_seen:
            pos = [p + x for p, x in zip(pos, _apply(rot, j["xyz"]))]
            rot = _mul(rot, _rpy(j["rpy"]))
            m, c, _ = _inertial(links[link], link)
            m_sum += m
            c_sum = [s + m * (p + x) for s, p, x in zip(c_sum, pos, _apply(rot, c))]
    if not any(j["type"] == "revolute" for j in joints):
        raise UrdfError(f"URDF '{path}': the chain from '{root}' has no revolute joint")
    out_links = {}
    for name, el in links.items():
        m, _, d = _inertial(el, name)
        out_links[name] = {"visuals": _visuals(el, name), "radius": _link_radius(m, d)}
    return {
        "root": root, "ee": link,
        "base_in_root": [c / m_sum for c in c_sum] if m_sum > 0 else [0.0] * 3,
        "base_box": _box(mass, diag),
        "joints": joints, "links": out_links,
    }
