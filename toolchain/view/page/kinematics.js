// Forward kinematics of the servicer in plain float64 (no three.js), in the frames of
// docs/conventions.md. Rotations are row-major 3x3 arrays of 9 numbers; quaternions are
// [w, x, y, z] (Hamilton, q_XY maps Y-vectors to X); positions [x, y, z] in m.
//
//   chainFk(chain, r0, qIB, qm) -> { links: {name: {R, p}}, ee: {R, p} }
//     chain: urdf_chain.py's dict; r0: base CoM in I; qIB: base attitude; qm: joint
//     angles (rad), the i-th non-fixed joint from the root takes qm[i]. Each link frame
//     in I: the parent's * (origin xyz, rpy) * rotation about the unit axis by qm_i.
//     B is the root link frame moved to the base CoM (chain.base_in_root).
//   quatToMat(q), rpyToMat(rpy), axisAngleMat(axis, angle), mul(A, B), apply(A, v),
//   angleBetween(A, B): the rotation angle of A^T B (rad), accurate near 0.

export function quatToMat([w, x, y, z]) {
  const n = Math.hypot(w, x, y, z);
  w /= n; x /= n; y /= n; z /= n;
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
    2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
  ];
}

// URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
export function rpyToMat([r, p, y]) {
  const cr = Math.cos(r), sr = Math.sin(r), cp = Math.cos(p), sp = Math.sin(p);
  const cy = Math.cos(y), sy = Math.sin(y);
  return [
    cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
    sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
    -sp, cp * sr, cp * cr,
  ];
}

// Rodrigues: rotation by angle (rad) about the unit vector axis.
export function axisAngleMat([x, y, z], a) {
  const c = Math.cos(a), s = Math.sin(a), v = 1 - c;
  return [
    c + x * x * v, x * y * v - z * s, x * z * v + y * s,
    y * x * v + z * s, c + y * y * v, y * z * v - x * s,
    z * x * v - y * s, z * y * v + x * s, c + z * z * v,
  ];
}

export function mul(A, B) {
  const C = new Array(9);
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
    }
  }
  return C;
}

export function apply(A, [x, y, z]) {
  return [A[0] * x + A[1] * y + A[2] * z, A[3] * x + A[4] * y + A[5] * z, A[6] * x + A[7] * y + A[8] * z];
}

export function angleBetween(A, B) {
  const R = mul([A[0], A[3], A[6], A[1], A[4], A[7], A[2], A[5], A[8]], B);
  const s = Math.hypot(R[7] - R[5], R[2] - R[6], R[3] - R[1]);
  return Math.atan2(s, R[0] + R[4] + R[8] - 1);
}

function unit([x, y, z]) {
  const n = Math.hypot(x, y, z);
  return [x / n, y / n, z / n];
}

export function chainFk(chain, r0, qIB, qm) {
  let R = quatToMat(qIB);
  const c = apply(R, chain.base_in_root);
  let p = [r0[0] - c[0], r0[1] - c[1], r0[2] - c[2]];
  const links = { [chain.root]: { R, p } };
  let i = 0;
  for (const j of chain.joints) {
    const d = apply(R, j.xyz);
    p = [p[0] + d[0], p[1] + d[1], p[2] + d[2]];
    R = mul(R, rpyToMat(j.rpy));
    if (j.type === 'revolute') R = mul(R, axisAngleMat(unit(j.axis), qm[i++]));
    links[j.child] = { R, p };
  }
  return { links, ee: links[chain.ee] };
}
