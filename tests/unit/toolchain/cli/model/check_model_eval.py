#!/usr/bin/env python3
"""Checks `syncarm model eval` against an independent NumPy model.

The reference is built differently from fsw/model on purpose: world-frame
geometric Jacobians at each link's centre of mass, H = sum(m Jv'Jv + Jw' I Jw),
and C u by the principle of virtual work with the bias accelerations dJ/dt u
taken by central finite differences along u. Usage:
    check_model_eval.py TOOL URDF CASES OUTDIR
"""
import json
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np


def skew(a):
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def rot(axis, q):
    k = skew(axis)
    return np.eye(3) + np.sin(q) * k + (1 - np.cos(q)) * k @ k


def rpy(r, p, y):
    return rot([0, 0, 1], y) @ rot([0, 1, 0], p) @ rot([1, 0, 0], r)


def vec(text, n=3):
    return np.array([float(x) for x in (text or " ".join(["0"] * n)).split()])


def load(urdf):
    """Serial chain as a list of joints from the root; links with CoM and inertia."""
    root = ET.parse(urdf).getroot()
    links = {}
    for l in root.findall("link"):
        inertial = l.find("inertial")
        if inertial is None:
            links[l.get("name")] = None
            continue
        o = inertial.find("origin")
        R = rpy(*vec(o.get("rpy") if o is not None else None))
        c = vec(o.get("xyz") if o is not None else None)
        i = inertial.find("inertia").attrib
        Ic = np.array([[float(i["ixx"]), float(i["ixy"]), float(i["ixz"])],
                       [float(i["ixy"]), float(i["iyy"]), float(i["iyz"])],
                       [float(i["ixz"]), float(i["iyz"]), float(i["izz"])]])
        links[l.get("name")] = (float(inertial.find("mass").get("value")), c, R @ Ic @ R.T)
    joints = {j.find("parent").get("link"): j for j in root.findall("joint")}
    children = {j.find("child").get("link") for j in root.findall("joint")}
    base = next(n for n in links if n not in children)
    assert np.allclose(links[base][1], 0), "reference assumes the base CoM at the root link frame"
    chain, name = [], base
    while name in joints:
        j = joints[name]
        o = j.find("origin")
        axis = j.find("axis")
        chain.append(dict(type=j.get("type"), p=vec(o.get("xyz")), R=rpy(*vec(o.get("rpy"))),
                          axis=vec(axis.get("xyz")) if axis is not None else np.array([1.0, 0, 0]),
                          link=j.find("child").get("link")))
        name = chain[-1]["link"]
    return links, base, chain


def kinematics(model, r0, R0, qm):
    """World pose of each massive link, joint axes/origins, EE pose."""
    links, base, chain = model
    bodies = [(links[base], R0, r0, -1)]  # (inertia, R, p, index of last moving joint)
    axes, origins = [], []
    R, p, k = R0, r0, 0
    for j in chain:
        p = p + R @ j["p"]
        R = R @ j["R"]
        if j["type"] != "fixed":
            axes.append(R @ (j["axis"] / np.linalg.norm(j["axis"])))
            origins.append(p)
            R = R @ rot(j["axis"] / np.linalg.norm(j["axis"]), qm[k])
            k += 1
        if links[j["link"]] is not None:
            bodies.append((links[j["link"]], R, p, k - 1))
    return bodies, axes, origins, (R, p)


def jacobians(model, r0, R0, qm):
    """Per body: mass, world inertia about CoM, CoM Jacobians Jv, Jw (SPART coordinates)."""
    bodies, axes, origins, ee = kinematics(model, r0, R0, qm)
    n = len(qm)
    out = []
    for (m, c, Ic), R, p, last in bodies:
        com = p + R @ c
        Jw = np.zeros((3, 6 + n))
        Jv = np.zeros((3, 6 + n))
        Jw[:, 0:3] = R0
        Jv[:, 0:3] = -skew(com - r0) @ R0
        Jv[:, 3:6] = np.eye(3)
        for k in range(last + 1):
            Jw[:, 6 + k] = axes[k]
            Jv[:, 6 + k] = np.cross(axes[k], com - origins[k])
        out.append((m, R @ Ic @ R.T, Jv, Jw))
    return out, axes, origins, ee


def advance(r0, R0, qm, u, h):
    w = u[0:3]
    return r0 + h * u[3:6], R0 @ rot(w / np.linalg.norm(w), h * np.linalg.norm(w)) if np.linalg.norm(w) > 0 else R0, qm + h * u[6:]


def reference(model, case):
    r0 = np.array(case["r0"], float)
    w, x, y, z = case["quat"]
    R0 = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                   [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                   [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    qm, u, tau = (np.array(case[k], float) for k in ("qm", "u", "tau"))
    bodies, axes, origins, (Ree, pee) = jacobians(model, r0, R0, qm)
    H = sum(m * Jv.T @ Jv + Jw.T @ I @ Jw for m, I, Jv, Jw in bodies)
    Jee = np.zeros((6, 6 + len(qm)))
    Jee[0:3, 0:3] = R0
    Jee[3:6, 0:3] = -skew(pee - r0) @ R0
    Jee[3:6, 3:6] = np.eye(3)
    for k, (a, o) in enumerate(zip(axes, origins)):
        Jee[0:3, 6 + k] = a
        Jee[3:6, 6 + k] = np.cross(a, pee - o)
    h = 1e-6
    plus, _, _, _ = jacobians(model, *advance(r0, R0, qm, u, h))
    minus, _, _, _ = jacobians(model, *advance(r0, R0, qm, u, -h))
    Cu = np.zeros(6 + len(qm))
    for (m, I, Jv, Jw), (_, _, Jvp, Jwp), (_, _, Jvm, Jwm) in zip(bodies, plus, minus):
        a = (Jvp - Jvm) @ u / (2 * h)        # CoM acceleration with udot = 0
        alpha = (Jwp - Jwm) @ u / (2 * h)    # angular acceleration with udot = 0
        omega = Jw @ u
        Cu += Jv.T @ (m * a) + Jw.T @ (I @ alpha + np.cross(omega, I @ omega))
    udot = np.linalg.solve(H, tau - Cu)
    return dict(H=H, Cu=Cu, udot=udot, ee_position=pee, ee_rotation=Ree, J_ee=Jee)


def main(tool, urdf, cases_path, outdir):
    out = f"{outdir}/model_eval_check.json"
    subprocess.run([tool, "eval", "--urdf", urdf, "--cases", cases_path, "--out", out], check=True)
    cases = json.load(open(cases_path))["cases"]
    results = json.load(open(out))["cases"]
    assert [r["id"] for r in results] == [c["id"] for c in cases], "ids not passed through in order"
    model = load(urdf)
    tolerances = dict(H=1e-12, J_ee=1e-12, ee_position=1e-12, ee_rotation=1e-12, Cu=1e-7, udot=1e-7)
    failures = 0
    for case, got in zip(cases, results):
        ref = reference(model, case)
        for key, tol in tolerances.items():
            g, r = np.array(got[key]), ref[key]
            err = np.linalg.norm(g - r) / max(np.linalg.norm(r), 1e-300)
            ok = err <= tol or np.linalg.norm(g - r) <= 1e-12
            failures += not ok
            print(f"{case['id']:>18} {key:>12}: relative error {err:.2e} {'ok' if ok else 'FAIL'}")
    print(f"{len(cases) * len(tolerances) - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:5]))
